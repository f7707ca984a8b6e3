// The inspector's words: agreement and disagreement of the three root lists (named cases), the
// miss reasons, the rows of a hit, the colour swatch's encoding, and the blended-ray count held to
// the shader's AA_SAMPLES.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { RayInspection } from '../../../../src/features/inspector/inspection';
import {
  AA_RAYS,
  cssColour,
  detailRows,
  formatNumber,
  missWords,
  rootWords,
  summaryWords,
} from '../../../../src/features/inspector/words';

const HIT: RayInspection = {
  pixel: [10, 20],
  hit: true,
  t: 3.25,
  solvedBy: 'march',
  side: null,
  miss: null,
  point: { object: [1, 0.2, 0.3], world: [1.1, 0.1, 0.2] },
  normal: [0, 1, 0],
  angles: { phi: Math.PI / 2, theta: -Math.PI / 4 },
  uv: [0.25, 0.875],
  texel: { coordinate: [12.5, 100.25], size: [512, 512] },
  colour: { sampled: [1, 0, 0], shown: [0.5, 0.5, 0.5] },
  light: { ambient: 0.15, diffuse: 0.6, highlight: 0.05, inShadow: false, facingAway: false },
  antialiased: true,
  roots: { robust: [3.25, 4], classic: [3.25, 4], reference: [3.25, 4] },
  disagreements: [],
  rootTolerance: 1e-4,
  quartic: { coefficients: [0, 0, -1], tMin: -5, span: [-1.4, 1.4], majorRadius: 1 },
};

describe('root words', () => {
  it('say when the three lists agree', () => {
    expect(rootWords(HIT.roots, 1e-4)).toEqual(['The three solvers agree: 2 roots ahead of the eye, at 3.25 and 4.']);
    expect(rootWords({ robust: [], classic: [], reference: [] }, 1e-4)).toEqual([
      'The three solvers agree: no root ahead of the eye.',
    ]);
  });

  it('name a different count with both lists', () => {
    const words = rootWords({ robust: [1, 2, 3, 4], classic: [1, 2], reference: [1, 2, 3, 4] }, 1e-4);
    expect(words).toEqual(['The classic solver finds 2 roots: 1, 2; the reference finds 4: 1, 2, 3, 4.']);
  });

  it('name a root beyond the tolerance, and not one within it', () => {
    const words = rootWords({ robust: [2.00001], classic: [2.01], reference: [2] }, 1e-4);
    expect(words).toEqual(["The classic solver's root 1 is at 2.01; the reference's at 2."]);
  });
});

describe('the rows of an inspection', () => {
  it('list every detail of a hit, the blended rays and the solver', () => {
    const rows = Object.fromEntries(detailRows(HIT));
    expect(rows['t']).toBe('3.25');
    expect(rows['(φ, θ)']).toBe('(90°, −45°)');
    expect(rows['(u, v)']).toBe('(0.25, 0.875)');
    expect(rows['texel']).toBe('(12.5, 100.25) of 512 × 512');
    expect(rows['light']).toBe('ambient 0.15, diffuse 0.6, highlight 0.05; lit');
    expect(rows['anti-aliased']).toMatch(/blends 8 rays/);
    expect(rows['decided by']).toMatch(/march/);
    expect(summaryWords(HIT, [64, 48])).toBe('Pixel (10, 20) of 64 × 48: the ray hits the torus at t = 3.25.');
  });

  it('give a miss its reason in words', () => {
    const miss: RayInspection = { ...HIT, hit: false, t: null, miss: 'roots only behind the eye', point: null };
    expect(summaryWords(miss, [64, 48])).toMatch(/roots only behind the eye/);
    expect(missWords('outside the bound')).toMatch(/outside the sphere/);
    expect(missWords('no real root')).toMatch(/no real root/);
    expect(Object.fromEntries(detailRows(miss))['miss']).toMatch(/behind the eye/);
  });

  it('format numbers with a real minus sign, and colours as sRGB', () => {
    expect(formatNumber(-0.000123456)).toBe('−0.00012346');
    expect(formatNumber(1.5e-9)).toBe('1.5000e-9');
    expect(cssColour([1, 0, 0.5])).toBe('rgb(255 0 188)');
  });

  it('count the rays an anti-aliased pixel blends as the shader does', () => {
    const shader = readFileSync(new URL('../../../../shaders/supersample.wgsl', import.meta.url), 'utf8');
    expect(Number(/const AA_SAMPLES: i32 = (\d+);/.exec(shader)?.[1])).toBe(AA_RAYS);
  });
});
