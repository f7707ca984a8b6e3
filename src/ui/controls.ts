// The toolbar: pattern menu, Texture toggle, Pause/Play, Reset view. They call the app and follow
// its state; no GPU calls here. The Texture button's label never changes, `aria-pressed` does.

import type { Pattern } from '../app/pattern-library';
import type { SceneState } from '../scene/state';
import { fillOptions } from './select-options';

export interface ControlledApp {
  getState(): SceneState;
  set(params: Record<string, string>): Promise<void>;
  subscribe(listener: (state: SceneState) => void): void;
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

export function togglePlaying(app: ControlledApp): Promise<void> {
  return app.set({ animate: app.getState().animate ? '0' : '1' });
}

export function toggleTexture(app: ControlledApp): Promise<void> {
  return app.set({ texture: app.getState().texture ? '0' : '1' });
}

export function bindControls(app: ControlledApp, elements: ControlElements, report: (error: unknown) => void): void {
  const { pattern, texture, pause, reset } = elements;
  let listed = -1;
  const reflect = (state: SceneState): void => {
    const patterns = app.patterns.list();
    if (patterns.length !== listed) {
      fillOptions(
        pattern,
        patterns.map(({ name, label }) => ({ value: name, label })),
      );
      listed = patterns.length;
    }
    if (pattern.value !== state.pattern) pattern.value = state.pattern;
    texture.setAttribute('aria-pressed', String(state.texture));
    pause.textContent = state.animate ? 'Pause' : 'Play';
  };
  pattern.addEventListener('change', () => void app.set({ pattern: pattern.value }).catch(report));
  texture.addEventListener('click', () => void toggleTexture(app).catch(report));
  pause.addEventListener('click', () => void togglePlaying(app).catch(report));
  reset.addEventListener('click', () => void app.resetView().catch(report));
  app.subscribe(reflect);
  reflect(app.getState());
}
