// Camera by pointer: drag to orbit the eye about the target, wheel or pinch to zoom, double-click
// to reset. Mouse, pen and touch all arrive as pointer events (the canvas has touch-action: none).
// Moves are coalesced into at most one state change per animation frame.

import type { Vec3 } from '../math/vec3';
import { orbitEye, zoomEye } from '../scene/orbit';
import type { SceneState } from '../scene/state';

export interface CameraApp {
  getState(): SceneState;
  currentEye(): Vec3;
  set(params: Record<string, string>): Promise<void>;
  resetView(): Promise<void>;
}

/** Degrees of orbit per CSS pixel dragged. */
const DEGREES_PER_PIXEL = 0.4;
/** Zoom factor per wheel pixel: e^(deltaY · ZOOM_RATE). */
const ZOOM_RATE = 0.0015;
const LINE_PIXELS = 16;

export function bindOrbitControls(canvas: HTMLCanvasElement, app: CameraApp, report: (error: unknown) => void): void {
  const pointers = new Map<number, { x: number; y: number }>();
  // The eye to send at the next animation frame; moves before then build on it.
  let pending: Vec3 | null = null;
  let frame: number | null = null;

  const move = (eye: Vec3) => {
    pending = eye;
    if (frame !== null) return;
    frame = requestAnimationFrame(() => {
      frame = null;
      const next = pending;
      pending = null;
      if (next) app.set({ eye: next.join(',') }).catch(report);
    });
  };
  const baseEye = () => pending ?? app.currentEye();
  const spread = () => {
    const [a, b] = [...pointers.values()];
    return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
  };

  canvas.addEventListener('pointerdown', (event) => {
    if (event.pointerType === 'mouse' && event.button !== 0) return;
    canvas.setPointerCapture(event.pointerId);
    pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
  });
  canvas.addEventListener('pointermove', (event) => {
    const last = pointers.get(event.pointerId);
    if (!last) return;
    const { target, majorRadius } = app.getState();
    if (pointers.size === 1) {
      const dx = event.clientX - last.x;
      const dy = event.clientY - last.y;
      pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
      move(orbitEye(baseEye(), target, -dx * DEGREES_PER_PIXEL, dy * DEGREES_PER_PIXEL));
    } else {
      const before = spread();
      pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
      const after = spread();
      if (before > 0 && after > 0) move(zoomEye(baseEye(), target, before / after, majorRadius));
    }
  });
  const release = (event: PointerEvent) => pointers.delete(event.pointerId);
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  canvas.addEventListener(
    'wheel',
    (event) => {
      event.preventDefault();
      const pixels = event.deltaMode === WheelEvent.DOM_DELTA_LINE ? event.deltaY * LINE_PIXELS : event.deltaY;
      const { target, majorRadius } = app.getState();
      move(zoomEye(baseEye(), target, Math.exp(pixels * ZOOM_RATE), majorRadius));
    },
    { passive: false },
  );
  canvas.addEventListener('dblclick', () => void app.resetView().catch(report));
}
