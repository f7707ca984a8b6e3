// The accuracy stress scenes of ring tori: camera distance 1.5 to 100 000 radii (fov narrowed so the
// torus fills the frame), r/R 0.002 to 0.95, edge-on, down the axis, inside the hole and the tube,
// grazing the top of the tube, world scales 1e-3 to 1e3, tilted and spun, square and non-square
// canvases. The rest of the family (thinner and fatter tubes, horn and spindle tori, the cut) has
// its scenes in family-scenes.ts.

import type { ReferenceScene } from '../../oracles/reference-tracer';
import { fromAzimuthElevation, scale, type Vec3 } from '../../../src/math/vec3';

export interface StressScene extends ReferenceScene {
  readonly name: string;
  readonly what: string;
}

interface SceneSpec {
  readonly name: string;
  readonly what: string;
  /** World scale R (default 1). */
  readonly R?: number;
  /** r / R. */
  readonly ratio: number;
  /** Eye and target in units of R. */
  readonly eye: Vec3;
  readonly target?: Vec3;
  /** Vertical fov; by default fitted so that the torus fills the frame. */
  readonly fov?: number;
  readonly tilt?: number;
  readonly spin?: number;
  readonly size?: readonly [number, number];
  /** The contract's cut (`cut=1`). */
  readonly cut?: boolean;
}

export function scene(spec: SceneSpec): StressScene {
  const R = spec.R ?? 1;
  const target = spec.target ?? [0, 0, 0];
  const distance = Math.hypot(spec.eye[0] - target[0], spec.eye[1] - target[1], spec.eye[2] - target[2]);
  const [width, height] = spec.size ?? [240, 180];
  const fitted = (2 * Math.atan((1.08 * (1 + spec.ratio)) / Math.max(distance, 1e-9)) * 180) / Math.PI;
  return {
    name: spec.name,
    what: spec.what,
    majorRadius: R,
    minorRadius: spec.ratio * R,
    eye: spec.eye.map((c) => c * R) as unknown as Vec3,
    target: target.map((c) => c * R) as unknown as Vec3,
    fov: spec.fov ?? Math.min(120, fitted),
    tilt: spec.tilt ?? 0,
    spin: spec.spin ?? 0,
    width,
    height,
    cut: spec.cut ?? false,
  };
}

/** Unit direction from azimuth and elevation in degrees, times `distance`. */
export function from(distance: number, azimuth: number, elevation: number): Vec3 {
  return scale(fromAzimuthElevation(azimuth, elevation), distance);
}

export const STRESS_SCENES: readonly StressScene[] = [
  scene({ name: 'near-1.5', what: 'camera 1.5 radii from the centre', ratio: 0.4, eye: from(1.5, 20, 35) }),
  scene({ name: 'near-3', what: 'camera 3 radii away', ratio: 0.4, eye: from(3, -30, 30), tilt: 15 }),
  scene({ name: 'mid-10', what: 'camera 10 radii away', ratio: 0.25, eye: from(10, 60, 25) }),
  scene({ name: 'far-50', what: 'camera 50 radii away', ratio: 0.4, eye: from(50, 15, 28) }),
  scene({ name: 'far-200', what: 'camera 200 radii away, r/R 0.1', ratio: 0.1, eye: from(200, -70, 40) }),
  scene({ name: 'far-2000', what: 'camera 2000 radii away', ratio: 0.4, eye: from(2000, 30, 33) }),
  scene({ name: 'far-2000-thin', what: '2000 radii away, r/R 0.03', ratio: 0.03, eye: from(2000, 110, 55) }),
  scene({ name: 'far-1e4', what: 'camera 10⁴ radii away', ratio: 0.3, eye: from(1e4, 40, 30), fov: 0.03 }),
  scene({ name: 'far-1e5', what: 'camera 10⁵ radii away, fov 0.01°', ratio: 0.4, eye: from(1e5, -35, 60), fov: 0.01 }),
  scene({ name: 'thin-0.002-whole', what: 'r/R 0.002, whole torus', ratio: 0.002, eye: from(2.2, 10, 50) }),
  scene({
    name: 'thin-0.002-close',
    what: 'r/R 0.002, close to the tube',
    ratio: 0.002,
    eye: [1.004, 0.006, -0.03],
    target: [1, 0, 0.02],
    fov: 60,
  }),
  scene({ name: 'thin-0.01', what: 'r/R 0.01 from 4 radii', ratio: 0.01, eye: from(4, 40, 20), fov: 35 }),
  scene({ name: 'thin-0.03-near', what: 'r/R 0.03 from 1.5 radii', ratio: 0.03, eye: from(1.5, -50, 15), fov: 80 }),
  scene({ name: 'fat-0.95', what: 'r/R 0.95', ratio: 0.95, eye: from(5, 25, 40) }),
  scene({ name: 'edge-on', what: 'edge-on, eye in the equatorial plane', ratio: 0.4, eye: from(4, 35, 0) }),
  scene({ name: 'edge-on-far', what: 'edge-on from 300 radii', ratio: 0.2, eye: from(300, -20, 0) }),
  scene({ name: 'down-axis', what: 'straight down the axis', ratio: 0.4, eye: [0, 4, 0] }),
  scene({ name: 'down-axis-far', what: 'down the axis from 500 radii', ratio: 0.15, eye: [0, 500, 0] }),
  scene({
    name: 'inside-hole',
    what: 'camera at the centre of the hole',
    ratio: 0.4,
    eye: [0, 0, 0],
    target: [1, 0.1, 0.4],
    fov: 100,
  }),
  scene({
    name: 'inside-hole-off',
    what: 'camera in the hole, off centre',
    ratio: 0.3,
    eye: [0.3, 0.12, -0.2],
    target: [-1, -0.2, 0.6],
    fov: 90,
  }),
  scene({
    name: 'inside-tube',
    what: 'camera on the tube centre, looking along it',
    ratio: 0.3,
    eye: [1, 0, 0],
    target: [0.9, 0.02, 0.6],
    fov: 100,
  }),
  scene({
    name: 'inside-tube-wall',
    what: 'camera inside the tube near its wall',
    ratio: 0.25,
    eye: [1.18, 0.1, 0.05],
    target: [0.4, -0.1, 0.5],
    fov: 110,
  }),
  scene({
    name: 'graze-top',
    what: 'eye in the plane touching the top of the tube',
    ratio: 0.3,
    eye: [-3.5, 0.3, 0.8],
    target: [1, 0.3, 0],
  }),
  scene({
    name: 'graze-top-far',
    what: 'grazing the top from 60 radii',
    ratio: 0.2,
    eye: [-60, 0.2, 5],
    target: [0, 0.2, 0],
    fov: 2.4,
  }),
  scene({ name: 'scale-1e-3', what: 'world scale R = 1e-3', R: 1e-3, ratio: 0.35, eye: from(5, 50, 30), tilt: 20 }),
  scene({ name: 'scale-1e3', what: 'world scale R = 1e3', R: 1e3, ratio: 0.45, eye: from(8, -40, 25), spin: 30 }),
  scene({ name: 'tilted-spun', what: 'tilt 63°, spin -37°', ratio: 0.4, eye: from(4, 10, 20), tilt: 63, spin: -37 }),
  scene({
    name: 'tilted-spun-far',
    what: 'tilt -25°, spin 140° from 300 radii',
    ratio: 0.3,
    eye: from(300, 75, 10),
    tilt: -25,
    spin: 140,
  }),
  scene({
    name: 'wide-canvas',
    what: 'non-square canvas 320×120',
    ratio: 0.4,
    eye: from(3.5, 0, 20),
    size: [320, 120],
  }),
  scene({
    name: 'tall-canvas',
    what: 'non-square canvas 120×260',
    ratio: 0.3,
    eye: from(6, 45, 60),
    tilt: 80,
    size: [120, 260],
  }),
];

/** The app's URL parameters for the torus, camera and canvas of a reference scene. */
export function referenceSceneParams(s: ReferenceScene): Record<string, string> {
  return {
    R: String(s.majorRadius),
    r: String(s.minorRadius),
    eye: s.eye.join(','),
    target: s.target.join(','),
    fov: String(s.fov),
    tilt: String(s.tilt),
    spin: String(s.spin),
    spinAxis: s.spinAxis ?? 'world',
    size: `${s.width}x${s.height}`,
    cut: s.cut ? '1' : '0',
  };
}

/** The app's URL parameters for a stress scene in the normal view. */
export function sceneParams(s: StressScene, solver: 'robust' | 'classic'): Record<string, string> {
  return { ...referenceSceneParams(s), view: 'normal', animate: '0', solver };
}
