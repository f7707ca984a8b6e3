// The camera and the keyboard, with real input events: dragging orbits, the wheel and a pinch
// zoom, double-click and R reset; shortcuts work on the page and are ignored in form controls.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { orbitPose } from '../../src/scene/orbit';
import type { Vec3 } from '../../src/math/vec3';
import { appState, afterTwoFrames, BrowserSession, type AppPage } from './support/browser-session';
import { readCanvas } from './support/images';
import { waitInPage } from './support/waits';

let session: BrowserSession;
let app: AppPage;

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=320x240&animate=0', { width: 900, height: 600 });
});
afterAll(async () => session?.close());

const eyeOf = async (page: Page): Promise<Vec3> =>
  (await appState(page)).eye!.split(',').map(Number) as unknown as Vec3;

async function canvasCentre(page: Page): Promise<{ x: number; y: number }> {
  const box = await (await page.$('#view'))!.boundingBox();
  return { x: box!.x + box!.width / 2, y: box!.y + box!.height / 2 };
}

describe('camera', () => {
  it('orbits when the torus is dragged', async () => {
    const before = orbitPose(await eyeOf(app.page), [0, 0, 0]);
    const picture = await readCanvas(app.page);
    const { x, y } = await canvasCentre(app.page);
    await app.page.mouse.move(x, y);
    await app.page.mouse.down();
    for (let k = 1; k <= 10; k++) await app.page.mouse.move(x - 10 * k, y + 4 * k);
    await app.page.mouse.up();
    await afterTwoFrames(app.page);
    const after = orbitPose(await eyeOf(app.page), [0, 0, 0]);
    expect(after.azimuth - before.azimuth).toBeCloseTo(100 * 0.4, 0);
    expect(after.elevation - before.elevation).toBeCloseTo(40 * 0.4, 0);
    expect(after.distance).toBeCloseTo(before.distance, 6);
    const moved = await readCanvas(app.page);
    expect(Buffer.compare(Buffer.from(picture.data), Buffer.from(moved.data))).not.toBe(0);
  });

  it('zooms with the wheel', async () => {
    const before = orbitPose(await eyeOf(app.page), [0, 0, 0]).distance;
    const { x, y } = await canvasCentre(app.page);
    await app.page.mouse.move(x, y);
    await app.page.mouse.wheel({ deltaY: 200 });
    await afterTwoFrames(app.page);
    const out = orbitPose(await eyeOf(app.page), [0, 0, 0]).distance;
    expect(out / before).toBeCloseTo(Math.exp(200 * 0.0015), 2);
    await app.page.mouse.wheel({ deltaY: -400 });
    await afterTwoFrames(app.page);
    expect(orbitPose(await eyeOf(app.page), [0, 0, 0]).distance / out).toBeCloseTo(Math.exp(-400 * 0.0015), 2);
  });

  it('zooms with a two-finger pinch', async () => {
    const before = orbitPose(await eyeOf(app.page), [0, 0, 0]).distance;
    const { x, y } = await canvasCentre(app.page);
    const client = await app.page.createCDPSession();
    const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', spread: number) =>
      client.send('Input.dispatchTouchEvent', {
        type,
        touchPoints:
          type === 'touchEnd'
            ? []
            : [
                { x: x - spread, y, id: 1 },
                { x: x + spread, y, id: 2 },
              ],
      });
    await touch('touchStart', 40);
    for (let spread = 50; spread <= 120; spread += 10) await touch('touchMove', spread);
    await touch('touchEnd', 0);
    await afterTwoFrames(app.page);
    const after = orbitPose(await eyeOf(app.page), [0, 0, 0]).distance;
    expect(after / before).toBeCloseTo(40 / 120, 1);
  });

  it('resets the view on double-click, after which the camera is fitted again', async () => {
    const { x, y } = await canvasCentre(app.page);
    await app.page.mouse.click(x, y, { count: 2 });
    await afterTwoFrames(app.page);
    // The address follows a moment later (it is replaced at most every 200 ms).
    await waitInPage(app.page, 'the address to drop eye', () => !new URLSearchParams(location.search).has('eye'), []);
    const fitted = orbitPose(await eyeOf(app.page), [0, 0, 0]);
    expect(fitted.azimuth).toBeCloseTo(0, 6);
    expect(fitted.elevation).toBeCloseTo((Math.atan2(0.55, 1) * 180) / Math.PI, 6);
  });
});

describe('keyboard shortcuts', () => {
  it('lists them in the page', async () => {
    const keys = await app.page.$$eval('#shortcuts kbd', (list) => list.map((k) => k.textContent));
    expect(keys).toEqual(['Space', 'T', 'N', 'R']);
  });

  it('Space plays and pauses, T toggles the texture, N picks the next pattern', async () => {
    await app.page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await app.page.keyboard.press('Space');
    expect((await appState(app.page)).animate).toBe('1');
    expect(await app.page.$eval('#pause', (b) => b.textContent)).toBe('Pause');
    await app.page.keyboard.press('Space');
    expect((await appState(app.page)).animate).toBe('0');
    const texture = (await appState(app.page)).texture;
    await app.page.keyboard.press('t');
    expect((await appState(app.page)).texture).toBe(texture === '1' ? '0' : '1');
    await app.page.keyboard.press('KeyT');
    expect((await appState(app.page)).texture).toBe(texture);
    const pattern = (await appState(app.page)).pattern;
    await app.page.keyboard.press('n');
    expect((await appState(app.page)).pattern).not.toBe(pattern);
  });

  it('R resets a moved view', async () => {
    await app.page.evaluate(() => window.torusApp.set({ eye: '5,5,5' }));
    await app.page.keyboard.press('r');
    await afterTwoFrames(app.page);
    expect(orbitPose(await eyeOf(app.page), [0, 0, 0]).azimuth).toBeCloseTo(0, 6);
  });

  it('ignores them while a form control has focus', async () => {
    await app.page.focus('#setting-view');
    const before = await appState(app.page);
    await app.page.keyboard.press('t');
    await app.page.keyboard.press('n');
    const after = await appState(app.page);
    expect([after.texture, after.pattern]).toEqual([before.texture, before.pattern]);
    await app.page.focus('#texture');
    await app.page.keyboard.press('Space');
    expect((await appState(app.page)).animate, 'Space presses the focused button, it does not pause').toBe(
      before.animate,
    );
    expect((await appState(app.page)).texture).not.toBe(before.texture);
  });

  it('caused no page or console errors', () => {
    expect(app.problems).toEqual([]);
  });
});
