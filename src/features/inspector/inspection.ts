// What the ray inspector reports about one pixel, as plain data (torusApp.inspect and the panel):
// the GPU's rows (src/gpu/ray-inspector.ts) in world units and words, beside the float64
// reference of the same ray (src/scene/pixel-ray.ts). Distances are world distances from the eye
// along the unit ray; roots are those ahead of the eye, ascending.

import { quarticRealRoots, type QuarticCoefficients } from './depressed-quartic';
import { apply } from '../../math/rotation';
import { normalize, scale, type Vec3 } from '../../math/vec3';
import type { GpuSession } from '../../gpu/gpu-session';
import { rayInspectorOf, type InspectionRows } from './ray-pass';
import { frameValues } from '../../scene/frame-values';
import { pixelRay, type PixelRay } from './pixel-ray';
import { solverAt } from '../../scene/compare-split';
import { shaderVariant } from '../../scene/shader-variant';
import type { SceneState } from '../../scene/state';

export type MissReason = 'outside the bound' | 'no real root' | 'roots only behind the eye';

export interface RayInspection {
  readonly pixel: readonly [number, number];
  readonly hit: boolean;
  /** From the same solve that drew the pixel; null on a miss. */
  readonly t: number | null;
  /** Which solve drew the pixel: the straight-line march, or the full search where it was undecided. */
  readonly solvedBy: 'march' | 'full search' | 'classic';
  /** In the split picture (compare=1), the divider's side the pixel lies on; null without a split. */
  readonly side: 'left' | 'right' | null;
  readonly miss: MissReason | null;
  readonly point: { readonly object: Vec3; readonly world: Vec3 } | null;
  /** World, unit. */
  readonly normal: Vec3 | null;
  /** Radians: phi around the axis, theta around the tube. */
  readonly angles: { readonly phi: number; readonly theta: number } | null;
  readonly uv: readonly [number, number] | null;
  /** Where the repeated pattern is sampled, in texels of the pattern image, and its size. */
  readonly texel: { readonly coordinate: readonly [number, number]; readonly size: readonly [number, number] } | null;
  /** Linear RGB: the pattern's sample (or the plain colour) and what the pixel's centre ray shows. */
  readonly colour: { readonly sampled: Vec3; readonly shown: Vec3 } | null;
  /** The light of the centre ray: ambient and diffuse factors, the highlight, and shadow. */
  readonly light: {
    readonly ambient: number;
    readonly diffuse: number;
    readonly highlight: number;
    readonly inShadow: boolean;
    readonly facingAway: boolean;
  } | null;
  /** The pixel is one the anti-aliasing traces again: what it shows blends several rays. */
  readonly antialiased: boolean;
  readonly roots: { readonly robust: number[]; readonly classic: number[]; readonly reference: number[] };
  /** Where the solvers' roots and the reference's differ, in words; empty when they agree. */
  readonly disagreements: string[];
  /** Roots within this world distance (plus SAME_ROOT of their distance) count as the same root. */
  readonly rootTolerance: number;
  /** F along the ray for plotting: t⁴ + A t² + B t + C in the R = 1 frame (float64), t = tMin the eye. */
  readonly quartic: {
    readonly coefficients: QuarticCoefficients;
    readonly tMin: number;
    readonly span: readonly [number, number];
    readonly majorRadius: number;
  };
}

/** Roots within this fraction of the distance (and of r) count as the same root. */
export const SAME_ROOT = 1e-4;

function compareRoots(name: string, roots: number[], reference: number[], tolerance: number): string[] {
  if (roots.length !== reference.length) {
    return [
      `the ${name} finds ${roots.length} root${roots.length === 1 ? '' : 's'}, the float64 reference ${reference.length}`,
    ];
  }
  return roots.flatMap((t, k) => {
    const expected = reference[k] ?? t;
    return Math.abs(t - expected) > tolerance + SAME_ROOT * expected
      ? [`the ${name}'s root ${k + 1} is at ${t.toPrecision(7)}, the reference's at ${expected.toPrecision(7)}`]
      : [];
  });
}

export function describeInspection(
  pixel: readonly [number, number],
  rows: InspectionRows,
  ray: PixelRay,
  options: { classic: boolean; antialiasing: boolean; side?: 'left' | 'right' | null },
): RayInspection {
  const row = (k: number) => rows[k] ?? ([0, 0, 0, 0] as const);
  const [marchFound, marchT, marchCertain] = row(0);
  const [searchFound, searchT] = row(1);
  const gpuTMin = row(5)[3];
  const R = ray.majorRadius;
  const world = (t: number) => (t - gpuTMin) * R;
  const certain = options.classic || marchCertain > 0.5;
  const found = certain ? marchFound > 0.5 : searchFound > 0.5;
  const tHit = certain ? marchT : searchT;
  const robustCount = Math.round(row(3)[0]);
  const robust = row(2).slice(0, robustCount).map(world);
  const classic = row(4)
    .filter((t) => t > 0)
    .sort((a, b) => a - b);
  const reference = quarticRealRoots(ray.coefficients)
    .filter((t) => t > ray.tMin)
    .map((t) => (t - ray.tMin) * R);
  const allReference = quarticRealRoots(ray.coefficients);
  const bounded = row(7)[3] > 0.5;
  const miss: MissReason | null = found
    ? null
    : !bounded
      ? 'outside the bound'
      : allReference.length === 0
        ? 'no real root'
        : reference.length === 0
          ? 'roots only behind the eye'
          : 'no real root';
  const tolerance = 2 * (1e-4 * ray.rho + 5e-7) * R;
  const disagreements = [
    ...compareRoots('robust solver', robust, reference, tolerance),
    ...compareRoots('classic solver', classic, reference, tolerance),
  ];
  const objectPoint = row(9).slice(0, 3) as unknown as Vec3;
  const normalObject = row(10).slice(0, 3) as unknown as Vec3;
  const [phi, theta, u, v] = row(11);
  const [texelX, texelY, texelW, texelH] = row(12);
  const [ambient, diffuse, highlight, lit] = row(14);
  const shown = row(15);
  return {
    pixel,
    hit: found,
    t: found ? world(tHit) : null,
    solvedBy: options.classic ? 'classic' : certain ? 'march' : 'full search',
    side: options.side ?? null,
    miss,
    point: found ? { object: scale(objectPoint, R), world: apply(ray.worldFromObject, scale(objectPoint, R)) } : null,
    normal: found ? normalize(apply(ray.worldFromObject, normalObject)) : null,
    angles: found ? { phi, theta } : null,
    uv: found ? [u, v] : null,
    texel: found ? { coordinate: [texelX, texelY], size: [texelW, texelH] } : null,
    colour: found
      ? { sampled: row(13).slice(0, 3) as unknown as Vec3, shown: shown.slice(0, 3) as unknown as Vec3 }
      : null,
    light: found ? { ambient, diffuse, highlight, inShadow: lit < 0.5, facingAway: shown[3] > 0.5 } : null,
    antialiased: options.antialiasing && row(3)[1] > 0.5,
    roots: { robust, classic, reference },
    disagreements,
    rootTolerance: tolerance,
    quartic: { coefficients: ray.coefficients, tMin: ray.tMin, span: [-ray.halfChord, ray.halfChord], majorRadius: R },
  };
}

/** Why (x, y) is not a pixel of a width×height picture, or null when it is one. */
export function pixelProblem(x: number, y: number, width: number, height: number): string | null {
  const within = (value: number, size: number) => Number.isFinite(value) && value >= 0 && value < size;
  return within(x, width) && within(y, height)
    ? null
    : `(${String(x)}, ${String(y)}) is not a pixel of the ${width}×${height} picture: x runs from 0 to ${width - 1}, y from 0 to ${height - 1}.`;
}

/** Inspects drawing-buffer pixel (x, y) of the picture of `state` at `seconds`, `width`×`height`. */
export async function inspectPixel(
  gpu: GpuSession,
  state: SceneState,
  seconds: number,
  size: readonly [number, number],
  texture: GPUTexture,
  pixel: readonly [number, number],
): Promise<RayInspection> {
  const [width, height] = size;
  const [x, y] = [Math.floor(pixel[0]), Math.floor(pixel[1])];
  const variant = shaderVariant(state);
  const inspector = await rayInspectorOf(gpu.device);
  const rows = await inspector.inspect(
    frameValues(state, seconds, width, height),
    variant,
    [x, y],
    texture,
    state.filter,
    gpu.renderer.sampler(state.filter),
  );
  const classic = solverAt(state, x, width) === 'classic';
  return describeInspection([x, y], rows, pixelRay(state, seconds, width, height, x, y), {
    classic,
    antialiasing: variant.aa,
    side: state.compare ? (classic ? 'left' : 'right') : null,
  });
}
