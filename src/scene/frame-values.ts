// Everything one frame's uniforms hold, derived in double precision from the scene state, the
// animated time and the drawing-buffer size.

import { apply, transpose, worldFromObject, type Mat3 } from '../math/rotation';
import { fromAzimuthElevation, type Vec3 } from '../math/vec3';
import { cameraBasis, fittedEye, traceFrame, type CameraBasis } from './camera';
import type { FrameValues } from './frame-uniforms';
import { ALBEDO, AMBIENT, BACKGROUND, textureRepeat } from './look';
import { encodeSrgbColour } from './colour';
import { torusScreenRect, type PixelRect } from './screen-bound';
import { shaderVariant, type ShaderVariant } from './shader-variant';
import { DEFAULT_VIEW_DIRECTION, poseAt, type Filter, type SceneState } from './state';

/** The camera position: the state's, or the fitted default view for this aspect. */
export function resolveEye(state: SceneState, aspect: number): Vec3 {
  return (
    state.eye ??
    fittedEye(state.target, DEFAULT_VIEW_DIRECTION, state.majorRadius + state.minorRadius, state.fov, aspect)
  );
}

/** One frame of the torus pass: its uniforms, shader variant, traced rectangle and clear colour. */
export interface FramePlan {
  readonly values: FrameValues;
  readonly variant: ShaderVariant;
  /** Pixels that can show the torus; the rest are cleared to `clear`. */
  readonly rect: PixelRect;
  /** What a miss writes in this view (RGBA, as stored). */
  readonly clear: readonly [number, number, number, number];
  readonly filter: Filter;
}

export function framePlan(state: SceneState, seconds: number, width: number, height: number): FramePlan {
  const view = frameView(state, seconds, width / height);
  const values = valuesOf(state, view, width, height);
  // The baseline is traced as published, over the whole frame, so that its misses count too.
  const rect =
    state.solver === 'classic'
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
  return { values, variant: shaderVariant(state), rect, clear: missColour(state), filter: state.filter };
}

/** The stored colour of a pixel whose ray misses, per view (see the scene contract). */
export function missColour(state: SceneState): [number, number, number, number] {
  switch (state.view) {
    case 'shaded':
      return [...encodeSrgbColour(BACKGROUND), 1];
    case 'uv':
      return [0, 0, 1, 1];
    default:
      return [0, 0, 0, 1];
  }
}

export function frameValues(state: SceneState, seconds: number, width: number, height: number): FrameValues {
  return valuesOf(state, frameView(state, seconds, width / height), width, height);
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
    worldFromObject: worldFromObject(pose.tilt, pose.spin),
    light: pose.light,
  };
}

function valuesOf(state: SceneState, view: FrameView, width: number, height: number): FrameValues {
  const pose3 = view.worldFromObject;
  const trace = traceFrame(view.basis, view.eye, pose3, state.majorRadius, state.fov, width / height);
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
    background: encodeSrgbColour(BACKGROUND),
    backgroundLinear: BACKGROUND,
  };
}
