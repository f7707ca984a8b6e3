// Camera by pointer: drag to orbit the eye about the target; right-, middle- or Shift-drag, or a
// two-finger drag, to pan; wheel or pinch to zoom; double-click to reset. Mouse, pen and touch all
// arrive as pointer events (the canvas has touch-action: none, so the page never scrolls under a
// swipe). The moves themselves, their limits and the glide are the CameraMover's. While `taps`
// is active (the ray inspector's mode), a press that moves less than TAP_SLOP is a tap that picks
// a point instead of a drag, and a double-click does not reset the view.

import type { CameraApp, CameraMover } from './camera-mover';

/** Degrees of orbit per CSS pixel dragged. */
export const DEGREES_PER_PIXEL = 0.4;
/** Zoom factor per wheel pixel: e^(deltaY · ZOOM_RATE). */
export const ZOOM_RATE = 0.0015;
const LINE_PIXELS = 16;
/** CSS pixels a press may move and still be a tap: more than a hand's tremor, less than a drag. */
export const TAP_SLOP = 4;

type Point = { x: number; y: number };

/** Taps on the picture, for the ray inspector. */
export interface TapTarget {
  active(): boolean;
  /** A tap at client coordinates (x, y). */
  tap(x: number, y: number): void;
}

export function bindOrbitControls(
  canvas: HTMLCanvasElement,
  mover: CameraMover,
  app: CameraApp,
  report: (error: unknown) => void,
  taps: TapTarget | null = null,
): void {
  const pointers = new Map<number, Point>();
  let mode: 'orbit' | 'pan' = 'orbit';
  /** A press that may yet be a tap: where it went down, until it moves TAP_SLOP away. */
  let press: { id: number; at: Point } | null = null;
  const centre = (): Point | null => {
    const [a, b] = [...pointers.values()];
    return a && b ? { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 } : null;
  };
  const spread = () => {
    const [a, b] = [...pointers.values()];
    return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
  };

  canvas.addEventListener('pointerdown', (event) => {
    if (event.pointerType === 'mouse' && event.button > 2) return;
    mover.grab();
    canvas.setPointerCapture(event.pointerId);
    if (pointers.size === 0) mode = event.button === 0 && !event.shiftKey ? 'orbit' : 'pan';
    // A second finger makes it a pinch: no tap.
    const at = { x: event.clientX, y: event.clientY };
    press = pointers.size === 0 && mode === 'orbit' && taps?.active() ? { id: event.pointerId, at } : null;
    pointers.set(event.pointerId, at);
  });
  canvas.addEventListener('pointermove', (event) => {
    const last = pointers.get(event.pointerId);
    if (!last) return;
    const next = { x: event.clientX, y: event.clientY };
    // Until a possible tap moves TAP_SLOP away nothing turns; then the drag takes all of its motion.
    if (press?.id === event.pointerId) {
      if (Math.hypot(next.x - press.at.x, next.y - press.at.y) < TAP_SLOP) return;
      press = null;
    }
    if (pointers.size === 1) {
      pointers.set(event.pointerId, next);
      const dx = next.x - last.x;
      const dy = next.y - last.y;
      if (mode === 'orbit') mover.orbit(-dx * DEGREES_PER_PIXEL, dy * DEGREES_PER_PIXEL, event.timeStamp);
      else mover.pan(dx, dy);
      return;
    }
    // Two fingers: the change of their spread zooms, the move of their midpoint pans.
    const [before, middle] = [spread(), centre()];
    pointers.set(event.pointerId, next);
    const [after, moved] = [spread(), centre()];
    if (before > 0 && after > 0) mover.zoom(before / after);
    if (middle && moved) mover.pan(moved.x - middle.x, moved.y - middle.y);
  });
  const release = (event: PointerEvent) => {
    if (!pointers.delete(event.pointerId)) return;
    const tapped = press?.id === event.pointerId && event.type === 'pointerup';
    press = null;
    if (tapped) return taps?.tap(event.clientX, event.clientY);
    if (pointers.size === 0 && mode === 'orbit') mover.release(event.timeStamp);
    // After a pinch the remaining finger pans on, without a jump in mode.
    if (pointers.size === 1) mode = 'pan';
  };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  canvas.addEventListener('contextmenu', (event) => event.preventDefault());
  canvas.addEventListener(
    'wheel',
    (event) => {
      event.preventDefault();
      mover.grab();
      const pixels = event.deltaMode === WheelEvent.DOM_DELTA_LINE ? event.deltaY * LINE_PIXELS : event.deltaY;
      mover.zoom(Math.exp(pixels * ZOOM_RATE));
    },
    { passive: false },
  );
  canvas.addEventListener('dblclick', () => {
    if (!taps?.active()) void app.resetView().catch(report);
  });
}
