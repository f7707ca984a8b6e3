// The address of a picture: only what differs from the defaults goes in the query, a default
// picture has no query at all, and a user's own image is named as one a link cannot carry.

import { describe, expect, it } from 'vitest';
import { parseQuery } from '../../../src/scene/params';
import { DEFAULT_STATE } from '../../../src/scene/state';
import { addressWithoutIgnored, showsOwnImage, stateLink } from '../../../src/ui/url-sync';

const page = { origin: 'https://example.org', pathname: '/torus-tracer/' };

describe('stateLink', () => {
  it('is the bare page for the default picture', () => {
    expect(stateLink(page, DEFAULT_STATE)).toBe('https://example.org/torus-tracer/');
  });

  it('carries only the parameters that differ from the defaults, in the table order', () => {
    const state = { ...DEFAULT_STATE, pattern: 'waves', majorRadius: 2, animate: false, eye: [0, 1, 5] as const };
    expect(stateLink(page, state)).toBe('https://example.org/torus-tracer/?R=2&eye=0%2C1%2C5&pattern=waves&animate=0');
  });

  it('adds the page parameters beside the scene, after it', () => {
    const state = { ...DEFAULT_STATE, pattern: 'waves' };
    expect(stateLink(page, state, { inspect: '0.5,0.25' })).toBe(
      'https://example.org/torus-tracer/?pattern=waves&inspect=0.5%2C0.25',
    );
    expect(stateLink(page, DEFAULT_STATE, { inspect: '1,0' })).toBe('https://example.org/torus-tracer/?inspect=1%2C0');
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
    expect(cleaned('shininess=0')).toBe('https://example.org/torus-tracer/');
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
