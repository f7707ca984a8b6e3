// DOM controls: the pattern menu and the Texture toggle. They call the app's `set` and follow its
// state; no GPU calls here. The Texture button's label never changes, `aria-pressed` does.

import type { SceneState } from '../scene/state';
import type { Pattern } from '../app/pattern-library';

export interface ControlledApp {
  getState(): SceneState;
  set(params: Record<string, string>): Promise<void>;
  subscribe(listener: (state: SceneState) => void): void;
}

export interface ControlElements {
  readonly pattern: HTMLSelectElement;
  readonly texture: HTMLButtonElement;
}

export function fillPatternMenu(select: HTMLSelectElement, patterns: readonly Pattern[]): void {
  const options = patterns.map((pattern) => {
    const option = document.createElement('option');
    option.value = pattern.name;
    option.textContent = pattern.label;
    return option;
  });
  select.replaceChildren(...options);
}

export function bindControls(app: ControlledApp, elements: ControlElements, report: (error: unknown) => void): void {
  const { pattern, texture } = elements;
  const reflect = (state: SceneState): void => {
    if (pattern.value !== state.pattern) pattern.value = state.pattern;
    texture.setAttribute('aria-pressed', String(state.texture));
  };
  pattern.addEventListener('change', () => {
    app.set({ pattern: pattern.value }).catch(report);
  });
  texture.addEventListener('click', () => {
    app.set({ texture: app.getState().texture ? '0' : '1' }).catch(report);
  });
  app.subscribe(reflect);
  reflect(app.getState());
}
