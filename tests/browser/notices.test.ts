// The notice area with real input at 1280 × 800 and 390 × 844: every value a link asks for that
// cannot be used is named once, in words, and the menus show what is used instead; several fold
// into one notice, the address drops them at once, and the stack covers at most a quarter of the
// picture; a notice is never clipped and never moves the picture, clears itself once it stops
// being true, can be dismissed (one, all, or with Esc), and hostile text is described rather than
// echoed. The video recorder's status reaches the page through it too.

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

const notices = (page: Page) =>
  page.$$eval('#notices > li', (list) => list.map((n) => n.querySelector('span')!.textContent ?? ''));
/** The lines folded under a notice's Show each. */
const foldedLines = (page: Page) =>
  page.$$eval('#notices .notice-details li', (list) => list.map((n) => n.textContent ?? ''));

/** The share of the canvas's area that the notice stack covers. */
const stackShare = (page: Page) =>
  page.evaluate(() => {
    const stack = document.querySelector('.notices')!.getBoundingClientRect();
    const picture = document.querySelector('#view')!.getBoundingClientRect();
    const width = Math.max(0, Math.min(stack.right, picture.right) - Math.max(stack.left, picture.left));
    const height = Math.max(0, Math.min(stack.bottom, picture.bottom) - Math.max(stack.top, picture.top));
    return (width * height) / (picture.width * picture.height);
  });

/** Five values no scene can use, as a new user met them. */
const FIVE_BAD = 'animate=0&aa=0&eye=NaN,0,0&target=1,2&light=500,500&shininess=0&spinSpeed=1e30';
const selected = (page: Page) =>
  page.$eval('#pattern', (s) => (s as HTMLSelectElement).selectedOptions[0]?.textContent);

/** Notices whose text is cut off: taller than their box, or not wholly on screen. */
const clipped = (page: Page) =>
  page.$$eval('#notices > li', (list) =>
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

    it('fold the ignored values of a link into one notice, within a quarter of the picture', async () => {
      await reopen('animate=0&aa=0');
      const canvas = await boxOf(app.page, '#view');
      await reopen(FIVE_BAD);
      expect(await boxOf(app.page, '#view')).toEqual(canvas);
      expect(await notices(app.page)).toEqual(['5 values in this link were ignored.']);
      // Show each, by keyboard on the desktop and by touch on the phone.
      if (layout === 'phone') {
        const summary = await boxOf(app.page, '#notices summary');
        expect(summary.height).toBeGreaterThanOrEqual(44);
        await app.page.touchscreen.tap(summary.x + summary.width / 2, summary.y + summary.height / 2);
      } else {
        await app.page.focus('#notices summary');
        await app.page.keyboard.press('Enter');
      }
      await waitInPage(
        app.page,
        'the lines to unfold',
        () => document.querySelector('#notices details')!.hasAttribute('open'),
        [],
      );
      const lines = await foldedLines(app.page);
      for (const name of ['eye "NaN,0,0"', 'target "1,2"', 'light "500,500"', 'shininess "0"', 'spinSpeed "1e30"']) {
        expect(
          lines.filter((text) => text.startsWith(`The link's ${name} was ignored`)),
          name,
        ).toHaveLength(1);
      }
      expect(lines).toHaveLength(5);
      const share = await stackShare(app.page);
      console.log(`notice stack, ${layout}, five values unfolded: ${(share * 100).toFixed(1)} % of the picture`);
      expect(share).toBeLessThanOrEqual(0.25);
      expect(await clipped(app.page)).toEqual([]);
      await screenshotPage(app.page, `notices-many-${layout}`);
      // The address already drops what was ignored, so a reload is clean.
      const asked = new URLSearchParams(FIVE_BAD);
      const shown = new URLSearchParams(await app.page.evaluate(() => location.search));
      for (const name of ['eye', 'target', 'light', 'shininess', 'spinSpeed']) {
        expect(shown.get(name), name).not.toBe(asked.get(name));
      }
      await app.page.reload({ waitUntil: 'load' });
      await app.page.evaluate(() => window.torusApp.ready);
      expect(await notices(app.page)).toEqual([]);
    });

    it('close all at once with Esc or Dismiss all', async () => {
      await reopen(`${FIVE_BAD}&pattern=plaid&FOO=1`);
      await app.page.evaluate(() => window.torusApp.set({ fov: 'wide' }));
      await waitInPage(app.page, 'two notices', () => document.querySelectorAll('#notices > li').length === 2, []);
      expect((await notices(app.page))[0]).toBe('7 values in this link were ignored.');
      if (layout === 'phone') {
        const all = await boxOf(app.page, '#dismiss-notices');
        expect(all.height).toBeGreaterThanOrEqual(44);
        await app.page.touchscreen.tap(all.x + all.width / 2, all.y + all.height / 2);
      } else {
        await app.page.focus('#view');
        await app.page.keyboard.press('Escape');
      }
      await waitInPage(
        app.page,
        'every notice to go',
        () => document.querySelectorAll('#notices > li').length === 0,
        [],
      );
      expect(await app.page.$eval('#dismiss-notices', (b) => (b as HTMLElement).hidden)).toBe(true);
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

  it('name a repeated parameter whose later value was ignored', async () => {
    const app = await session.open('animate=0&size=64x64&pattern=waves&pattern=geometric');
    expect(await notices(app.page)).toEqual([
      'The link\'s pattern "geometric" was ignored: it repeats pattern; the first one (waves) counts.',
    ]);
    expect(await selected(app.page)).toBe('Waves');
    await app.page.close();
  });

  it("show the video recorder's progress and outcome in the notice area, one notice", async () => {
    const app = await session.open('animate=0&size=64x64&spinSpeed=360', { width: 1280, height: 800 });
    const client = await app.page.createCDPSession();
    await client.send('Page.setDownloadBehavior', { behavior: 'deny' });
    // The video's controls are bound after the first frame; Save video is enabled then.
    await waitInPage(
      app.page,
      'Save video to be enabled',
      () => !document.querySelector<HTMLButtonElement>('#save-video')!.disabled,
      [],
    );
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
    await app.page.close();
  });
});
