// The embedded picture's links: the Open link carries every scene parameter of the state and no
// `embed` (the same link Copy link makes), the iframe's address is that link plus `embed=1`, and
// the snippet is one <iframe> whose attributes survive any character a link may hold.

import { describe, expect, it } from 'vitest';
import { embedCode, embedLink, openLink } from '../../../../src/features/embed/embed-code';
import { parseQuery } from '../../../../src/scene/params';
import { DEFAULT_STATE } from '../../../../src/scene/state';
import { stateLink } from '../../../../src/ui/url-sync';

const page = { origin: 'https://example.org', pathname: '/torus-tracer/' };
const state = { ...DEFAULT_STATE, pattern: 'waves', texture: false, animate: false, eye: [0, 1, 5] as const };

/** The src attribute of a snippet, its character references read back as a browser would. */
function srcOf(code: string): string {
  const found = /^<iframe src="([^"]*)" /.exec(code);
  if (!found?.[1]) throw new Error(`no src in ${code}`);
  return found[1]
    .replace(/&quot;/g, '"')
    .replace(/&lt;/g, '<')
    .replace(/&gt;/g, '>')
    .replace(/&amp;/g, '&');
}

describe('the Open link', () => {
  it('is the link Copy link makes of the state: every scene parameter, no embed', () => {
    const link = openLink(page, state);
    expect(link).toBe(stateLink(page, state));
    const query = new URL(link).searchParams;
    expect(query.has('embed')).toBe(false);
    expect(parseQuery(new URL(link).search, DEFAULT_STATE).state).toEqual(state);
  });
});

describe('the embedded picture', () => {
  it("is the state's link with embed=1 last, which the scene's parser leaves alone", () => {
    const link = new URL(embedLink(page, state));
    expect([...link.searchParams.keys()].at(-1)).toBe('embed');
    expect(link.searchParams.get('embed')).toBe('1');
    const parsed = parseQuery(link.search, DEFAULT_STATE);
    expect(parsed.warnings).toEqual([]);
    expect(parsed.state).toEqual(state);
    expect(`${link.origin}${link.pathname}`).toBe('https://example.org/torus-tracer/');
  });

  it('is shown by one <iframe> with a title, a size and no border', () => {
    const code = embedCode(embedLink(page, state));
    expect(code).toMatch(/^<iframe [^<>]*><\/iframe>$/);
    expect(code).toContain('width="640" height="360"');
    expect(code).toMatch(/ title="Torus Tracer[^"]*"/);
    expect(code).toContain('style="border: 0"');
    expect(srcOf(code)).toBe(embedLink(page, state));
    expect(embedCode('https://example.org/', 320.4, 200.6)).toContain('width="320" height="201"');
  });

  it('escapes what would end the attribute or start a reference', () => {
    const src = 'https://example.org/a?x=1&amp=2&q="><script>';
    const code = embedCode(src);
    expect(code).not.toContain('"><script>');
    expect(code.split('"').length).toBe(15);
    expect(srcOf(code)).toBe(src);
  });
});
