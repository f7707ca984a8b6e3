// The page's keys: Space, T, N and R anywhere (outside a control that uses the key), and the
// camera keys where the picture (or nothing) has focus: arrows orbit, Shift + arrows pan, + and −
// zoom. One table, shown in the page as it is bound.

import type { CameraMover } from './camera-mover';
import { nextPattern, togglePlaying, toggleTexture, type ControlledApp } from './controls';
import type { Shortcut } from './shortcuts';

/** Degrees an arrow key turns the camera. */
export const ORBIT_STEP = 5;
/** Zoom factor of one + or − press. */
export const ZOOM_STEP = 1.15;
/** CSS pixels one Shift + arrow pans. */
export const PAN_STEP = 24;

export function pageShortcuts(app: ControlledApp, mover: CameraMover): Shortcut[] {
  const turn = (key: string, azimuth: number, elevation: number): Shortcut => ({
    keys: [key],
    label: '← → ↑ ↓',
    what: 'turn the camera (picture focused)',
    onPicture: true,
    run: () => mover.orbit(azimuth, elevation),
  });
  const slide = (key: string, dx: number, dy: number): Shortcut => ({
    keys: [key],
    label: 'Shift + arrows',
    what: 'pan',
    onPicture: true,
    shift: true,
    run: () => mover.pan(dx, dy),
  });
  return [
    { keys: [' '], label: 'Space', what: 'pause / play', run: () => togglePlaying(app) },
    { keys: ['t'], label: 'T', what: 'texture on / off', run: () => toggleTexture(app) },
    { keys: ['n'], label: 'N', what: 'next pattern', run: () => app.set({ pattern: nextPattern(app) }) },
    { keys: ['r'], label: 'R', what: 'reset the view', run: () => app.resetView() },
    // As a drag of the picture in the arrow's direction would.
    turn('arrowleft', ORBIT_STEP, 0),
    turn('arrowright', -ORBIT_STEP, 0),
    turn('arrowup', 0, -ORBIT_STEP),
    turn('arrowdown', 0, ORBIT_STEP),
    slide('arrowleft', -PAN_STEP, 0),
    slide('arrowright', PAN_STEP, 0),
    slide('arrowup', 0, -PAN_STEP),
    slide('arrowdown', 0, PAN_STEP),
    {
      keys: ['+', '='],
      label: '+ −',
      what: 'zoom in / out (picture focused)',
      onPicture: true,
      run: () => mover.zoom(1 / ZOOM_STEP),
    },
    { keys: ['-', '_'], label: '+ −', what: 'zoom out', onPicture: true, run: () => mover.zoom(ZOOM_STEP) },
  ];
}
