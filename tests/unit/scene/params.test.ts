// URL parameters: the contract's parsing rules, round trips of random valid states, and bad
// values (each ignored with a warning, keeping the default).

import { describe, expect, it } from 'vitest';
import { applyParams, formatQuery, formatState, parseQuery } from '../../../src/scene/params';
import {
  DEFAULT_STATE,
  FILTERS,
  LIGHT_FRAMES,
  OLDER_LINK_DEFAULTS,
  SPIN_AXES,
  VIEWS,
  type SceneState,
} from '../../../src/scene/state';
import { logUniform, seededRandom, uniform, type Random } from '../../support/random';

function randomState(random: Random): SceneState {
  const pick = <T>(list: readonly T[]): T => list[Math.floor(random() * list.length)] as T;
  const R = logUniform(random, 1e-4, 1e4);
  const point = (): [number, number, number] => [
    uniform(random, -1e6, 1e6),
    uniform(random, -100, 100),
    uniform(random, -1, 1),
  ];
  return {
    ...DEFAULT_STATE,
    majorRadius: R,
    minorRadius: R * logUniform(random, 1e-4, 0.999),
    eye: point(),
    target: point(),
    fov: uniform(random, 0.01, 170),
    tilt: uniform(random, -720, 720),
    spin: uniform(random, -720, 720),
    light: [uniform(random, -360, 360), uniform(random, -90, 90)],
    lightFrame: pick(LIGHT_FRAMES),
    spinAxis: pick(SPIN_AXES),
    pattern: pick(['checkered', 'geometric', 'waves']),
    texture: random() < 0.5,
    view: pick(VIEWS),
    aa: random() < 0.5,
    filter: pick(FILTERS),
    size: random() < 0.5 ? null : { width: 1 + Math.floor(random() * 4096), height: 1 + Math.floor(random() * 4096) },
    animate: random() < 0.5,
    compare: random() < 0.5,
    split: random() < 0.2 ? pick([0, 1, 0.5]) : random(),
  };
}

describe('parseQuery', () => {
  it('gives the defaults for an empty query', () => {
    expect(parseQuery('')).toEqual({ state: DEFAULT_STATE, warnings: [] });
  });

  it('round-trips 500 random valid states through the query string exactly', () => {
    const random = seededRandom(3);
    for (let k = 0; k < 500; k++) {
      const state = randomState(random);
      const result = parseQuery(formatQuery(state));
      expect(result.warnings, `seed 3 case ${k}`).toEqual([]);
      expect(result.state, `seed 3 case ${k}`).toEqual(state);
    }
  });

  it('reads a link without spinAxis as one written before it: spun about the vertical', () => {
    expect(DEFAULT_STATE.spinAxis).toBe('torus');
    expect(parseQuery('animate=0').state.spinAxis).toBe('world');
    expect(parseQuery('?inspect=0.5,0.5').state.spinAxis).toBe('world');
    expect(parseQuery('animate=0&spinAxis=torus').state.spinAxis).toBe('torus');
    expect(parseQuery('').state.spinAxis).toBe('torus');
  });

  it('reads the light an older link left out as the default of then', () => {
    expect(DEFAULT_STATE.light).toEqual([30, 30]);
    expect(parseQuery('animate=0').state.light).toEqual([30, 10]);
    expect(parseQuery('animate=0&spinAxis=world').state.light).toEqual([30, 30]);
    expect(parseQuery('animate=0&light=5,6').state.light).toEqual([5, 6]);
  });

  it('ignores a bad spinAxis with a warning, using the default', () => {
    const { state, warnings } = parseQuery('spinAxis=diagonal');
    expect(state.spinAxis).toBe('torus');
    expect(warnings.map((w) => w.name)).toEqual(['spinAxis']);
  });

  it('keeps the current spin axis in set() without one', () => {
    const current = { ...DEFAULT_STATE, spinAxis: 'world' as const };
    expect(applyParams(current, [['spin', '10']]).state.spinAxis).toBe('world');
  });

  it('reads values with Number() of the trimmed text', () => {
    const { state, warnings } = parseQuery('R=%202%20&r=5e-1&fov=0x10&eye=%201,%202%20,3');
    expect(warnings).toEqual([]);
    expect(state.majorRadius).toBe(2);
    expect(state.minorRadius).toBe(0.5);
    expect(state.fov).toBe(16);
    expect(state.eye).toEqual([1, 2, 3]);
  });

  it('takes the first of repeated names, names the ones it ignored, and names are case-sensitive', () => {
    const { state, warnings } = parseQuery('fov=30&fov=60&FOV=90&FOV=1');
    expect(state.fov).toBe(30);
    expect(warnings.map((w) => w.message)).toEqual([
      'Ignored fov="60": it repeats fov; the first one (30) counts.',
      'Ignored "FOV": it is no parameter of this page (names are case-sensitive).',
    ]);
    expect(warnings[1]).toMatchObject({ name: 'FOV', value: null, using: null });
    const markup = parseQuery('pattern=waves&pattern=%3Cb%3E').warnings[0];
    expect(markup).toMatchObject({
      name: 'pattern',
      value: '<b>',
      reason: 'repeats pattern; the first one (waves) counts',
    });
  });

  const bad: [string, keyof SceneState][] = [
    ['R=abc', 'majorRadius'],
    ['R=NaN', 'majorRadius'],
    ['R=Infinity', 'majorRadius'],
    ['R=-1', 'majorRadius'],
    ['R=0', 'majorRadius'],
    ['R=1e308', 'majorRadius'],
    ['R=', 'majorRadius'],
    ['r=-0.1', 'minorRadius'],
    ['r=3.001', 'minorRadius'],
    ['r=-1', 'minorRadius'],
    ['fov=0', 'fov'],
    ['fov=171', 'fov'],
    ['eye=1,2', 'eye'],
    ['eye=1,2,3,4', 'eye'],
    ['eye=1,x,3', 'eye'],
    ['eye=2e6,0,0', 'eye'],
    ['target=,,', 'target'],
    ['tilt=1e999', 'tilt'],
    ['light=10', 'light'],
    ['light=10,95', 'light'],
    ['lightFrame=camera', 'lightFrame'],
    ['pattern=%3Cscript%3E', 'pattern'],
    ['texture=2', 'texture'],
    ['texture=yes', 'texture'],
    ['view=wireframe', 'view'],
    ['aa=0.5', 'aa'],
    ['filter=cubic', 'filter'],
    ['size=0x10', 'size'],
    ['size=4097x10', 'size'],
    ['size=10', 'size'],
    ['size=1.5x2', 'size'],
    ['animate=-1', 'animate'],
  ];
  for (const [query, key] of bad) {
    it(`ignores ${query} with a warning`, () => {
      const { state, warnings } = parseQuery(query);
      expect(warnings).toHaveLength(1);
      // A query without spinAxis is an older link: what it lacks means the defaults of then.
      expect(state[key]).toEqual({ ...DEFAULT_STATE, ...OLDER_LINK_DEFAULTS }[key]);
    });
  }

  it('falls back r when R and r together break r ≤ 3·R', () => {
    const { state, warnings } = parseQuery('R=0.1&r=0.5');
    expect(state.majorRadius).toBe(0.1);
    expect(state.minorRadius).toBeCloseTo(0.04, 12);
    expect(warnings).toHaveLength(1);
  });

  it('takes the whole family: horn (r = R) and spindle tori up to r = 3·R, and the cut', () => {
    for (const [query, minor] of [
      ['r=1', 1],
      ['R=2&r=2', 2],
      ['r=1.0001', 1.0001],
      ['r=3', 3],
      ['R=0.5&r=1.5', 1.5],
      ['R=1e4&r=3e4', 3e4],
    ] as const) {
      const { state, warnings } = parseQuery(query);
      expect(state.minorRadius, query).toBe(minor);
      expect(warnings, query).toEqual([]);
    }
    expect(parseQuery('r=1.5&cut=1').state.cut).toBe(true);
    expect(parseQuery('cut=2').warnings).toHaveLength(1);
    expect(parseQuery('').state.cut).toBe(false);
  });

  it('keeps r ≥ 1e-4·R, falling back to the previous r while it is valid', () => {
    expect(parseQuery('R=1000&r=0.01').state.minorRadius).toBe(0.4);
    const { state, warnings } = parseQuery('R=10000&r=0.5');
    expect(state.minorRadius).toBe(4000);
    expect(warnings).toHaveLength(1);
  });

  it('falls back both eye and target when they are equal', () => {
    const { state, warnings } = parseQuery('eye=1,2,3&target=1,2,3');
    expect(state.eye).toEqual(DEFAULT_STATE.eye);
    expect(state.target).toEqual(DEFAULT_STATE.target);
    expect(warnings).toHaveLength(1);
  });
});

describe('applyParams (torusApp.set)', () => {
  it('accepts numbers and booleans as well as strings', () => {
    const { state, warnings } = applyParams(DEFAULT_STATE, Object.entries({ fov: 30, texture: false, eye: [1, 2, 3] }));
    expect(warnings).toEqual([]);
    expect(state).toMatchObject({ fov: 30, texture: false, eye: [1, 2, 3] });
  });

  it('keeps the current value, not the default, when a value is bad', () => {
    const base = { ...DEFAULT_STATE, fov: 20 };
    const { state, warnings } = applyParams(base, Object.entries({ fov: 'wide', tilt: { x: 1 } }));
    expect(state.fov).toBe(20);
    expect(warnings).toHaveLength(2);
  });

  it('formats every parameter as a string', () => {
    const formatted = formatState({ ...DEFAULT_STATE, eye: [0, 1, 2], size: { width: 64, height: 32 } });
    expect(formatted).toMatchObject({ R: '1', eye: '0,1,2', size: '64x32', texture: '1', light: '30,30' });
    for (const value of Object.values(formatted)) expect(typeof value).toBe('string');
  });
});
