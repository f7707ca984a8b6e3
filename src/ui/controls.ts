// The toolbar: pattern menu, Texture toggle, Pause/Play, Reset view. They call the app and follow
// its state; no GPU calls here. The Texture button's label never changes, `aria-pressed` does; the
// menu always shows a pattern the app has; Reset view is disabled while the view is the default.

import type { AppEvents } from '../app/app-events';
import type { Pattern } from '../app/pattern-library';
import { DEFAULT_STATE, type SceneState } from '../scene/state';
import { fillOptions } from './select-options';

export interface ControlledApp extends AppEvents {
  getState(): SceneState;
  set(params: Record<string, string>): Promise<void>;
  resetView(): Promise<void>;
  readonly patterns: { list(): readonly Pattern[] };
}

export interface ControlElements {
  readonly pattern: HTMLSelectElement;
  readonly texture: HTMLButtonElement;
  readonly pause: HTMLButtonElement;
  readonly reset: HTMLButtonElement;
}

/** The pattern after the current one, wrapping round (the N shortcut). */
export function nextPattern(app: ControlledApp): string {
  const list = app.patterns.list();
  const at = list.findIndex((p) => p.name === app.getState().pattern);
  return list[(at + 1) % list.length]?.name ?? app.getState().pattern;
}

/** The camera is the default one: nothing for Reset view to do. */
export function isDefaultView(state: SceneState): boolean {
  const same = (a: readonly number[], b: readonly number[]) => a.every((v, k) => v === b[k]);
  return state.eye === null && same(state.target, DEFAULT_STATE.target) && state.fov === DEFAULT_STATE.fov;
}

export function togglePlaying(app: ControlledApp): Promise<void> {
  return app.set({ animate: app.getState().animate ? '0' : '1' });
}

export function toggleTexture(app: ControlledApp): Promise<void> {
  return app.set({ texture: app.getState().texture ? '0' : '1' });
}

/**
 * A pattern menu: a choice sets the state's pattern; the returned function shows a state in it,
 * listing the patterns again when one was added.
 */
export function bindPatternMenu(
  app: ControlledApp,
  pattern: HTMLSelectElement,
  report: (error: unknown) => void,
): (state: SceneState) => void {
  let listed = -1;
  pattern.addEventListener('change', () => void app.set({ pattern: pattern.value }).catch(report));
  return (state) => {
    const patterns = app.patterns.list();
    if (patterns.length !== listed) {
      fillOptions(
        pattern,
        patterns.map(({ name, label }) => ({ value: name, label })),
      );
      listed = patterns.length;
    }
    // A pattern the app does not have (yet to be checked at start) leaves the choice shown as it is.
    if (pattern.value !== state.pattern && patterns.some((p) => p.name === state.pattern)) {
      pattern.value = state.pattern;
    }
  };
}

export function bindControls(app: ControlledApp, elements: ControlElements, report: (error: unknown) => void): void {
  const { pattern, texture, pause, reset } = elements;
  const showPattern = bindPatternMenu(app, pattern, report);
  const reflect = (state: SceneState): void => {
    showPattern(state);
    texture.setAttribute('aria-pressed', String(state.texture));
    pause.textContent = state.animate ? 'Pause' : 'Play';
    reset.disabled = isDefaultView(state);
  };
  texture.addEventListener('click', () => void toggleTexture(app).catch(report));
  pause.addEventListener('click', () => void togglePlaying(app).catch(report));
  reset.addEventListener('click', () => void app.resetView().catch(report));
  app.on('state', ({ state }) => reflect(state));
  reflect(app.getState());
}
