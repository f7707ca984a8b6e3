// Hard quartics with known roots: Orellana & De Michele, "Algorithm 1010", ACM TOMS 46(2), 2020,
// Table 1 (cases 1–24, after Flocke and Strobach) and cases 25–26 from its later remarks (see
// docs/accuracy.md). Monic: x⁴ + a3x³ + a2x² + a1x + a0.

import type { MonicQuartic } from '../../oracles/quartic-roots';

export interface HardQuartic {
  readonly id: number;
  readonly coefficients: MonicQuartic;
  /** The exact real roots, ascending. */
  readonly realRoots: readonly number[];
}

type Root = number | readonly [number, number];

/** Expands the product of (x - root) for real roots and (x² - 2a·x + a² + b²) for a ± bi. */
function fromRoots(id: number, roots: readonly Root[]): HardQuartic {
  let poly = [1];
  const times = (factor: number[]) => {
    const out = new Array<number>(poly.length + factor.length - 1).fill(0);
    poly.forEach((p, i) => factor.forEach((f, j) => (out[i + j] = (out[i + j] ?? 0) + p * f)));
    poly = out;
  };
  const real: number[] = [];
  for (const root of roots) {
    if (typeof root === 'number') {
      times([1, -root]);
      real.push(root);
    } else {
      const [a, b] = root;
      times([1, -2 * a, a * a + b * b]);
    }
  }
  const [, a3 = 0, a2 = 0, a1 = 0, a0 = 0] = poly;
  return { id, coefficients: [a3, a2, a1, a0], realRoots: real.sort((x, y) => x - y) };
}

export const HARD_QUARTICS: readonly HardQuartic[] = [
  fromRoots(1, [1e9, 1e6, 1e3, 1]),
  fromRoots(2, [2.003, 2.002, 2.001, 2]),
  fromRoots(3, [1e53, 1e50, 1e49, 1e47]),
  fromRoots(4, [1e14, 2, 1, -1]),
  fromRoots(5, [-2e7, 1e7, 1, -1]),
  fromRoots(6, [1e7, -1e6, [1, 1]]),
  fromRoots(7, [-7, -4, [-1e6, 1e5]]),
  fromRoots(8, [1e8, 11, [1e3, 1]]),
  fromRoots(9, [
    [1e7, 1e6],
    [1, 2],
  ]),
  fromRoots(10, [
    [1e4, 3],
    [-7, 1e3],
  ]),
  fromRoots(11, [
    [1.001, 4.998],
    [1.0, 5.001],
  ]),
  fromRoots(12, [
    [1e3, 3],
    [1e3, 1],
  ]),
  fromRoots(13, [
    [2, 1e4],
    [1, 1e3],
  ]),
  fromRoots(14, [1000, 1000, 1000, 1000]),
  fromRoots(15, [1000, 1000, 1000, 2 ** -48]),
  fromRoots(16, [
    [1, 0.1],
    [1e16, 1e7],
  ]),
  fromRoots(17, [10000, 10001, 10010, 10100]),
  fromRoots(18, [
    [4e5, 300],
    [3e4, 7e3],
  ]),
  fromRoots(19, [1e44, 1e30, 1e30, 1]),
  fromRoots(20, [1e14, 1e7, 1e7, 1]),
  fromRoots(21, [1e15, 1e7, 1e7, 1]),
  fromRoots(22, [1e154, 1e152, 10, 1]),
  // eslint-disable-next-line no-loss-of-precision -- the published digits; their nearest doubles are meant
  { id: 23, coefficients: [1, 1, 3 / 8, 0.001], realRoots: [-0.49731414806004851, -0.0026858519399514895] },
  fromRoots(24, [-1e30, 1e-30, 1, 1e30]),
  {
    id: 25,
    coefficients: [2.2459773428819827, -14.480985471938862, -17.678187643398402, 1],
    // eslint-disable-next-line no-loss-of-precision -- the published digits; their nearest doubles are meant
    realRoots: [-4.5606920701105187, -1.1771714324731462, 0.054182761032154752, 3.4377033986695275],
  },
  // eslint-disable-next-line no-loss-of-precision -- the published digits; their nearest doubles are meant
  { id: 26, coefficients: [0, -11, 0, -46], realRoots: [-3.7725488198678742, 3.7725488198678742] },
];
