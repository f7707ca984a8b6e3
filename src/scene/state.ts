// The scene state: everything a picture depends on, in the units and names of the scene contract
// (docs/scene-contract.md). Angles in degrees; radii and positions in world units.

import type { SpinAxis } from '../math/rotation';
import type { Vec3 } from '../math/vec3';

export { SPIN_AXES, type SpinAxis } from '../math/rotation';

/** The contract's views, then `shadow`: lit 1, facing away 0.5, in the torus's shadow 0.25. */
export const VIEWS = ['shaded', 'normal', 'mask', 'uv', 'depth', 'shadow'] as const;
export const FILTERS = ['nearest', 'linear', 'trilinear', 'anisotropic'] as const;
export const LIGHT_FRAMES = ['object', 'world'] as const;
export const SOLVERS = ['robust', 'classic'] as const;
export const BUILT_IN_PATTERNS = ['checkered', 'geometric', 'waves'] as const;

export type View = (typeof VIEWS)[number];
export type Filter = (typeof FILTERS)[number];
export type LightFrame = (typeof LIGHT_FRAMES)[number];
export type Solver = (typeof SOLVERS)[number];

export interface CanvasSize {
  readonly width: number;
  readonly height: number;
}

export interface SceneState {
  readonly majorRadius: number;
  readonly minorRadius: number;
  /** Camera position; `null` frames the torus from the default direction for the canvas aspect. */
  readonly eye: Vec3 | null;
  readonly target: Vec3;
  /** Vertical field of view. */
  readonly fov: number;
  readonly tilt: number;
  readonly spin: number;
  /** What the spin turns about: the torus's own axis, or the world's vertical (a tilted torus precesses). */
  readonly spinAxis: SpinAxis;
  /** Direction towards the light: azimuth and elevation. */
  readonly light: readonly [number, number];
  readonly lightFrame: LightFrame;
  readonly pattern: string;
  readonly texture: boolean;
  readonly view: View;
  readonly aa: boolean;
  readonly filter: Filter;
  /** Fixed drawing-buffer size in device pixels; `null` fills the page area. */
  readonly size: CanvasSize | null;
  /** `false` holds time still. */
  readonly animate: boolean;
  /** Degrees per second of animated time. */
  readonly spinSpeed: number;
  readonly tiltSpeed: number;
  readonly lightSpeed: number;
  /** Diagnostic: the intersection routine (`classic` is the closed-form baseline). */
  readonly solver: Solver;
  /** Show the frame-time display. */
  readonly stats: boolean;
  /** Blinn–Phong highlight, and its exponent. */
  readonly specular: boolean;
  readonly shininess: number;
  /** Shadow rays against the torus itself. */
  readonly shadows: boolean;
  /** The half of space on the eye's side of the axial plane facing it is removed (src/scene/cut-plane.ts). */
  readonly cut: boolean;
  /** The split picture: the classic solver left of the divider, the robust one right of it. */
  readonly compare: boolean;
  /** The divider's place, a fraction 0–1 of the picture's width (src/scene/compare-split.ts). */
  readonly split: number;
}

export const DEFAULT_MINOR_RATIO = 0.4;
export const MIN_MINOR_RATIO = 1e-4;
/** The family goes on past the horn torus (r = R) to spindle tori up to r = 3R. */
export const MAX_MINOR_RATIO = 3;
export const MAX_COORDINATE = 1e6;
export const MAX_CANVAS_SIZE = 4096;
export const SHININESS_RANGE = [1, 1000] as const;
export const SPEED_LIMIT = 3600;

export const DEFAULT_STATE: SceneState = {
  majorRadius: 1,
  minorRadius: DEFAULT_MINOR_RATIO,
  eye: null,
  target: [0, 0, 0],
  fov: 45,
  tilt: 28,
  spin: 20,
  spinAxis: 'torus',
  light: [30, 30],
  lightFrame: 'object',
  pattern: 'checkered',
  texture: true,
  view: 'shaded',
  aa: true,
  filter: 'nearest',
  size: null,
  animate: true,
  spinSpeed: 24,
  tiltSpeed: 0,
  lightSpeed: 0,
  solver: 'robust',
  stats: true,
  specular: true,
  shininess: 40,
  shadows: true,
  cut: false,
  compare: false,
  split: 0.5,
};

/**
 * What a link written before links carried every parameter meant by leaving one out: the defaults
 * it was made against (spun about the vertical, the light lower). A non-empty query without
 * `spinAxis` is such a link.
 */
export const OLDER_LINK_DEFAULTS: Partial<SceneState> = { spinAxis: 'world', light: [30, 10] };

/** Direction the default camera looks from, relative to the target. */
export const DEFAULT_VIEW_DIRECTION: Vec3 = [0, 0.55, 1];

/** The angles of the pose after `seconds` of animated time. */
export function poseAt(
  state: SceneState,
  seconds: number,
): { tilt: number; spin: number; light: readonly [number, number] } {
  return {
    tilt: state.tilt + state.tiltSpeed * seconds,
    spin: state.spin + state.spinSpeed * seconds,
    light: [state.light[0] + state.lightSpeed * seconds, state.light[1]],
  };
}

/** Angles folded into (-180, 180], so that a long session keeps short, exact URL values. */
export function wrapDegrees(a: number): number {
  return a - 360 * Math.ceil((a - 180) / 360);
}

/** The state with the pose after `seconds` of animated time made its time-0 pose. */
export function foldPose(state: SceneState, seconds: number): SceneState {
  if (seconds === 0) return state;
  const pose = poseAt(state, seconds);
  return {
    ...state,
    tilt: wrapDegrees(pose.tilt),
    spin: wrapDegrees(pose.spin),
    light: [wrapDegrees(pose.light[0]), pose.light[1]],
  };
}
