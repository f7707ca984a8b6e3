// The inspector's plot of F along the ray: over seeded random rays through the bounding sphere,
// every float64 root is a sign change of the plotted curve about its zero line in both zooms, the
// markers sit at their roots, the roots zoom is a linear window around each group of roots, and a
// solver's root 1e-3 of the chord off its reference is a visible gap there; plus named cases (the
// eye inside the sphere, a ray that misses the sphere, no root to zoom to).

import { describe, expect, it } from 'vitest';
import { quarticRealRoots } from '../../../../src/features/inspector/depressed-quartic';
import { pixelRay } from '../../../../src/features/inspector/pixel-ray';
import { DEFAULT_STATE } from '../../../../src/scene/state';
import {
  PLOT_LEFT,
  PLOT_RIGHT,
  PLOT_WIDTH,
  localScale,
  quarticPlot,
  sampleDistances,
  signedLog,
  worldQuartic,
  type PlotZoom,
} from '../../../../src/features/inspector/plot';
import { ROOT_WINDOW, rootWindows } from '../../../../src/features/inspector/root-windows';
import { eyeWords, offPlotWords, scaleWords } from '../../../../src/features/inspector/plot-words';
import { seededRandom } from '../../../support/random';

/** The plot's points as [x, y] pairs, read back from its path. */
const points = (path: string) =>
  path
    .split(/[ML]/)
    .filter((part) => part.trim() !== '')
    .map((part) => part.trim().split(' ').map(Number) as [number, number]);

function rayOf(eye: [number, number, number], i: number, j: number) {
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
  return { quartic, reference };
}

function rayPlot(eye: [number, number, number], i: number, j: number, zoom: PlotZoom = 'ray', classic: number[] = []) {
  const { quartic, reference } = rayOf(eye, i, j);
  const roots = { robust: reference, classic, reference };
  return { plot: quarticPlot(quartic, roots, reference[0] ?? null, zoom), reference, quartic };
}

const randomEye = (random: () => number): [number, number, number] => [
  random() * 8 - 4,
  random() * 6 - 3,
  4 + random() * 4,
];

describe('the compressed scale', () => {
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

  it('samples the range evenly and at each root inside it', () => {
    expect(sampleDistances([-1, 1], [0.123, 5], 4)).toEqual([-1, -0.5, 0, 0.123, 0.5, 1]);
  });
});

describe('the plot of F along a ray', () => {
  for (const zoom of ['ray', 'roots'] as const) {
    it(`crosses its zero line at every reference root, zoom ${zoom}, over 300 seeded rays (seed 7)`, () => {
      const random = seededRandom(7);
      let rootsSeen = 0;
      for (let k = 0; k < 300; k++) {
        const { plot, reference } = rayPlot(
          randomEye(random),
          Math.floor(random() * 64),
          Math.floor(random() * 48),
          zoom,
        );
        if (!plot) continue;
        const marked = plot.panels.flatMap((p) =>
          p.markers.filter((m) => m.kind === 'reference').map((m) => m.distance),
        );
        expect(marked, `ray ${k} (seed 7)`).toEqual(reference);
        for (const panel of plot.panels) {
          const ys = points(panel.path).map(([, y]) => y - panel.zeroY);
          const crossings = ys.filter(
            (y, n) => n > 0 && (y === 0 || Math.sign(y) !== Math.sign(ys[n - 1] ?? y)),
          ).length;
          const inside = panel.markers.filter((m) => m.kind === 'reference').length;
          expect(crossings, `ray ${k} (seed 7)`).toBeGreaterThanOrEqual(inside);
          for (const [x] of points(panel.path)) expect(x).toBeGreaterThanOrEqual(PLOT_LEFT - 1e-9);
          expect(panel.compressed).toBe(plot.zoom === 'ray');
        }
        rootsSeen += reference.length;
      }
      expect(rootsSeen).toBeGreaterThan(100);
    });
  }

  it('plots F in world units: monic in the distance from the eye', () => {
    const { quartic } = rayOf([1, 2, 6], 20, 20);
    const F = worldQuartic(quartic);
    // The fourth difference of a monic quartic at step h is 24·h⁴.
    const h = 0.5;
    const d4 = F(4 * h) - 4 * F(3 * h) + 6 * F(2 * h) - 4 * F(h) + F(0);
    expect(d4).toBeCloseTo(24 * h ** 4, 6);
  });

  it('marks the eye inside the sphere, the hit, and keeps every point on the plot', () => {
    const { plot, reference } = rayPlot([0.5, 0.2, 0.6], 32, 24);
    const panel = plot?.panels[0];
    expect(plot?.zoom).toBe('ray');
    expect(panel?.eyeX).toBeGreaterThan(PLOT_LEFT);
    expect(panel?.range[0]).toBeLessThan(0);
    if (reference.length > 0) expect(panel?.hitX).toBeGreaterThan(panel?.eyeX ?? 0);
    for (const [x, y] of points(panel?.path ?? '')) {
      expect(x).toBeLessThanOrEqual(PLOT_RIGHT + 1e-9);
      expect(Number.isFinite(y)).toBe(true);
    }
  });

  it('draws nothing for a ray that misses the bounding sphere', () => {
    expect(rayPlot([0, 40, 40], 0, 0).plot).toBeNull();
  });

  it('shows the whole ray where there is no root to zoom to', () => {
    const { quartic } = rayOf([0, 0.3, 6], 32, 24);
    const plot = quarticPlot(quartic, { robust: [], classic: [], reference: [] }, null, 'roots');
    expect(plot?.zoom).toBe('ray');
    expect(plot?.panels.length).toBe(1);
  });
});

describe('the roots zoom', () => {
  it('is a linear window of ROOT_WINDOW of the chord around each group of roots, zero in its ticks', () => {
    const random = seededRandom(3);
    let panelsSeen = 0;
    for (let k = 0; k < 200; k++) {
      const { plot, reference } = rayPlot(
        randomEye(random),
        Math.floor(random() * 64),
        Math.floor(random() * 48),
        'roots',
      );
      if (!plot || reference.length === 0) continue;
      const chord = plot.chord[1] - plot.chord[0];
      expect(plot.zoom).toBe('roots');
      for (const panel of plot.panels) {
        const width = panel.range[1] - panel.range[0];
        expect(width, `ray ${k} (seed 3)`).toBeGreaterThanOrEqual(2 * ROOT_WINDOW * chord * (1 - 1e-9));
        expect(width, `ray ${k} (seed 3)`).toBeLessThanOrEqual(0.2 * chord);
        expect(panel.markers.length, `ray ${k} (seed 3): every panel holds a root`).toBeGreaterThan(0);
        expect(panel.yTicks.map((t) => t.value)).toContain(0);
        expect(panel.xTicks.length).toBeGreaterThanOrEqual(2);
        panelsSeen++;
      }
      for (const d of reference) expect(plot.panels.filter((p) => d >= p.range[0] && d <= p.range[1]).length).toBe(1);
    }
    expect(panelsSeen).toBeGreaterThan(100);
  });

  it('gathers close roots into one window and keeps far ones apart', () => {
    const windows = rootWindows({ robust: [1.001], classic: [1.02, 3], reference: [1] }, [0, 4]);
    expect(windows.length).toBe(2);
    expect(windows[0]?.[0]).toBeLessThan(1);
    expect(windows[0]?.[1]).toBeGreaterThan(1.02);
    expect(windows[1]?.[0]).toBeLessThan(3);
  });

  it('shows a classic root 1e-3 of the chord off its reference as a gap of 2 px or more, over seeded rays (seed 5)', () => {
    const random = seededRandom(5);
    let gaps = 0;
    for (let k = 0; k < 200; k++) {
      const eye = randomEye(random);
      const [i, j] = [Math.floor(random() * 64), Math.floor(random() * 48)];
      const { reference, quartic } = rayOf(eye, i, j);
      if (reference.length === 0) continue;
      const chord = 2 * quartic.span[1] * quartic.majorRadius;
      const classic = reference.map((d, n) => d + (n % 2 === 0 ? 1 : -1) * 1e-3 * chord);
      const { plot } = rayPlot(eye, i, j, 'roots', classic);
      for (const panel of plot?.panels ?? []) {
        for (const m of panel.markers.filter((n) => n.kind === 'classic')) {
          const own = panel.markers.find(
            (n) => n.kind === 'reference' && Math.abs(n.distance - m.distance) < 1.5e-3 * chord,
          );
          if (!own) continue;
          // 2 px on a plot drawn 300 px wide, the narrowest panel.
          expect(Math.abs(m.x - own.x), `ray ${k} (seed 5)`).toBeGreaterThanOrEqual((2 * PLOT_WIDTH) / 300);
          gaps++;
        }
      }
    }
    expect(gaps).toBeGreaterThan(100);
  });
});

describe('the plot in words', () => {
  it('says which scale is drawn, where the eye is and which roots are off the plot', () => {
    const { quartic, reference } = rayOf([1, 2, 6], 20, 20);
    expect(reference.length).toBeGreaterThan(0);
    const roots = { robust: reference, classic: [...reference, 500], reference };
    const zoomed = quarticPlot(quartic, roots, reference[0] ?? null, 'roots');
    const whole = quarticPlot(quartic, roots, reference[0] ?? null, 'ray');
    if (!zoomed || !whole) throw new Error('the ray meets the sphere');
    expect(scaleWords(zoomed, 'roots')).toMatch(/^Linear scales/);
    expect(scaleWords(whole, 'ray')).toMatch(/compressed scale/);
    expect(eyeWords(whole)).toMatch(/^The eye, at t = 0, is off the plot, [\d.]+ to its left\.$/);
    expect(offPlotWords(whole, roots)).toBe('Roots off the plot: ▲ 500.');
    // The roots zoom shows every root, far ones in panels of their own.
    expect(offPlotWords(zoomed, roots)).toBe('');
    const inside = quarticPlot(
      rayOf([0.5, 0.2, 0.6], 32, 24).quartic,
      { robust: [], classic: [], reference: [] },
      null,
    );
    if (!inside) throw new Error('the eye is inside the sphere');
    expect(eyeWords(inside)).toBe('The eye, at t = 0, is the dashed line.');
  });
});
