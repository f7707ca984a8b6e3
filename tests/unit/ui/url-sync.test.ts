// The address of a picture: only what differs from the defaults goes in the query, a default
// picture has no query at all, and a user's own image is named as one a link cannot carry.

import { describe, expect, it } from 'vitest';
import { parseQuery } from '../../../src/scene/params';
import { DEFAULT_STATE } from '../../../src/scene/state';
import { showsOwnImage, stateLink } from '../../../src/ui/url-sync';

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
