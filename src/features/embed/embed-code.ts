// The links an embedded picture lives by: the iframe's address (the state's link plus `embed=1`),
// the "Open in Torus Tracer" link (the state's link, every scene parameter and no `embed`, as Copy
// link makes it) and the <iframe> snippet that Copy embed code puts on the clipboard.

import { EMBED_PARAM } from '../../scene/page-params';
import type { SceneState } from '../../scene/state';
import { stateLink, type PagePlace } from '../../ui/url-sync';

/** The iframe's size in a snippet, CSS pixels: a 16:9 picture that fits a column of text. */
export const EMBED_WIDTH = 640;
export const EMBED_HEIGHT = 360;

/** The full app at `state`'s picture: what the embedded picture's Open link points at. */
export const openLink = (page: PagePlace, state: SceneState): string => stateLink(page, state);

/** The embedded picture of `state`: its link with `embed=1` last. */
export const embedLink = (page: PagePlace, state: SceneState): string => stateLink(page, state, { [EMBED_PARAM]: '1' });

/** Text set inside a double-quoted HTML attribute. */
const attribute = (text: string): string =>
  text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/**
 * The <iframe> element that shows `src` in a page: a title for assistive technology, no border,
 * fullscreen allowed and loaded only once scrolled near.
 */
export function embedCode(src: string, width = EMBED_WIDTH, height = EMBED_HEIGHT): string {
  const attributes = [
    `src="${attribute(src)}"`,
    `width="${Math.round(width)}"`,
    `height="${Math.round(height)}"`,
    'title="Torus Tracer: a ray-traced torus"',
    'style="border: 0"',
    'allow="fullscreen"',
    'loading="lazy"',
  ];
  return `<iframe ${attributes.join(' ')}></iframe>`;
}
