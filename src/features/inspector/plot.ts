// The ray inspector's plot of F along the ray, as plain numbers for an SVG: F(t) = t⁴ + A t² + B t
// + C (the R = 1 frame, float64) sampled over the ray's chord inside the bounding sphere, drawn on
// a sign-keeping log scale so that every root is a zero crossing however large F grows between
// them. The horizontal axis is the world distance from the eye, d = (t - tMin)·R; y grows downwards
// (SVG), with F = 0 on the middle line.

import { quarticAt, type QuarticCoefficients } from './depressed-quartic';

export interface QuarticAlongRay {
  readonly coefficients: QuarticCoefficients;
  /** The eye's parameter t. */
  readonly tMin: number;
  /** The chord inside the bounding sphere, in t (the R = 1 frame). */
  readonly span: readonly [number, number];
  readonly majorRadius: number;
}

export type RootKind = 'robust' | 'classic' | 'reference';

export interface PlotMarker {
  readonly kind: RootKind;
  /** World distance from the eye. */
  readonly distance: number;
  readonly x: number;
  readonly y: number;
}

export interface QuarticPlot {
  /** An SVG path through the samples, in plot coordinates. */
  readonly path: string;
  /** The line F = 0. */
  readonly zeroY: number;
  /** The world distances at the left and right edges. */
  readonly range: readonly [number, number];
  readonly markers: readonly PlotMarker[];
  /** Where the eye is (null when the chord lies wholly ahead of it: the near end is the left edge). */
  readonly eyeX: number | null;
  readonly hitX: number | null;
  /** The scale s of sign(F)·log10(1 + |F|/s). */
  readonly scale: number;
}

export const PLOT_WIDTH = 300;
export const PLOT_HEIGHT = 140;
/** Room kept at the top and bottom of the plot for the markers. */
const PLOT_PAD = 14;
export const PLOT_SAMPLES = 240;
/** Markers of the three root lists sit at different heights, so that equal roots stay visible. */
const MARKER_OFFSET: Record<RootKind, number> = { robust: -7, reference: 0, classic: 7 };

/**
 * The sign-keeping log scale g(F) = sign(F)·log10(1 + |F|/s): odd, increasing, 0 only at F = 0, and
 * about F/(s·ln 10) for |F| ≪ s, so a root stays a crossing and large values stay on the page.
 */
export function signedLog(value: number, scale: number): number {
  return Math.sign(value) * Math.log10(1 + Math.abs(value) / scale);
}

/**
 * The local magnitude s for a set of samples: a hundredth of their median |F|, so that the bulk of
 * the curve spans two decades or so and the values near a root still show their sign. Never 0.
 */
export function localScale(values: readonly number[]): number {
  const sorted = values
    .map(Math.abs)
    .filter(Number.isFinite)
    .sort((a, b) => a - b);
  const median = sorted[Math.floor(sorted.length / 2)] ?? 0;
  return Math.max(median / 100, Number.MIN_VALUE);
}

/** The parameters t where F is sampled: evenly over the span, and at each root itself. */
export function sampleParameters(span: readonly [number, number], roots: readonly number[], count = PLOT_SAMPLES) {
  const [lo, hi] = span;
  const even = Array.from({ length: count + 1 }, (_, k) => lo + ((hi - lo) * k) / count);
  return [...even, ...roots.filter((t) => t > lo && t < hi)].sort((a, b) => a - b);
}

/**
 * The plot of F over the chord, with each list's roots (world distances from the eye) marked and
 * the hit at `hitDistance`. Null when the ray misses the bounding sphere (no chord to plot).
 */
export function quarticPlot(
  quartic: QuarticAlongRay,
  roots: Readonly<Record<RootKind, readonly number[]>>,
  hitDistance: number | null,
): QuarticPlot | null {
  const { coefficients, tMin, span, majorRadius: R } = quartic;
  if (!(span[1] > span[0])) return null;
  const toT = (distance: number) => distance / R + tMin;
  const toDistance = (t: number) => (t - tMin) * R;
  const ts = sampleParameters(span, roots.reference.map(toT));
  const values = ts.map((t) => quarticAt(t, coefficients));
  const scale = localScale(values);
  const scaled = values.map((f) => signedLog(f, scale));
  const top = Math.max(...scaled.map(Math.abs), 1e-12);
  const zeroY = PLOT_HEIGHT / 2;
  const yOf = (g: number) => zeroY - (g / top) * (zeroY - PLOT_PAD);
  const xOfT = (t: number) => ((t - span[0]) / (span[1] - span[0])) * PLOT_WIDTH;
  const round = (v: number) => Math.round(v * 100) / 100;
  const path = ts.map((t, k) => `${k === 0 ? 'M' : 'L'}${round(xOfT(t))} ${round(yOf(scaled[k] ?? 0))}`).join(' ');
  const within = (t: number) => t >= span[0] && t <= span[1];
  const markers = (Object.keys(MARKER_OFFSET) as RootKind[]).flatMap((kind) =>
    roots[kind]
      .filter((distance) => within(toT(distance)))
      .map((distance) => ({ kind, distance, x: round(xOfT(toT(distance))), y: zeroY + MARKER_OFFSET[kind] })),
  );
  const hit = hitDistance === null ? null : toT(hitDistance);
  return {
    path,
    zeroY,
    range: [toDistance(span[0]), toDistance(span[1])],
    markers,
    eyeX: within(tMin) ? round(xOfT(tMin)) : null,
    hitX: hit !== null && within(hit) ? round(xOfT(hit)) : null,
    scale,
  };
}
