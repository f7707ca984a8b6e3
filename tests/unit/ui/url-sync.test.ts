// The address of a picture: every scene parameter with a value goes in the query, so that a later
// change of a default never changes what a link shows; a user's own image is named as one a link
// cannot carry.

import { describe, expect, it } from 'vitest';
import { PARAM_NAMES, parseQuery } from '../../../src/scene/params';
import { DEFAULT_STATE } from '../../../src/scene/state';
import { addressWithoutIgnored, showsOwnImage, stateLink } from '../../../src/ui/url-sync';

const page = { origin: 'https://example.org', pathname: '/torus-tracer/' };

describe('stateLink', () => {
  it('carries every scene parameter with a value, defaults included, in the table order', () => {
    const state = { ...DEFAULT_STATE, pattern: 'waves', majorRadius: 2, animate: false, eye: [0, 1, 5] as const };
    const query = new URL(stateLink(page, state)).searchParams;
    expect([...query.keys()]).toEqual(PARAM_NAMES.filter((name) => name !== 'size'));
    expect(query.get('R')).toBe('2');
    expect(query.get('eye')).toBe('0,1,5');
    expect(query.get('spinAxis')).toBe('torus');
    expect(query.get('light')).toBe('30,30');
  });

  it('leaves out what has no value: a fitted camera and a page-filling canvas', () => {
    const query = new URL(stateLink(page, DEFAULT_STATE)).searchParams;
    expect(query.has('eye')).toBe(false);
    expect(query.has('size')).toBe(false);
  });

  it('adds the page parameters beside the scene, after it', () => {
    const link = new URL(stateLink(page, { ...DEFAULT_STATE, pattern: 'waves' }, { inspect: '0.5,0.25' }));
    expect([...link.searchParams.keys()].at(-1)).toBe('inspect');
    expect(link.searchParams.get('inspect')).toBe('0.5,0.25');
    expect(link.searchParams.get('pattern')).toBe('waves');
  });

  it('keeps its picture when a default changes', () => {
    const state = { ...DEFAULT_STATE, spinAxis: 'world' as const, spin: 40 };
    const query = new URL(stateLink(page, state)).search;
    const otherDefaults = { ...DEFAULT_STATE, spinAxis: 'torus' as const, light: [50, 40] as const, tilt: 0 };
    expect(parseQuery(query, otherDefaults).state).toEqual(state);
  });

  it('opens the same state it was made from', () => {
    const state = {
      ...DEFAULT_STATE,
      spin: 12.5,
      light: [30, -10] as const,
      view: 'normal' as const,
      size: { width: 64, height: 48 },
    };
    const query = new URL(stateLink(page, state)).search;
    expect(parseQuery(query)).toEqual({ state, warnings: [] });
  });
});

describe('showsOwnImage', () => {
  it('is true only for a pattern that is not built in', () => {
    expect(showsOwnImage(DEFAULT_STATE)).toBe(false);
    expect(showsOwnImage({ ...DEFAULT_STATE, pattern: 'image-1' })).toBe(true);
  });
});

describe('addressWithoutIgnored', () => {
  const at = (query: string) => `https://example.org/torus-tracer/?${query}`;
  const cleaned = (query: string, defaults = DEFAULT_STATE) => {
    const { state, warnings } = parseQuery(query, defaults);
    return addressWithoutIgnored(at(query), warnings, state, defaults);
  };

  it('drops the values the page ignored and later repeats, keeping the rest as asked', () => {
    expect(cleaned('eye=NaN,0,0&target=1,2&fov=30&FOO=1&pattern=waves&pattern=geometric&inspect=0.5,0.5')).toBe(
      at('fov=30&pattern=waves&inspect=0.5%2C0.5'),
    );
    expect(cleaned('spinAxis=world&shininess=0')).toBe(at('spinAxis=world'));
  });

  it('keeps an older link what it was when every value it had is dropped: it writes the state out', () => {
    const { state } = parseQuery('shininess=0');
    const address = cleaned('shininess=0');
    expect(address).toBe(stateLink(new URL(at('shininess=0')), state));
    expect(parseQuery(new URL(address).search).state).toEqual(state);
  });

  it("keeps what the page's own defaults need, such as stats=1 where the readout starts off", () => {
    const automated = { ...DEFAULT_STATE, stats: false };
    expect(cleaned('stats=1&fov=wide', automated)).toBe(at('stats=1'));
  });

  it("gives the state's link where a fallback touched another parameter", () => {
    const query = 'eye=1,2,3&target=1,2,3&fov=30';
    const { state } = parseQuery(query);
    expect(cleaned(query)).toBe(stateLink(new URL(at(query)), state));
  });
});
