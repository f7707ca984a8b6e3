// The camera preset buttons: the default view and the views from +Z, +X and +Y at the fitted
// distance (scene/fitted-views.ts). The button of the view the camera is at shows pressed.

import type { AppEvents } from '../../app/app-events';
import { CAMERA_PRESETS, presetAt, presetView } from '../../scene/fitted-views';
import type { SceneState } from '../../scene/state';

export interface PresetApp extends AppEvents {
  getState(): SceneState;
  readonly scene: { readonly aspect: number };
  set(params: Record<string, string>): Promise<void>;
  resetView(options: { keepFov: boolean }): Promise<void>;
}

export function bindCameraPresets(group: HTMLElement, app: PresetApp, report: (error: unknown) => void): void {
  const buttons = CAMERA_PRESETS.map((preset) => {
    const button = document.createElement('button');
    button.type = 'button';
    button.id = `view-${preset.id}`;
    button.textContent = preset.label;
    button.addEventListener('click', () => {
      const { eye, target } = presetView(preset, app.getState(), app.scene.aspect);
      const move = eye ? app.set({ eye: eye.join(','), target: target.join(',') }) : app.resetView({ keepFov: true });
      move.catch(report);
    });
    return button;
  });
  group.append(...buttons);
  const reflect = (state: SceneState) => {
    const at = presetAt(state, app.scene.aspect);
    buttons.forEach((button, k) => button.setAttribute('aria-pressed', String(CAMERA_PRESETS[k] === at)));
  };
  app.on('state', ({ state }) => reflect(state));
  reflect(app.getState());
  group.hidden = false;
}
