// Everything one frame's uniforms hold, derived in double precision from the scene state, the
// animated time, the drawing-buffer size and the render scale (the animation loop may trace a
// smaller picture of the same view and stretch it over the canvas).

import { apply, transpose, worldFromObject, type Mat3 } from '../math/rotation';
import { fromAzimuthElevation, type Vec3 } from '../math/vec3';
import { cameraBasis, fittedEye, traceFrame, type CameraBasis } from './camera';
import { compareSplitUniform } from './compare-split';
import { cutNormal } from './cut-plane';
import type { FrameFieldValues } from './frame-uniforms';
import { ALBEDO, AMBIENT, BACKGROUND, textureRepeat } from './look';
import { torusScreenRect, type PixelRect } from './screen-bound';
import { shaderVariant, type ShaderVariant } from './shader-variant';
import { DEFAULT_VIEW_DIRECTION, poseAt, type Filter, type SceneState } from './state';

/**
 * Everything one frame's uniforms hold (the WGSL `Frame` struct): the camera in the torus's own
 * frame scaled so that R = 1, the light, the look, and the traced viewport.
 */
export interface FrameValues extends FrameFieldValues {
  /** Camera basis in the torus frame. */
  readonly cameraRight: Vec3;
  readonly cameraUp: Vec3;
  readonly cameraForward: Vec3;
  /** Torus centre minus eye, as components along (forward, right, up), R = 1 units. */
  readonly centreInCamera: Vec3;
  /** r / R. */
  readonly minorRadius: number;
  /** The camera's picture in pixels (the drawing buffer, or its scaled size). */
  readonly viewportSize: readonly [number, number];
  /** Where the render target's pixel (0, 0) lies in that picture, and the target's viewport. */
  readonly pixelOrigin: readonly [number, number];
  readonly targetSize: readonly [number, number];
}

/** The camera position: the state's, or the fitted default view for this aspect. */
export function resolveEye(state: SceneState, aspect: number): Vec3 {
  return (
    state.eye ??
    fittedEye(state.target, DEFAULT_VIEW_DIRECTION, state.majorRadius + state.minorRadius, state.fov, aspect)
  );
}

/** One frame of the torus picture: its uniforms, shader variant, traced size and rectangle. */
export interface FramePlan {
  readonly values: FrameValues;
  readonly variant: ShaderVariant;
  /** The picture traced: the drawing buffer, or a scaled copy of its view to be stretched over it. */
  readonly size: { readonly width: number; readonly height: number };
  /** Below 1: `size` is the drawing buffer scaled by this, upscaled afterwards. */
  readonly scale: number;
  /** Pixels of `size` that can show the torus; the rest are cleared to `clear`. */
  readonly rect: PixelRect;
  /** What a miss writes in this view (RGBA; linear light in the shaded view, else as stored). */
  readonly clear: readonly [number, number, number, number];
  readonly filter: Filter;
  /**
   * What the surface's place on screen depends on (camera, torus, pose, cut, traced size, solver):
   * frames with the same geometry find the same hit at every pixel. A torus spun about its own
   * axis stands where it was whatever the spin.
   */
  readonly geometry: string;
}

/** The traced size of a `width`×`height` drawing buffer at render scale `scale` (at least 1×1). */
export function scaledSize(width: number, height: number, scale: number): { width: number; height: number } {
  if (scale >= 1) return { width, height };
  return { width: Math.max(1, Math.round(width * scale)), height: Math.max(1, Math.round(height * scale)) };
}

export function framePlan(
  state: SceneState,
  seconds: number,
  canvasWidth: number,
  canvasHeight: number,
  scale = 1,
): FramePlan {
  const view = frameView(state, seconds, canvasWidth / canvasHeight);
  const { width, height } = scaledSize(canvasWidth, canvasHeight, scale);
  const values = valuesOf(state, view, width, height, canvasWidth / canvasHeight);
  // The baseline is traced as published, over the whole frame, so that its misses count too.
  const rect =
    state.solver === 'classic' || state.compare
      ? { x: 0, y: 0, width, height }
      : torusScreenRect(
          view.basis,
          view.eye,
          view.worldFromObject,
          state.majorRadius,
          state.minorRadius,
          state.fov,
          width,
          height,
        );
  return {
    values,
    variant: shaderVariant(state),
    size: { width, height },
    scale: Math.min(1, scale),
    rect,
    clear: missColour(state),
    filter: state.filter,
    geometry: geometryOf(state, seconds, view.eye, width, height),
  };
}

function geometryOf(state: SceneState, seconds: number, eye: Vec3, width: number, height: number): string {
  const pose = poseAt(state, seconds);
  const spin = state.spinAxis === 'world' ? pose.spin : 0;
  const { majorRadius, minorRadius, target, fov, solver, spinAxis, cut, compare, split } = state;
  return JSON.stringify([
    majorRadius,
    minorRadius,
    eye,
    target,
    fov,
    pose.tilt,
    spinAxis,
    spin,
    cut,
    width,
    height,
    solver,
    compare && split,
  ]);
}

/** What a pixel whose ray misses shows, per view: linear light when shaded, else as stored. */
export function missColour(state: SceneState): [number, number, number, number] {
  switch (state.view) {
    case 'shaded':
      return [...BACKGROUND, 1];
    case 'uv':
      return [0, 0, 1, 1];
    default:
      return [0, 0, 0, 1];
  }
}

export function frameValues(state: SceneState, seconds: number, width: number, height: number): FrameValues {
  return valuesOf(state, frameView(state, seconds, width / height), width, height, width / height);
}

/** The camera and the torus's pose of one frame, shared by its uniforms and its screen bound. */
interface FrameView {
  readonly eye: Vec3;
  readonly basis: CameraBasis;
  readonly worldFromObject: Mat3;
  readonly light: readonly [number, number];
}

function frameView(state: SceneState, seconds: number, aspect: number): FrameView {
  const pose = poseAt(state, seconds);
  const eye = resolveEye(state, aspect);
  return {
    eye,
    basis: cameraBasis(eye, state.target),
    worldFromObject: worldFromObject(pose.tilt, pose.spin, state.spinAxis),
    light: pose.light,
  };
}

function valuesOf(state: SceneState, view: FrameView, width: number, height: number, aspect: number): FrameValues {
  const pose3 = view.worldFromObject;
  const trace = traceFrame(view.basis, view.eye, pose3, state.majorRadius, state.fov, aspect);
  const light = fromAzimuthElevation(view.light[0], view.light[1]);
  const lightInObject = state.lightFrame === 'object' ? light : apply(transpose(pose3), light);
  return {
    cameraRight: trace.right,
    tanHalfFovX: trace.tanHalfFovX,
    cameraUp: trace.up,
    tanHalfFovY: trace.tanHalfFovY,
    cameraForward: trace.forward,
    minorRadius: state.minorRadius / state.majorRadius,
    centreInCamera: trace.centreInCamera,
    majorRadius: state.majorRadius,
    eyeInObject: trace.eyeInObject,
    ambient: AMBIENT,
    lightInObject,
    shininess: state.shininess,
    albedo: ALBEDO,
    worldFromObject: pose3,
    textureRepeat: textureRepeat(state.majorRadius, state.minorRadius),
    viewportSize: [width, height],
    background: BACKGROUND,
    pixelOrigin: [0, 0],
    targetSize: [width, height],
    cutNormal: cutNormal(trace.eyeInObject, trace.up),
    compareSplit: compareSplitUniform(state),
  };
}
