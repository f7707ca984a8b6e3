// The default turn shows the torus: at each of 24 phases of the default animation (spin 20° +
// 15°·k, time frozen, every other setting the default), the hole shows in the mask view (the
// background at the pixel where the torus's centre projects, the torus on all four sides of it
// along that pixel's row and column) and at least half of the torus's pixels are directly lit
// (1.0 in the shadow view), with the light turning with the torus.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession } from './support/browser-session';
import { saveScreenshot } from './support/golden';
import type { Image } from './support/images';

const WIDTH = 160;
const HEIGHT = 120;
const PHASES = Array.from({ length: 24 }, (_, k) => 20 + 15 * k);

let session: BrowserSession;
let page: Page;
beforeAll(async () => {
  session = await BrowserSession.start();
  // A query naming spinAxis is not an older link: the defaults are today's.
  ({ page } = await session.open(`size=${WIDTH}x${HEIGHT}&animate=0&spinAxis=torus`));
});
afterAll(async () => session?.close());

async function picture(params: Record<string, string>): Promise<Image> {
  const { width, height, data } = await page.evaluate(async (p) => {
    await window.torusApp.set(p);
    const drawn = await window.torusApp.pixels();
    return { width: drawn.width, height: drawn.height, data: Array.from(drawn.data) };
  }, params);
  return { width, height, data: Uint8Array.from(data) };
}

const red = (image: Image, x: number, y: number) => image.data[4 * (y * image.width + x)] ?? 0;

/** Whether the mask shows background at (cx, cy) and torus somewhere along its row and column on each side. */
function holeShows(mask: Image, cx: number, cy: number): boolean {
  const torus = (x: number, y: number) => red(mask, x, y) === 255;
  if (torus(cx, cy)) return false;
  const along = (from: number, to: number, at: (i: number) => boolean) => {
    for (let i = from; i !== to; i += Math.sign(to - from)) if (at(i)) return true;
    return false;
  };
  return (
    along(cx, -1, (x) => torus(x, cy)) &&
    along(cx, mask.width, (x) => torus(x, cy)) &&
    along(cy, -1, (y) => torus(cx, y)) &&
    along(cy, mask.height, (y) => torus(cx, y))
  );
}

describe('the default turn', () => {
  it('shows the hole and lights at least half of the torus at each of 24 phases', async () => {
    // The torus's centre is the camera's target: it projects to the middle of the picture.
    const [cx, cy] = [WIDTH / 2, HEIGHT / 2].map(Math.floor) as [number, number];
    const failures: string[] = [];
    for (const spin of PHASES) {
      const mask = await picture({ spin: String(spin), view: 'mask', aa: '0' });
      const shadow = await picture({ view: 'shadow' });
      let torus = 0;
      let lit = 0;
      for (let i = 0; i < mask.data.length; i += 4) {
        if (mask.data[i] !== 255) continue;
        torus += 1;
        if (shadow.data[i] === 255) lit += 1;
      }
      if (!holeShows(mask, cx, cy)) failures.push(`spin ${spin}: the hole does not show`);
      if (lit < torus / 2) failures.push(`spin ${spin}: ${lit} of ${torus} torus pixels lit`);
      if (spin === 20 + 15 * 9) saveScreenshot('default-turn-shadow-155', shadow);
    }
    expect(failures).toEqual([]);
    await picture({ view: 'shaded', aa: '1', spin: '20' });
  });
});
