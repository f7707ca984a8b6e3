// The keyboard, with real key presses on the desktop (1280 × 800) and phone (390 × 844) layouts:
// the page's shortcuts work whatever button was clicked last, a control keeps the keys it uses
// (a button reached with the keyboard keeps Space), the picture takes focus, arrows orbit, Shift
// and arrows pan, + and − zoom, and the list of keys is in the page.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { orbitPose } from '../../src/scene/orbit';
import { length, sub, type Vec3 } from '../../src/math/vec3';
import { appState, afterTwoFrames, BrowserSession, type AppPage } from './support/browser-session';
import { DESKTOP, phone } from './support/layout';

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

const vec = (text: string | undefined): Vec3 => (text ?? '').split(',').map(Number) as unknown as Vec3;
const focused = (page: Page) => page.evaluate(() => document.activeElement?.id ?? '');

for (const [layout, width, height] of [
  ['desktop', 1280, 800],
  ['phone', 390, 844],
] as const) {
  describe(`keys on the ${layout} layout (${width} × ${height})`, () => {
    let app: AppPage;
    beforeAll(async () => {
      app = await session.open('animate=0&aa=0', layout === 'phone' ? phone() : DESKTOP);
    });

    it('lists them in the page', async () => {
      const keys = await app.page.$$eval('#shortcuts dt', (list) => list.map((k) => k.textContent));
      expect(keys).toEqual(['Space', 'T', 'N', 'R', 'I', '← → ↑ ↓', 'Shift + arrows', '+ −', 'Enter', 'Esc']);
      expect(await app.page.$eval('#keys h2', (h) => h.textContent)).toBe('Keys');
    });

    it('Space pauses after a click on any button, which does not take the key', async () => {
      for (const button of ['#texture', '#pause', '#add-image']) {
        if (button === '#add-image') {
          // The file chooser the click opens is dismissed at once.
          const chooser = app.page.waitForFileChooser({ timeout: 10_000 });
          await app.page.click(button);
          await (await chooser).cancel();
        } else {
          await app.page.click(button);
        }
        const before = await appState(app.page);
        await app.page.keyboard.press('Space');
        const after = await appState(app.page);
        expect(after.animate, `Space after a click on ${button}`).toBe(before.animate === '1' ? '0' : '1');
        expect(after.texture, `Space after a click on ${button}`).toBe(before.texture);
      }
      await app.page.evaluate(() => window.torusApp.set({ animate: '0', texture: '1' }));
    });

    it('a button reached with Tab keeps Space; T, N and R work anywhere else', async () => {
      await app.page.focus('#pattern');
      await app.page.keyboard.press('Tab');
      expect(await focused(app.page)).toBe('texture');
      const before = await appState(app.page);
      await app.page.keyboard.press('Space');
      let after = await appState(app.page);
      expect([after.texture, after.animate]).toEqual([before.texture === '1' ? '0' : '1', before.animate]);
      await app.page.keyboard.press('t');
      expect((await appState(app.page)).texture).toBe(before.texture);
      await app.page.keyboard.press('n');
      expect((await appState(app.page)).pattern).not.toBe(before.pattern);
      await app.page.focus('#pattern');
      await app.page.keyboard.press('t');
      after = await appState(app.page);
      expect(after.texture, 'a menu keeps its keys (type-ahead)').toBe(before.texture);
      await app.page.evaluate(() => window.torusApp.set({ pattern: 'checkered', eye: '5,5,5' }));
      await app.page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
      await app.page.keyboard.press('r');
      await afterTwoFrames(app.page);
      expect(orbitPose(vec((await appState(app.page)).eye), [0, 0, 0]).azimuth).toBeCloseTo(0, 6);
    });

    it('the picture takes focus with Tab; arrows orbit, Shift + arrows pan, + and − zoom', async () => {
      await app.page.focus('#settings-toggle');
      await app.page.keyboard.press('Tab');
      expect(await focused(app.page)).toBe('view');
      const pose = orbitPose(vec((await appState(app.page)).eye), [0, 0, 0]);
      await app.page.keyboard.press('ArrowLeft');
      await app.page.keyboard.press('ArrowUp');
      const turned = orbitPose(vec((await appState(app.page)).eye), [0, 0, 0]);
      expect(turned.azimuth - pose.azimuth).toBeCloseTo(5, 6);
      expect(turned.elevation - pose.elevation).toBeCloseTo(-5, 6);
      await app.page.keyboard.press('+');
      await app.page.keyboard.press('+');
      const nearer = orbitPose(vec((await appState(app.page)).eye), [0, 0, 0]);
      expect(nearer.distance / turned.distance).toBeCloseTo(1 / 1.15 ** 2, 6);
      await app.page.keyboard.press('-');
      expect(orbitPose(vec((await appState(app.page)).eye), [0, 0, 0]).distance / nearer.distance).toBeCloseTo(1.15, 6);
      const state = await appState(app.page);
      await app.page.keyboard.down('Shift');
      await app.page.keyboard.press('ArrowRight');
      await app.page.keyboard.up('Shift');
      const panned = await appState(app.page);
      const moved = sub(vec(panned.target), vec(state.target));
      expect(length(moved)).toBeGreaterThan(0.01);
      expect(
        length(sub(sub(vec(panned.eye), vec(panned.target)), sub(vec(state.eye), vec(state.target)))),
      ).toBeLessThan(1e-9);
    });
  });
}
