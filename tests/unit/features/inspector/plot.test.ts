// The inspector's plot of F along the ray: over seeded random rays through the bounding sphere,
// every float64 root is a sign change of the plotted curve about its zero line, the markers sit at
// their roots, and the scale keeps F's sign; plus named cases (the eye inside the sphere, a ray
// that misses the sphere).

import { describe, expect, it } from 'vitest';
import { quarticRealRoots } from '../../../../src/features/inspector/depressed-quartic';
import { pixelRay } from '../../../../src/features/inspector/pixel-ray';
import { DEFAULT_STATE } from '../../../../src/scene/state';
import {
  PLOT_WIDTH,
  localScale,
  quarticPlot,
  sampleParameters,
  signedLog,
} from '../../../../src/features/inspector/plot';
import { seededRandom } from '../../../support/random';

/** The plot's points as [x, y] pairs, read back from its path. */
const points = (path: string) =>
  path
    .split(/[ML]/)
    .filter((part) => part.trim() !== '')
    .map((part) => part.trim().split(' ').map(Number) as [number, number]);

function rayPlot(eye: [number, number, number], i: number, j: number) {
  const state = { ...DEFAULT_STATE, eye, majorRadius: 2, minorRadius: 0.7 };
  const ray = pixelRay(state, 0, 64, 48, i, j);
  const reference = quarticRealRoots(ray.coefficients)
    .filter((t) => t > ray.tMin)
    .map((t) => (t - ray.tMin) * ray.majorRadius);
  const quartic = {
    coefficients: ray.coefficients,
    tMin: ray.tMin,
    span: [-ray.halfChord, ray.halfChord] as const,
    majorRadius: ray.majorRadius,
  };
  return { plot: quarticPlot(quartic, { robust: reference, classic: [], reference }, reference[0] ?? null), reference };
}

describe('the signed log scale', () => {
  it('keeps the sign, is 0 only at 0 and grows with |F|', () => {
    let previous = -Infinity;
    for (const f of [-1e12, -5, -1e-9, 0, 1e-9, 3, 1e12]) {
      const g = signedLog(f, 0.01);
      expect(Math.sign(g)).toBe(Math.sign(f));
      expect(g).toBeGreaterThan(previous);
      previous = g;
    }
    expect(localScale([0, 0, 0])).toBeGreaterThan(0);
    expect(localScale([1, 200, 300])).toBe(2);
  });

  it('samples the span evenly and at each root inside it', () => {
    const ts = sampleParameters([-1, 1], [0.123, 5], 4);
    expect(ts).toEqual([-1, -0.5, 0, 0.123, 0.5, 1]);
  });
});

describe('the plot of F along a ray', () => {
  it('crosses its zero line at every reference root, over 300 seeded rays (seed 7)', () => {
    const random = seededRandom(7);
    let rootsSeen = 0;
    for (let k = 0; k < 300; k++) {
      const eye: [number, number, number] = [random() * 8 - 4, random() * 6 - 3, 4 + random() * 4];
      const { plot, reference } = rayPlot(eye, Math.floor(random() * 64), Math.floor(random() * 48));
      if (!plot) continue;
      const ys = points(plot.path).map(([, y]) => y - plot.zeroY);
      const crossings = ys.filter((y, n) => n > 0 && (y === 0 || Math.sign(y) !== Math.sign(ys[n - 1] ?? y))).length;
      expect(crossings, `ray ${k} (seed 7)`).toBeGreaterThanOrEqual(reference.length);
      const marked = plot.markers.filter((m) => m.kind === 'reference').map((m) => m.distance);
      expect(marked, `ray ${k} (seed 7)`).toEqual(reference);
      rootsSeen += reference.length;
    }
    expect(rootsSeen).toBeGreaterThan(100);
  });

  it('marks the eye inside the sphere, the hit, and keeps every point on the plot', () => {
    const { plot, reference } = rayPlot([0.5, 0.2, 0.6], 32, 24);
    expect(plot).not.toBeNull();
    expect(plot?.eyeX).toBeGreaterThan(0);
    expect(plot?.range[0]).toBeLessThan(0);
    if (reference.length > 0) expect(plot?.hitX).toBeGreaterThan(plot?.eyeX ?? 0);
    for (const [x, y] of points(plot?.path ?? '')) {
      expect(x).toBeGreaterThanOrEqual(0);
      expect(x).toBeLessThanOrEqual(PLOT_WIDTH);
      expect(Number.isFinite(y)).toBe(true);
    }
  });

  it('draws nothing for a ray that misses the bounding sphere', () => {
    const { plot } = rayPlot([0, 40, 40], 0, 0);
    expect(plot).toBeNull();
  });
});
