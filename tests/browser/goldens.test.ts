// Golden images of the app's pictures at 256×256 with time frozen: each pattern with the texture
// on, the plain albedo with it off, the debug views, and each quality mode (anti-aliasing off,
// the anti-aliased mask, highlights and shadows off and on under a low light, each filter on a
// grazing view), the horn and a spindle torus, whole and cut open, and the split picture of the
// far scene (320×240). Run `npm run golden:update` to change them (and the README screenshot), then
// look at tests/output/screenshots/. All are drawn on one page with set(), and one is checked
// against a fresh load of its URL.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { resolveEye } from '../../src/scene/frame-values';
import { formatState, parseQuery } from '../../src/scene/params';
import { DEFAULT_STATE } from '../../src/scene/state';
import { BrowserSession, type AppPage } from './support/browser-session';
import { ROOT_DIR, expectGolden } from './support/golden';
import { readCanvas, type Image } from './support/images';
import { resolve } from 'node:path';

const BASE = 'size=256x256&animate=0';

const LOW_LIGHT = `${BASE}&light=20,12`;
const GRAZING = `${BASE}&eye=0,0.35,4.5&fov=30`;

const PICTURES: [name: string, query: string][] = [
  ['checkered', `${BASE}&pattern=checkered`],
  ['geometric', `${BASE}&pattern=geometric`],
  ['waves', `${BASE}&pattern=waves`],
  ['texture-off', `${BASE}&texture=0`],
  ['view-normal', `${BASE}&view=normal`],
  ['view-uv', `${BASE}&view=uv`],
  ['view-depth', `${BASE}&view=depth`],
  ['aa-off', `${BASE}&aa=0`],
  ['mask-aa', `${BASE}&view=mask`],
  ['mask-aa-off', `${BASE}&view=mask&aa=0`],
  ['low-light', LOW_LIGHT],
  ['low-light-no-shadows', `${LOW_LIGHT}&shadows=0`],
  ['low-light-no-specular', `${LOW_LIGHT}&specular=0`],
  ['view-shadow', `${LOW_LIGHT}&view=shadow`],
  ['filter-nearest', `${GRAZING}&filter=nearest`],
  ['filter-linear', `${GRAZING}&filter=linear`],
  ['filter-trilinear', `${GRAZING}&filter=trilinear`],
  ['filter-anisotropic', `${GRAZING}&filter=anisotropic`],
  ['horn', `${BASE}&r=1`],
  ['horn-cut', `${BASE}&r=1&cut=1`],
  ['spindle', `${BASE}&r=1.5`],
  ['spindle-cut', `${BASE}&r=1.5&cut=1`],
];

let session: BrowserSession;
let app: AppPage;

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open(BASE);
});

afterAll(async () => {
  await session?.close();
});

/** A fresh load's state under automation: animated, without the frame-time display. */
const PAGE_DEFAULTS = { ...DEFAULT_STATE, animate: true, stats: false };

/**
 * The picture a fresh load of `query` draws, drawn on the one page with set(): every parameter
 * of the state that query gives is set, the fitted eye written out (an explicit eye is never
 * refitted), so nothing of the picture before remains. Still pictures are exact, so the two agree.
 */
async function render(query: string): Promise<Image> {
  const state = parseQuery(query, PAGE_DEFAULTS).state;
  const aspect = state.size ? state.size.width / state.size.height : 1;
  const params = formatState({ ...state, eye: resolveEye(state, aspect) });
  await app.page.evaluate((p) => window.torusApp.set(p), params);
  return readCanvas(app.page);
}

describe('golden images', () => {
  for (const [name, query] of PICTURES) {
    it(name, async () => {
      const image = await render(query);
      expect(image.width).toBe(256);
      expect(image.height).toBe(256);
      expectGolden(name, image);
    });
  }

  it('compare-far: the split picture at 2000 radii, the closed form left of the divider', async () => {
    const image = await render('size=320x240&animate=0&eye=0,1100,2250&fov=0.08&compare=1&split=0.5');
    expect(image.width).toBe(320);
    expectGolden('compare-far', image);
  });

  it('draws the same picture twice in a row', async () => {
    const first = await render(`${BASE}&pattern=waves`);
    const second = await readCanvas(app.page);
    expect(Buffer.compare(Buffer.from(first.data), Buffer.from(second.data))).toBe(0);
  });

  it('draws on a fresh load what set() drew on the one page', async () => {
    const query = `${LOW_LIGHT}&pattern=geometric`;
    const drawn = await render(query);
    const fresh = await session.open(query);
    const loaded = await readCanvas(fresh.page);
    expect(Buffer.compare(Buffer.from(drawn.data), Buffer.from(loaded.data))).toBe(0);
    await fresh.page.close();
  });

  it('matches the README screenshot (docs/screenshot.png, the default view)', async () => {
    // spinAxis named: a query without it is an older link, with the defaults of then.
    const image = await render('size=720x440&animate=0&spinAxis=torus');
    expectGolden('readme-screenshot', image, resolve(ROOT_DIR, 'docs/screenshot.png'));
  });
});
