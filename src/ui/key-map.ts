// The page's keys: Space, T, N, R and I anywhere (outside a control that uses the key), and the
// camera keys where the picture (or nothing) has focus: arrows orbit, Shift + arrows pan, + and −
// zoom. In inspect mode the arrows move the crosshair instead, Enter inspects under it and Escape
// leaves the mode; otherwise Escape dismisses the notices. One table, shown in the page as it is
// bound.

import type { CameraMover } from './camera-mover';
import { nextPattern, togglePlaying, toggleTexture, type ControlledApp } from './controls';
import type { Shortcut } from './shortcuts';

/** Degrees an arrow key turns the camera. */
export const ORBIT_STEP = 5;
/** Zoom factor of one + or − press. */
export const ZOOM_STEP = 1.15;
/** CSS pixels one Shift + arrow pans. */
export const PAN_STEP = 24;

/** What the keys need of the ray inspector's mode. */
export interface InspectKeys {
  readonly active: boolean;
  toggle(): Promise<void> | void;
  /** Moves the crosshair by (dx, dy) steps; `far`: by the larger step. */
  moveCrosshair(dx: number, dy: number, far: boolean): void;
  inspectCrosshair(): Promise<void> | void;
  leave(): Promise<void> | void;
}

/** What the keys need of the notice area. */
export interface NoticeKeys {
  readonly count: number;
  clearAll(): void;
}

export function pageShortcuts(
  app: ControlledApp,
  mover: CameraMover,
  inspector: InspectKeys,
  notices: NoticeKeys,
): Shortcut[] {
  const inspecting = () => inspector.active;
  // Arrow keys: directions of a drag; in inspect mode they move the crosshair the same way.
  const turn = (key: string, dx: number, dy: number): Shortcut => ({
    keys: [key],
    label: '← → ↑ ↓',
    what: 'turn the camera; in inspect mode, move the crosshair (picture focused)',
    onPicture: true,
    run: () => (inspecting() ? inspector.moveCrosshair(dx, dy, false) : mover.orbit(-dx * ORBIT_STEP, dy * ORBIT_STEP)),
  });
  const slide = (key: string, dx: number, dy: number): Shortcut => ({
    keys: [key],
    label: 'Shift + arrows',
    what: 'pan; in inspect mode, move the crosshair further',
    onPicture: true,
    shift: true,
    run: () => (inspecting() ? inspector.moveCrosshair(dx, dy, true) : mover.pan(dx * PAN_STEP, dy * PAN_STEP)),
  });
  return [
    { keys: [' '], label: 'Space', what: 'pause / play', run: () => togglePlaying(app) },
    { keys: ['t'], label: 'T', what: 'texture on / off', run: () => toggleTexture(app) },
    { keys: ['n'], label: 'N', what: 'next pattern', run: () => app.set({ pattern: nextPattern(app) }) },
    { keys: ['r'], label: 'R', what: 'reset the view', run: () => app.resetView() },
    {
      keys: ['i'],
      label: 'I',
      what: 'inspect mode on / off: click, tap or Enter inspects a ray',
      run: () => inspector.toggle(),
    },
    // As a drag of the picture in the arrow's direction would.
    turn('arrowleft', -1, 0),
    turn('arrowright', 1, 0),
    turn('arrowup', 0, -1),
    turn('arrowdown', 0, 1),
    slide('arrowleft', -1, 0),
    slide('arrowright', 1, 0),
    slide('arrowup', 0, -1),
    slide('arrowdown', 0, 1),
    {
      keys: ['+', '='],
      label: '+ −',
      what: 'zoom in / out (picture focused)',
      onPicture: true,
      run: () => mover.zoom(1 / ZOOM_STEP),
    },
    { keys: ['-', '_'], label: '+ −', what: 'zoom out', onPicture: true, run: () => mover.zoom(ZOOM_STEP) },
    {
      keys: ['enter'],
      label: 'Enter',
      what: 'inspect the ray under the crosshair (inspect mode, picture focused)',
      onPicture: true,
      when: inspecting,
      run: () => inspector.inspectCrosshair(),
    },
    {
      keys: ['escape'],
      label: 'Esc',
      what: 'leave inspect mode, else dismiss the notices',
      when: inspecting,
      run: () => inspector.leave(),
    },
    {
      keys: ['escape'],
      label: 'Esc',
      what: 'leave inspect mode, else dismiss the notices',
      when: () => notices.count > 0,
      run: () => notices.clearAll(),
    },
  ];
}
