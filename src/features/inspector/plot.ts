// The ray inspector's plot of F along the ray, as plain numbers for an SVG. F is the torus's
// implicit function at the point eye + t·direction, t the world distance from the eye:
// F(t) = R⁴·f(t/R + tMin), f the depressed quartic of the R = 1 frame (float64), so F is monic in
// t. Two zooms: "roots", one linear panel per cluster of roots, ROOT_WINDOW of the chord either
// side, and "ray", the chord inside the bounding sphere on a compressed (signed log) F axis.
// Panels stack downwards; y grows downwards (SVG).

import { quarticAt, type QuarticCoefficients } from './depressed-quartic';
import { decadeTicks, linearTicks, spacedTicks, type Tick } from './plot-ticks';
import { rootWindows, type RootLists } from './root-windows';

export interface QuarticAlongRay {
  readonly coefficients: QuarticCoefficients;
  /** The eye's parameter t. */
  readonly tMin: number;
  /** The chord inside the bounding sphere, in t (the R = 1 frame). */
  readonly span: readonly [number, number];
  readonly majorRadius: number;
}

export type RootKind = 'robust' | 'classic' | 'reference';
export type PlotZoom = 'roots' | 'ray';
export type { RootLists };

export interface PlotMarker {
  readonly kind: RootKind;
  /** World distance from the eye. */
  readonly distance: number;
  readonly x: number;
  readonly y: number;
}

export interface PlacedTick extends Tick {
  /** Its x (on the t axis) or y (on the F axis) in the SVG. */
  readonly at: number;
}

export interface PlotPanel {
  /** The panel's top edge in the SVG. */
  readonly top: number;
  /** The world distances at the left and right edges of the plotting area. */
  readonly range: readonly [number, number];
  /** The F axis is sign(F)·log10(1 + |F|/scale) (the whole ray), else F itself. */
  readonly compressed: boolean;
  readonly scale: number;
  /** The axis values (F, or its compressed value) at the bottom and top of the area. */
  readonly axis: readonly [number, number];
  readonly path: string;
  readonly zeroY: number;
  readonly xTicks: readonly PlacedTick[];
  readonly yTicks: readonly PlacedTick[];
  readonly markers: readonly PlotMarker[];
  readonly eyeX: number | null;
  readonly hitX: number | null;
}

export interface QuarticPlot {
  /** The zoom drawn: "roots" falls back to "ray" where no root lies in the chord. */
  readonly zoom: PlotZoom;
  readonly panels: readonly PlotPanel[];
  readonly height: number;
  /** The chord in world distances from the eye. */
  readonly chord: readonly [number, number];
}

export const PLOT_WIDTH = 320;
/** The plotting area of a panel: x from PLOT_LEFT to PLOT_RIGHT, y from AREA_TOP to AREA_BOTTOM. */
export const PLOT_LEFT = 46;
export const PLOT_RIGHT = PLOT_WIDTH - 8;
export const AREA_TOP = 18;
export const AREA_BOTTOM = 104;
/** A panel: a header line for its root values, the area, a line of t labels. */
export const PANEL_HEIGHT = 122;
/** The least room between two labels of the F axis, in the SVG's units (10 px text). */
const TICK_GAP = 12;
const SAMPLES = { ray: 240, roots: 120 } as const;
/** Markers of the three lists sit at different heights, so that equal roots stay visible. */
const MARKER_OFFSET: Record<RootKind, number> = { robust: -10, reference: 0, classic: 10 };

/**
 * g(F) = sign(F)·log10(1 + |F|/s): odd, increasing, 0 only at F = 0, and about F/(s·ln 10) for
 * |F| ≪ s, so a root stays a crossing and large values stay on the page.
 */
export function signedLog(value: number, scale: number): number {
  return Math.sign(value) * Math.log10(1 + Math.abs(value) / scale);
}

/** The compressed axis's s: a hundredth of the median |F| of the samples, never 0. */
export function localScale(values: readonly number[]): number {
  const sorted = values
    .map(Math.abs)
    .filter(Number.isFinite)
    .sort((a, b) => a - b);
  const median = sorted[Math.floor(sorted.length / 2)] ?? 0;
  return Math.max(median / 100, Number.MIN_VALUE);
}

/** F at world distance d from the eye: R⁴·f(d/R + tMin), accurate however far away the eye is. */
export function worldQuartic({ coefficients, tMin, majorRadius: R }: QuarticAlongRay): (d: number) => number {
  return (d) => R ** 4 * quarticAt(d / R + tMin, coefficients);
}

/** The distances where F is sampled: evenly over [lo, hi], and at each root inside it. */
export function sampleDistances(range: readonly [number, number], roots: readonly number[], count: number): number[] {
  const [lo, hi] = range;
  const even = Array.from({ length: count + 1 }, (_, k) => lo + ((hi - lo) * k) / count);
  return [...even, ...roots.filter((d) => d > lo && d < hi)].sort((a, b) => a - b);
}

/** The x of world distance d in a panel, and back. */
export function panelX(panel: Pick<PlotPanel, 'range'>, d: number): number {
  const [lo, hi] = panel.range;
  return PLOT_LEFT + ((d - lo) / (hi - lo)) * (PLOT_RIGHT - PLOT_LEFT);
}
export function panelDistance(panel: Pick<PlotPanel, 'range'>, x: number): number {
  const [lo, hi] = panel.range;
  return lo + ((x - PLOT_LEFT) / (PLOT_RIGHT - PLOT_LEFT)) * (hi - lo);
}

/** The y of the value F in a panel (clamped to its area). */
export function panelY(panel: Pick<PlotPanel, 'top' | 'compressed' | 'scale' | 'axis'>, f: number): number {
  const g = panel.compressed ? signedLog(f, panel.scale) : f;
  const [bottom, top] = panel.axis;
  const y = panel.top + AREA_BOTTOM - ((g - bottom) / (top - bottom)) * (AREA_BOTTOM - AREA_TOP);
  return Math.min(panel.top + AREA_BOTTOM, Math.max(panel.top + AREA_TOP, y));
}

const round = (v: number) => Math.round(v * 100) / 100;

/** The axis range for values g: from 0 or below to 0 or above, a little wider than the values. */
function axisOf(values: readonly number[], compressed: boolean): [number, number] {
  const finite = values.filter(Number.isFinite);
  if (compressed) {
    const top = Math.max(...finite.map(Math.abs), 1e-12) * 1.08;
    return [-top, top];
  }
  const lo = Math.min(0, ...finite);
  const hi = Math.max(0, ...finite);
  const pad = (hi - lo) * 0.08 || 1;
  return [lo - pad, hi + pad];
}

function panelOf(
  quartic: QuarticAlongRay,
  roots: RootLists,
  hit: number | null,
  range: readonly [number, number],
  compressed: boolean,
  top: number,
): PlotPanel {
  const F = worldQuartic(quartic);
  const ds = sampleDistances(range, roots.reference, compressed ? SAMPLES.ray : SAMPLES.roots);
  const values = ds.map(F);
  const scale = localScale(values);
  const axis = axisOf(
    values.map((f) => (compressed ? signedLog(f, scale) : f)),
    compressed,
  );
  const frame = { top, compressed, scale, axis, range };
  const path = ds.map(
    (d, k) => `${k === 0 ? 'M' : 'L'}${round(panelX(frame, d))} ${round(panelY(frame, values[k] ?? 0))}`,
  );
  const zeroY = round(panelY(frame, 0));
  const within = (d: number) => d >= range[0] && d <= range[1];
  const markers = (Object.keys(MARKER_OFFSET) as RootKind[]).flatMap((kind) =>
    roots[kind]
      .filter(within)
      .map((distance) => ({ kind, distance, x: round(panelX(frame, distance)), y: zeroY + MARKER_OFFSET[kind] })),
  );
  const xTicks = linearTicks(range[0], range[1], 4).map((t) => ({ ...t, at: round(panelX(frame, t.value)) }));
  const yTicks = spacedTicks(
    (compressed ? decadeTicks(scale, axis[1], 2) : linearTicks(axis[0], axis[1], 3)).map((t) => ({
      ...t,
      at: round(panelY(frame, t.value)),
    })),
    TICK_GAP,
  );
  return {
    ...frame,
    path: path.join(' '),
    zeroY,
    xTicks,
    yTicks,
    markers,
    eyeX: within(0) ? round(panelX(frame, 0)) : null,
    hitX: hit !== null && within(hit) ? round(panelX(frame, hit)) : null,
  };
}

/**
 * The plot of F at `zoom`, with each list's roots (world distances from the eye) marked and the
 * hit at `hit`. Null when the ray misses the bounding sphere (no chord to plot).
 */
export function quarticPlot(
  quartic: QuarticAlongRay,
  roots: RootLists,
  hit: number | null,
  zoom: PlotZoom = 'roots',
): QuarticPlot | null {
  const { span, tMin, majorRadius: R } = quartic;
  if (!(span[1] > span[0])) return null;
  const chord = [(span[0] - tMin) * R, (span[1] - tMin) * R] as const;
  const windows = zoom === 'roots' ? rootWindows(roots, chord) : [];
  const shown: PlotZoom = windows.length > 0 ? 'roots' : 'ray';
  const ranges = shown === 'roots' ? windows : [chord];
  const panels = ranges.map((range, k) => panelOf(quartic, roots, hit, range, shown === 'ray', k * PANEL_HEIGHT));
  return { zoom: shown, panels, height: panels.length * PANEL_HEIGHT, chord };
}
