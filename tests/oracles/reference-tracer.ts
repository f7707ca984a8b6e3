// Float64 reference renderer of the scene contract, independent of the shader's algorithm: the
// contract's camera rays, moved into the torus frame in double precision and sphere-traced on the
// exact distance to the surface (family-surface.ts: the ring, or a spindle's apple and lemon),
// which is 1-Lipschitz, so a step of it never crosses the surface. A pixel is ambiguous when, with
// r scaled by 1 ± 0.001, its hit/miss flips or its first-hit distance jumps by more than 1 % (a ray
// grazing a tube that float32 cannot decide), or when its ray passes within 1e-3·r of a singular
// point. With the cut, only the half of space the cut keeps is traced.

import { cameraBasis, primaryRayDir } from '../../src/scene/camera';
import { apply, transpose, worldFromObject, type SpinAxis } from '../../src/math/rotation';
import { add, dot, scale, sub, type Vec3 } from '../../src/math/vec3';
import { cutNormal } from '../../src/scene/cut-plane';
import { singularPoints, surfaceDistance, surfaceNormal } from './family-surface';

export interface ReferenceScene {
  readonly majorRadius: number;
  readonly minorRadius: number;
  readonly eye: Vec3;
  readonly target: Vec3;
  readonly fov: number;
  readonly tilt: number;
  readonly spin: number;
  /** What the spin turns about (default: the world's vertical). */
  readonly spinAxis?: SpinAxis;
  readonly width: number;
  readonly height: number;
  /** The contract's cut: the half of space on the eye's side of the axial plane is removed. */
  readonly cut?: boolean;
}

/** Relative change of r for the ambiguity test, and the distance jump that counts. */
export const AMBIGUITY_RADIUS_CHANGE = 1e-3;
export const AMBIGUITY_DISTANCE_JUMP = 0.01;
const MAX_STEPS = 200_000;

/** Within this fraction of r of a singular point a ray's pixel is left out. */
export const SINGULAR_CLEARANCE = 1e-3;

/** Signed distance to the outer part of the surface (the ring torus's tube) in the R = 1 frame. */
export function torusDistance(p: Vec3, rho: number): number {
  return Math.hypot(Math.hypot(p[0], p[2]) - 1, p[1]) - rho;
}

/** The contract's unit normal at a surface point p (R = 1 frame), on the outer part or the lemon. */
export function referenceNormal(p: Vec3, rho: number): Vec3 {
  return surfaceNormal(p, rho);
}

/** The span [from, to] of t on o + t·d inside the half dot(p, keep) ≤ 0, or null if none. */
function keptSpan(o: Vec3, d: Vec3, keep: Vec3 | null): [number, number] | null {
  if (!keep) return [Number.NEGATIVE_INFINITY, Number.POSITIVE_INFINITY];
  const height = dot(o, keep);
  const rate = dot(d, keep);
  if (rate === 0) return height <= 0 ? [Number.NEGATIVE_INFINITY, Number.POSITIVE_INFINITY] : null;
  const crossing = -height / rate;
  return rate > 0 ? [Number.NEGATIVE_INFINITY, crossing] : [crossing, Number.POSITIVE_INFINITY];
}

/**
 * First t > 0 of o + t·d (|d| = 1) on the torus, by sphere tracing from the bounding sphere. The
 * trace runs along the ray re-origined at its closest approach to the centre, where every
 * coordinate is O(1) however far the eye is (at 10⁵ radii |o|² would lose the sphere's entry).
 */
export function sphereTrace(
  o: Vec3,
  d: Vec3,
  rho: number,
  keep: Vec3 | null = null,
): { t: number | null; unresolved: boolean } {
  const closest = -dot(o, d);
  const centre = add(o, scale(d, closest));
  const disc = (1 + rho) ** 2 - dot(centre, centre);
  const kept = keptSpan(centre, d, keep);
  if (disc <= 0 || !kept) return { t: null, unresolved: false };
  const half = Math.min(Math.sqrt(disc), kept[1]);
  if (closest + half <= 0) return { t: null, unresolved: false };
  // Converged within a billionth of the tube radius.
  const epsilon = 1e-9 * rho;
  let s = Math.max(-closest, -Math.sqrt(disc), kept[0]);
  for (let step = 0; step < MAX_STEPS; step++) {
    if (s > half) return { t: null, unresolved: false };
    const h = surfaceDistance(add(centre, scale(d, s)), rho);
    if (h <= epsilon) return { t: s + closest, unresolved: false };
    s += h;
  }
  return { t: null, unresolved: true };
}

/**
 * Whether the ray o + t·d passes within SINGULAR_CLEARANCE·rho of a singular point before its hit
 * at `hit` (0 < t ≤ hit + the clearance; a miss passes the whole ray).
 */
export function passesSingularPoint(o: Vec3, d: Vec3, rho: number, hit: number | null): boolean {
  const until = (hit ?? Number.POSITIVE_INFINITY) + SINGULAR_CLEARANCE * rho;
  return singularPoints(rho).some((point) => {
    const along = Math.min(Math.max(dot(sub(point, o), d), 0), until);
    const gap = sub(add(o, scale(d, along)), point);
    return Math.hypot(...gap) <= SINGULAR_CLEARANCE * rho;
  });
}

export interface ReferenceImage {
  readonly width: number;
  readonly height: number;
  /** 1 where the ray hits. */
  readonly hit: Uint8Array;
  /** 1 where the pixel is left out as ambiguous. */
  readonly ambiguous: Uint8Array;
  /** World normal per pixel (xyz), zero for misses. */
  readonly normal: Float64Array;
  /** World distance from the eye per pixel, NaN for misses. */
  readonly distance: Float64Array;
}

/**
 * Rays of the scene's pixels in the torus's R = 1 frame, the map of normals back to world, and the
 * cut's normal in the torus frame (the kept half is dot(p, keep) ≤ 0; null without the cut).
 */
export function referenceCamera(scene: ReferenceScene): {
  ray(i: number, j: number): { origin: Vec3; dir: Vec3 };
  toWorld(n: Vec3): Vec3;
  readonly keep: Vec3 | null;
} {
  const pose = worldFromObject(scene.tilt, scene.spin, scene.spinAxis);
  const objectFromWorld = transpose(pose);
  const basis = cameraBasis(scene.eye, scene.target);
  const origin = scale(apply(objectFromWorld, scene.eye), 1 / scene.majorRadius);
  return {
    keep: scene.cut ? cutNormal(origin, apply(objectFromWorld, basis.up)) : null,
    ray: (i, j) => ({
      origin,
      dir: apply(objectFromWorld, primaryRayDir(basis, i, j, scene.width, scene.height, scene.fov)),
    }),
    toWorld: (n) => apply(pose, n),
  };
}

/** The reference's answer for one pixel: hit, ambiguity, world distance and world normal. */
export interface ReferencePixel {
  readonly hit: boolean;
  readonly ambiguous: boolean;
  /** World distance from the eye; NaN for a miss. */
  readonly distance: number;
  /** World normal; null for a miss. */
  readonly normal: Vec3 | null;
}

/** Traces pixel (i, j) of `scene`, with `camera` made once per scene by referenceCamera. */
export function referencePixel(
  scene: ReferenceScene,
  camera: ReturnType<typeof referenceCamera>,
  i: number,
  j: number,
): ReferencePixel {
  const rho = scene.minorRadius / scene.majorRadius;
  const ray = camera.ray(i, j);
  const main = sphereTrace(ray.origin, ray.dir, rho, camera.keep);
  const thinner = sphereTrace(ray.origin, ray.dir, rho * (1 - AMBIGUITY_RADIUS_CHANGE), camera.keep);
  const thicker = sphereTrace(ray.origin, ray.dir, rho * (1 + AMBIGUITY_RADIUS_CHANGE), camera.keep);
  const hits = [main.t, thinner.t, thicker.t].map((t) => t !== null);
  const jumps =
    main.t !== null &&
    [thinner.t, thicker.t].some(
      (t) => t !== null && Math.abs(t - (main.t ?? 0)) > AMBIGUITY_DISTANCE_JUMP * (main.t ?? 0),
    );
  const singular = passesSingularPoint(ray.origin, ray.dir, rho, main.t);
  const ambiguous =
    main.unresolved || thinner.unresolved || thicker.unresolved || hits.some((h) => h !== hits[0]) || jumps || singular;
  if (main.t === null) return { hit: false, ambiguous, distance: Number.NaN, normal: null };
  return {
    hit: true,
    ambiguous,
    distance: main.t * scene.majorRadius,
    normal: camera.toWorld(referenceNormal(add(ray.origin, scale(ray.dir, main.t)), rho)),
  };
}

export function renderReference(scene: ReferenceScene): ReferenceImage {
  const { width, height } = scene;
  const hit = new Uint8Array(width * height);
  const ambiguous = new Uint8Array(width * height);
  const normal = new Float64Array(width * height * 3);
  const distance = new Float64Array(width * height).fill(Number.NaN);
  const camera = referenceCamera(scene);
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const at = j * width + i;
      const pixel = referencePixel(scene, camera, i, j);
      ambiguous[at] = pixel.ambiguous ? 1 : 0;
      if (pixel.normal) {
        hit[at] = 1;
        distance[at] = pixel.distance;
        normal.set(pixel.normal, at * 3);
      }
    }
  }
  return { width, height, hit, ambiguous, normal, distance };
}

/** What the light does at a pixel, as the `shadow` view shows it. */
export const Lighting = { Miss: 0, Lit: 1, FacingAway: 2, Shadowed: 3 } as const;

/**
 * The reference shadow mask: for each pixel's first hit, whether it faces the light (with the
 * normal on the side the eye sees) and whether the torus blocks the light, by sphere tracing
 * from 1e-7·r off the surface. `toLight` is the unit light direction in the torus frame.
 */
export function renderReferenceShadows(scene: ReferenceScene, toLight: Vec3): Uint8Array {
  const rho = scene.minorRadius / scene.majorRadius;
  const camera = referenceCamera(scene);
  const out = new Uint8Array(scene.width * scene.height);
  for (let j = 0; j < scene.height; j++) {
    for (let i = 0; i < scene.width; i++) {
      const ray = camera.ray(i, j);
      const hit = sphereTrace(ray.origin, ray.dir, rho, camera.keep);
      if (hit.t === null) continue;
      const p = add(ray.origin, scale(ray.dir, hit.t));
      const n = referenceNormal(p, rho);
      const facing = dot(n, ray.dir) > 0 ? scale(n, -1) : n;
      if (dot(facing, toLight) <= 0) {
        out[j * scene.width + i] = Lighting.FacingAway;
        continue;
      }
      const blocked = sphereTrace(add(p, scale(facing, 1e-7 * rho)), toLight, rho, camera.keep);
      out[j * scene.width + i] = blocked.t !== null || blocked.unresolved ? Lighting.Shadowed : Lighting.Lit;
    }
  }
  return out;
}
