// The inspector's `inspect=fx,fy`: what it accepts and refuses (named cases), a pixel's fraction
// falls back in the same pixel at every size, and the link carries it as the other parameters are;
// `embed=1`, read with the same rules, and left alone by the scene's parser.

import { describe, expect, it } from 'vitest';
import { DEFAULT_STATE } from '../../../src/scene/state';
import {
  formatFraction,
  fractionOf,
  fractionParams,
  parsePageSwitch,
  parseFraction,
  pixelAt,
} from '../../../src/scene/page-params';
import { parseQuery } from '../../../src/scene/params';
import { stateLink } from '../../../src/ui/url-sync';

describe('inspect=fx,fy', () => {
  it('takes two fractions from 0 to 1, and refuses anything else', () => {
    expect(parseFraction('0.5,0.25')).toEqual({ ok: true, fraction: [0.5, 0.25] });
    expect(parseFraction(' 0 , 1 ')).toEqual({ ok: true, fraction: [0, 1] });
    for (const bad of ['2,x', '0.5', '0.5,0.5,0.5', ',0.5', '1.01,0', '-0.1,0.5', 'NaN,0', 'Infinity,0', '']) {
      expect(parseFraction(bad).ok, bad).toBe(false);
    }
  });

  it('brings every pixel back to itself through a link, up to 4096 a side', () => {
    for (const size of [1, 2, 97, 236, 1280, 4096]) {
      for (const x of [0, 1, Math.floor(size / 3), size - 1].filter((k) => k < size)) {
        const text = formatFraction(fractionOf([x, x], size, size));
        const parsed = parseFraction(text);
        if (!parsed.ok) throw new Error(text);
        expect(pixelAt(parsed.fraction, size, size), `${x} of ${size}`).toEqual([x, x]);
      }
    }
    expect(pixelAt([1, 1], 10, 20)).toEqual([9, 19]);
  });

  it('adds itself to a link after the scene, and leaves a link alone without one', () => {
    const page = { origin: 'http://x', pathname: '/' };
    const paused = { ...DEFAULT_STATE, animate: false };
    const scene = stateLink(page, paused);
    expect(stateLink(page, paused, fractionParams([0.5, 0.25]))).toBe(`${scene}&inspect=0.5%2C0.25`);
    expect(stateLink(page, paused, fractionParams(null))).toBe(scene);
  });
});

describe('embed=1', () => {
  it('takes 1 and 0 as numbers are read, and gives a reason for anything else', () => {
    for (const on of ['1', ' 1 ', '1.0', '1e0']) expect(parsePageSwitch(on), on).toBe(true);
    for (const off of ['0', ' 0', '-0', '0x0']) expect(parsePageSwitch(off), off).toBe(false);
    for (const bad of ['', ' ', 'yes', 'true', '2', 'NaN', '1,1']) {
      expect(parsePageSwitch(bad), bad).toBe('must be 1 or 0');
    }
  });

  it('is no scene parameter: the parser neither warns about it nor puts it in the state', () => {
    const parsed = parseQuery('?embed=1&pattern=waves', DEFAULT_STATE);
    expect(parsed.warnings).toEqual([]);
    expect(parsed.state).toEqual(parseQuery('?pattern=waves', DEFAULT_STATE).state);
    expect(parseQuery('?embed=banana', DEFAULT_STATE).warnings).toEqual([]);
  });
});
