// The notice area with real input at 1280 × 800 and 390 × 844: every value a link asks for that
// cannot be used is named once, in words, and the menus show what is used instead; a notice is
// never clipped and never moves the picture, clears itself once it stops being true, can be
// dismissed, and hostile text is described rather than echoed. The video recorder's status
// reaches the page through it too.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, BrowserSession, type AppPage } from './support/browser-session';
import { waitInPage } from './support/waits';
import { DESKTOP, boxOf, phone, screenshotPage } from './support/layout';

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

const notices = (page: Page) => page.$$eval('#notices li span', (list) => list.map((n) => n.textContent ?? ''));
const selected = (page: Page) =>
  page.$eval('#pattern', (s) => (s as HTMLSelectElement).selectedOptions[0]?.textContent);

/** Notices whose text is cut off: taller than their box, or not wholly on screen. */
const clipped = (page: Page) =>
  page.$$eval('#notices li', (list) =>
    list
      .filter((li) => {
        const r = li.getBoundingClientRect();
        const area = li.parentElement!.getBoundingClientRect();
        return (
          li.scrollHeight > li.clientHeight + 1 ||
          r.top < area.top - 1 ||
          r.bottom > area.bottom + 1 ||
          r.bottom > innerHeight
        );
      })
      .map((li) => li.textContent),
  );

for (const layout of ['desktop', 'phone'] as const) {
  describe(`notices on the ${layout} layout`, () => {
    let app: AppPage;
    beforeAll(async () => {
      app = await session.open('pattern=plaid&animate=0&aa=0', layout === 'phone' ? phone() : DESKTOP);
    });
    afterAll(async () => app?.page.close());
    /** Opens the page at `query` again in the same tab. */
    const reopen = async (query: string) => {
      await app.page.goto(session.url(query), { waitUntil: 'load' });
      await app.page.evaluate(() => window.torusApp.ready);
    };

    it('name an unknown pattern once, in words, and the menu shows the pattern in use', async () => {
      expect(await selected(app.page)).toBe('Checkered');
      expect((await appState(app.page)).pattern).toBe('checkered');
      const said = await notices(app.page);
      expect(said).toEqual([
        'The link\'s pattern "plaid" was ignored: it is no pattern this page has; using the checkered pattern.',
      ]);
      expect(await app.page.$eval('#notices', (n) => n.getAttribute('aria-live'))).toBe('polite');
      expect(await clipped(app.page)).toEqual([]);
      await screenshotPage(app.page, `notices-${layout}`);
      // Choosing a pattern makes the notice untrue: it goes.
      await app.page.focus('#pattern');
      await app.page.keyboard.press('ArrowDown');
      await waitInPage(
        app.page,
        'the pattern notice to clear itself',
        () => document.querySelectorAll('#notices li').length === 0,
        [],
      );
      expect(app.problems).toEqual([]);
    });

    it("say that a link cannot carry someone's own image, and can be dismissed", async () => {
      await reopen('pattern=image-1&animate=0&aa=0');
      expect(await selected(app.page)).toBe('Checkered');
      const [text] = await notices(app.page);
      expect(text).toMatch(/"image-1" was ignored: it is an image someone added on their own device/);
      expect(text).toMatch(/links carry only the built-in patterns; using the checkered pattern\.$/);
      expect(await clipped(app.page)).toEqual([]);
      const dismiss = await boxOf(app.page, '#notices .dismiss');
      expect(Math.min(dismiss.width, dismiss.height)).toBeGreaterThanOrEqual(layout === 'phone' ? 44 : 24);
      if (layout === 'phone')
        await app.page.touchscreen.tap(dismiss.x + dismiss.width / 2, dismiss.y + dismiss.height / 2);
      else await app.page.click('#notices .dismiss');
      expect(await notices(app.page)).toEqual([]);
    });

    it('name each ignored value of a link once, and never move the picture', async () => {
      await reopen('animate=0&aa=0');
      const canvas = await boxOf(app.page, '#view');
      await reopen('animate=0&aa=0&fov=wide&R=-2&view=xray&FOO=1&bar=2&pattern=plaid&light=1');
      expect(await boxOf(app.page, '#view')).toEqual(canvas);
      const said = await notices(app.page);
      for (const name of ['fov "wide"', 'R "-2"', 'view "xray"', 'pattern "plaid"', 'light "1"']) {
        expect(
          said.filter((text) => text.includes(`The link's ${name} was ignored`)),
          name,
        ).toHaveLength(1);
      }
      expect(said.filter((text) => text.includes('"FOO", "bar" were ignored'))).toHaveLength(1);
      expect(said).toHaveLength(6);
      expect(await clipped(app.page)).toEqual([]);
      await screenshotPage(app.page, `notices-many-${layout}`);
      expect(app.problems).toEqual([]);
    });
  });
}

describe('notices at 1280 × 800', () => {
  it('describe a value that is not plain text instead of echoing it', async () => {
    const app = await session.open(`animate=0&size=64x64&view=${encodeURIComponent('<img src=x onerror=alert(1)>')}`);
    const said = await notices(app.page);
    expect(said).toEqual([
      "The link's view value was ignored: it must be one of shaded, normal, mask, uv, depth, shadow; using shaded.",
    ]);
    await app.page.close();
  });

  it("show the video recorder's progress and outcome in the notice area, one notice", async () => {
    const app = await session.open('animate=0&size=64x64&spinSpeed=360', { width: 1280, height: 800 });
    const client = await app.page.createCDPSession();
    await client.send('Page.setDownloadBehavior', { behavior: 'deny' });
    await app.page.click('#video-size', { count: 3 });
    await app.page.keyboard.type('96x96');
    await app.page.select('#video-fps', '12');
    await app.page.click('#save-video');
    await waitInPage(
      app.page,
      "the video's outcome in the notices",
      () => /^Saved .*12 frames/.test(document.querySelector('#notices li span')?.textContent ?? ''),
      [],
    );
    expect(await notices(app.page)).toHaveLength(1);
    expect(await app.page.$eval('#video-status', (s) => (s as HTMLElement).hidden)).toBe(true);
    await app.page.close();
  });

  it('clear Link copied once the picture no longer matches the link', async () => {
    const app = await session.open('animate=0&size=64x64', { width: 1280, height: 800 });
    await app.page.click('#copy-link');
    await waitInPage(
      app.page,
      'the notice about the link',
      () => /link/i.test(document.querySelector('#notices')?.textContent ?? ''),
      [],
    );
    expect((await notices(app.page)).join(' ')).not.toMatch(/own image/);
    await app.page.click('#texture');
    await waitInPage(
      app.page,
      'the link notice to clear itself',
      () => document.querySelectorAll('#notices li').length === 0,
      [],
    );
    expect(app.problems).toEqual([]);
    await app.page.close();
  });
});
