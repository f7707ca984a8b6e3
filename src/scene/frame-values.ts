// Everything one frame's uniforms hold, derived in double precision from the scene state, the
// animated time and the drawing-buffer size.

import { apply, transpose, worldFromObject } from '../math/rotation';
import type { Vec3 } from '../math/vec3';
import { cameraBasis, fittedEye, traceFrame } from './camera';
import type { FrameValues } from './frame-uniforms';
import { ALBEDO, AMBIENT, BACKGROUND, textureRepeat } from './look';
import { DEFAULT_VIEW_DIRECTION, VIEWS, poseAt, type SceneState } from './state';

/** Bit flags of `Frame.flags`, spelled as FLAG_* in shaders/bindings.wgsl. */
export const FLAGS = { texture: 1 } as const;

/** The camera position: the state's, or the fitted default view for this aspect. */
export function resolveEye(state: SceneState, aspect: number): Vec3 {
  return (
    state.eye ??
    fittedEye(state.target, DEFAULT_VIEW_DIRECTION, state.majorRadius + state.minorRadius, state.fov, aspect)
  );
}

/** Unit vector towards the light for (azimuth, elevation) in degrees, as in the contract. */
export function lightDirection(azimuth: number, elevation: number): Vec3 {
  const az = (azimuth * Math.PI) / 180;
  const el = (elevation * Math.PI) / 180;
  return [Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az)];
}

export function frameValues(state: SceneState, seconds: number, width: number, height: number): FrameValues {
  const pose = poseAt(state, seconds);
  const pose3 = worldFromObject(pose.tilt, pose.spin);
  const aspect = width / height;
  const eye = resolveEye(state, aspect);
  const trace = traceFrame(cameraBasis(eye, state.target), eye, pose3, state.majorRadius, state.fov, aspect);
  const light = lightDirection(pose.light[0], pose.light[1]);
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
    view: VIEWS.indexOf(state.view),
    albedo: ALBEDO,
    flags: state.texture ? FLAGS.texture : 0,
    worldFromObject: pose3,
    textureRepeat: textureRepeat(state.majorRadius, state.minorRadius),
    viewportSize: [width, height],
    background: BACKGROUND,
    shininess: 0,
  };
}
