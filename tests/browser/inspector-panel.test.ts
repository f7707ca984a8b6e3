// The ray inspector's interface with real input, at 1280 × 800 and on a 390 × 844 phone (device
// pixel ratio 1/4): in inspect mode a click picks a pixel while a drag still orbits; the keyboard
// alone (I, arrows, Enter, Escape) inspects; hits and misses are said in words; the marker is a
// DOM overlay that never reaches pixels(); Copy JSON gives inspect()'s own data; inspect=fx,fy
// opens the panel, links carry it while open, a bad value is a notice; the animation pauses while
// the panel is open; axe finds nothing with the panel open, and the phone keeps the picture on top.
// The plot: the pointer, a tap and the arrow keys read out t and F(t), Zoom to roots / Whole ray
// toggles, a classic root's error at 20 radii is a gap of 2 px or more, and it matches its golden.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { axeViolations } from './support/axe';
import { copiedTexts, openWithClipboard } from './support/clipboard';
import { appState, BrowserSession, type AppPage, type OpenOptions } from './support/browser-session';
import { PNG } from 'pngjs';
import { expectGolden, saveScreenshot } from './support/golden';
import { DESKTOP, boxOf, phone, reachable, screenshotPage, torusBox, type Box } from './support/layout';
import { waitInPage } from './support/waits';

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

function openWith(query: string, options: OpenOptions = {}): Promise<AppPage> {
  return openWithClipboard(session, query, options);
}

const summary = (page: Page) => page.$eval('#inspect-summary', (p) => p.textContent ?? '');
const sectionShown = (page: Page) => page.$eval('#inspector', (s) => !(s as HTMLElement).hidden);

/** Inspect mode's code loads on its first use: waits for the section it opens. */
const waitForSection = (page: Page) =>
  waitInPage(
    page,
    'the inspector section to open',
    () => !document.querySelector<HTMLElement>('#inspector')!.hidden,
    [],
  );

/** Waits until the panel shows an inspection of the current state (not the prompt, not busy). */
function waitForInspection(page: Page): Promise<void> {
  return waitInPage(
    page,
    'the inspector to show an inspection',
    () => {
      const section = document.querySelector('#inspector')!;
      return (
        !(section as HTMLElement).hidden &&
        section.getAttribute('aria-busy') === 'false' &&
        /^Pixel \(/.test(document.querySelector('#inspect-summary')?.textContent ?? '')
      );
    },
    [],
  );
}

/** A point on the left of the ring, in CSS pixels: a hit from the default view. */
const onRing = (torus: Box) => ({ x: torus.x + torus.width * 0.1, y: torus.y + torus.height / 2 });

describe('desktop, 1280 × 800', () => {
  let app: AppPage;
  let torus: Box;
  beforeAll(async () => {
    app = await openWith('animate=0&aa=0', DESKTOP);
    torus = await torusBox(app.page);
  });

  it('in inspect mode a drag still orbits, and a click picks the pixel', async () => {
    const { page } = app;
    await page.click('#inspect');
    await waitForSection(page);
    expect(await page.$eval('#inspect', (b) => b.getAttribute('aria-pressed'))).toBe('true');
    const eye = (await appState(page)).eye;
    const at = onRing(torus);
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++) await page.mouse.move(at.x + 5 * k, at.y);
    await page.mouse.up();
    const dragged = (await appState(page)).eye;
    expect(dragged).not.toBe(eye);
    expect(await summary(page)).toMatch(/^Click or tap/);
    await page.evaluate((e) => window.torusApp.set({ eye: e! }), eye);
    await page.mouse.click(at.x, at.y);
    await waitForInspection(page);
    expect((await appState(page)).eye).toBe(eye);
    expect(await summary(page)).toMatch(/the ray hits the torus at t = /);
    const words = await page.$eval('#inspector', (s) => s.textContent ?? '');
    expect(words).toMatch(/The three solvers agree|finds \d+ root/);
    expect(words).toMatch(/point \(world\)/);
    expect(words).toMatch(/decided by/);
    expect(await page.$$eval('#inspect-plot .root', (list) => list.length)).toBeGreaterThanOrEqual(3);
    expect(await page.$eval('#inspect-marker', (m) => (m as HTMLElement).hidden)).toBe(false);
    await screenshotPage(page, 'inspector-desktop');
    expect(await axeViolations(page), 'axe with the plot and its equations shown').toEqual([]);
  });

  it('copies inspect() of that pixel as JSON, with a notice', async () => {
    const { page } = app;
    await page.click('#copy-inspection');
    await waitInPage(
      page,
      'the copy notice',
      () => /copied as JSON/.test(document.querySelector('#notices')!.textContent),
      [],
    );
    const [text] = await copiedTexts(page);
    const same = await page.evaluate(async (copied) => {
      const parsed = JSON.parse(copied ?? '{}') as { pixel: [number, number] };
      const direct = await window.torusApp.inspect(parsed.pixel[0], parsed.pixel[1]);
      return JSON.stringify(direct, null, 2) === copied;
    }, text);
    expect(same).toBe(true);
  });

  it('keeps the marker out of pixels(): the picture is the same with the panel open and closed', async () => {
    const { page } = app;
    const open = await page.evaluate(async () => Array.from((await window.torusApp.pixels()).data).join());
    await page.keyboard.press('Escape');
    expect(await sectionShown(page)).toBe(false);
    expect(await page.$eval('#inspect-marker', (m) => (m as HTMLElement).hidden)).toBe(true);
    const closed = await page.evaluate(async () => Array.from((await window.torusApp.pixels()).data).join());
    expect(open === closed).toBe(true);
  });

  it('works with the keyboard alone: I, arrows, Enter, then Escape', async () => {
    const { page } = app;
    await page.focus('#view');
    await page.keyboard.press('i');
    await waitForSection(page);
    expect(await page.$eval('#inspect-crosshair', (c) => (c as HTMLElement).hidden)).toBe(false);
    // The crosshair starts at the centre, in the hole: a miss, said in words.
    await page.keyboard.press('Enter');
    await waitForInspection(page);
    expect(await summary(page)).toMatch(/The ray misses: F\(t\) has no real root/);
    const canvas = await boxOf(page, '#view');
    const steps = Math.round((canvas.x + canvas.width / 2 - onRing(torus).x) / 20);
    const eye = (await appState(page)).eye;
    await page.keyboard.down('Shift');
    for (let k = 0; k < steps; k++) await page.keyboard.press('ArrowLeft');
    await page.keyboard.up('Shift');
    await page.keyboard.press('ArrowUp');
    expect((await appState(page)).eye, 'arrows move the crosshair, not the camera').toBe(eye);
    await page.keyboard.press('Enter');
    await waitForInspection(page);
    expect(await summary(page)).toMatch(/the ray hits the torus/);
    await page.keyboard.press('Escape');
    expect(await sectionShown(page)).toBe(false);
    expect(await page.$eval('#inspect', (b) => b.getAttribute('aria-pressed'))).toBe('false');
    await page.keyboard.press('ArrowLeft');
    expect((await appState(page)).eye, 'outside the mode the arrows orbit').not.toBe(eye);
  });

  it('says why a ray outside the bound misses', async () => {
    const { page } = app;
    await page.click('#inspect');
    const canvas = await boxOf(page, '#view');
    await page.mouse.click(canvas.x + 6, canvas.y + 6);
    await waitForInspection(page);
    expect(await summary(page)).toMatch(/outside the sphere that bounds the torus/);
    expect(await page.$eval('.inspect-figure', (f) => (f as HTMLElement).hidden)).toBe(true);
    expect(await axeViolations(page)).toEqual([]);
    await page.click('#close-inspector');
  });
});

const readout = (page: Page) => page.$eval('#inspect-readout', (p) => p.textContent ?? '');
/** The t of the readout "t = …, F(t) = …". */
const readT = async (page: Page) => Number((await readout(page)).replace(/−/g, '-').match(/^t = ([^,]+),/)?.[1]);

/** The plot's SVG element as an image, at 1 pixel a CSS pixel. */
async function plotImage(page: Page) {
  const box = await boxOf(page, '#inspect-plot');
  const png = PNG.sync.read(Buffer.from(await page.screenshot({ clip: { ...box, scale: 1 } })));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

/** At 20 radii the classic solver's roots are some 0.004 off (1e-3 of the chord): a gap on the plot. */
const FAR_CLASSIC = 'animate=0&aa=0&size=160x120&eye=0,11,22&fov=8&solver=classic&inspect=0.38,0.26';

describe('the plot, at 20 radii with the classic solver', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await openWith(FAR_CLASSIC, { width: 1000, height: 800 });
    await waitForInspection(app.page);
  });
  afterAll(async () => app?.page.close());

  it('shows the classic roots’ error as a gap, sets the equations as MathML, and matches its golden', async () => {
    const { page } = app;
    expect(await summary(page)).toMatch(/the ray hits the torus/);
    expect(await page.$eval('input[value="roots"]', (r) => r.checked)).toBe(true);
    expect(await page.$$eval('#inspect-plot .zero', (list) => list.length), 'a panel for each tube crossed').toBe(2);
    const stems = await page.$$eval('#inspect-plot .stem', (list) =>
      list.map((line) => ({ kind: line.classList[1], x: line.getBoundingClientRect().x })),
    );
    const classic = stems.filter((m) => m.kind === 'classic');
    expect(classic.length).toBe(2);
    for (const m of classic) {
      const gap = Math.min(...stems.filter((n) => n.kind === 'reference').map((n) => Math.abs(n.x - m.x)));
      expect(gap, 'CSS pixels between a classic root and its reference').toBeGreaterThanOrEqual(2);
    }
    expect(await page.$$eval('#inspect-equations math', (list) => list.length)).toBe(2);
    expect(await page.$eval('#inspect-equations', (e) => e.textContent)).toMatch(/F\(t\)=t4−/);
    await page.$eval('#inspector', (s) => s.scrollIntoView({ block: 'start' }));
    await screenshotPage(page, 'inspector-plot-page');
    expectGolden('inspector-plot', await plotImage(page));
  });

  it('reads out t and F(t) under the pointer and the arrow keys, and toggles its zoom', async () => {
    const { page } = app;
    const eye = (await appState(page)).eye;
    const plot = await boxOf(page, '#inspect-plot');
    const inFirstPanel = plot.y + 60 * (plot.width / 320);
    await page.mouse.move(plot.x + plot.width * 0.3, inFirstPanel);
    const left = await readT(page);
    await page.mouse.move(plot.x + plot.width * 0.8, inFirstPanel);
    const right = await readT(page);
    expect(right).toBeGreaterThan(left);
    expect(await readout(page)).toMatch(/^t = [\d.]+, F\(t\) = /);
    await page.mouse.click(plot.x + plot.width * 0.5, inFirstPanel);
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('inspect-plot');
    await page.keyboard.press('Home');
    const start = await readT(page);
    for (let k = 0; k < 5; k++) await page.keyboard.press('ArrowRight');
    expect(await readT(page)).toBeGreaterThan(start);
    saveScreenshot('inspector-plot-cursor', await plotImage(page));
    await page.keyboard.press('End');
    expect(await readT(page), 'End goes on to the last panel').toBeGreaterThan(right + 0.5);
    expect(await page.$eval('#inspect-plot', (s) => s.getAttribute('aria-valuetext'))).toBe(await readout(page));
    expect((await appState(page)).eye, 'arrows on the plot leave the camera').toBe(eye);
    await page.click('input[value="ray"]');
    expect(await page.$eval('#inspect-plot', (s) => s.textContent)).toMatch(/compressed scale/);
    expect(await page.$eval('#inspect-plot-scale', (s) => s.textContent)).toMatch(/^The whole ray/);
    expect(await page.$$eval('#inspect-plot .zero', (list) => list.length)).toBe(1);
    saveScreenshot('inspector-plot-ray', await plotImage(page));
    await page.click('input[value="roots"]');
    expect(await page.$$eval('#inspect-plot .zero', (list) => list.length)).toBe(2);
    expect(await page.$eval('#inspect-eye', (s) => s.textContent)).toMatch(/off the plot, [\d.]+ to its left/);
    expect(await axeViolations(page)).toEqual([]);
    expect(app.problems).toEqual([]);
  });
});

describe('links and the animation', () => {
  it('inspect=0.5,0.5 opens the inspector; Copy link and the address carry it until it closes', async () => {
    const app = await openWith('animate=0&aa=0&size=160x120&inspect=0.5,0.5', { width: 900, height: 600 });
    const { page } = app;
    await waitForInspection(page);
    expect(await summary(page)).toMatch(/^Pixel \(80, 60\) of 160 × 120/);
    await waitInPage(page, 'the address to carry inspect=', () => /inspect=0\.5%2C0\.5/.test(location.search), []);
    await page.click('#copy-link');
    await waitInPage(
      page,
      'the link notice',
      () => /Link copied/.test(document.querySelector('#notices')!.textContent),
      [],
    );
    expect((await copiedTexts(page)).at(-1)).toMatch(/inspect=0\.5%2C0\.5/);
    expect(Object.keys(await appState(page))).not.toContain('inspect');
    await page.keyboard.press('Escape');
    await waitInPage(page, 'the address to drop inspect=', () => !location.search.includes('inspect'), []);
    await page.close();
  });

  it('a bad inspect= value is named in a notice, and the app goes on', async () => {
    const app = await openWith('animate=0&aa=0&size=160x120&inspect=2,x', { width: 900, height: 600 });
    const { page } = app;
    await waitInPage(
      page,
      'the notice naming inspect',
      () => /inspect "2,x" was ignored/.test(document.querySelector('#notices')!.textContent),
      [],
    );
    expect(await page.$eval('#notices', (n) => n.textContent)).not.toMatch(/no parameter of this page/);
    expect(await sectionShown(page)).toBe(false);
    expect(await page.evaluate(() => window.torusApp.frame())).toBeGreaterThan(0);
    await page.close();
  });

  it('pauses the animation while open and resumes it after; Play while open leaves the mode', async () => {
    const app = await openWith('animate=1&aa=0&size=160x120', { width: 900, height: 600 });
    const { page } = app;
    expect((await appState(page)).animate).toBe('1');
    await page.click('#inspect');
    await waitInPage(page, 'the animation to pause', () => window.torusApp.state().animate === '0', []);
    expect(await page.$eval('#pause', (b) => b.textContent)).toBe('Play');
    await page.click('#inspect');
    await waitInPage(page, 'the animation to resume', () => window.torusApp.state().animate === '1', []);
    await page.click('#inspect');
    await waitInPage(page, 'the animation to pause again', () => window.torusApp.state().animate === '0', []);
    await page.click('#pause');
    expect(await sectionShown(page)).toBe(false);
    expect((await appState(page)).animate).toBe('1');
    await page.close();
  });
});

describe('phone, 390 × 844', () => {
  it('keeps the picture on top and the inspector and video controls reachable; axe finds nothing', async () => {
    const app = await openWith('animate=0&aa=0', phone());
    const { page } = app;
    const tapAt = async (x: number, y: number) => page.touchscreen.tap(x, y);
    const button = await boxOf(page, '#inspect');
    await tapAt(button.x + button.width / 2, button.y + button.height / 2);
    await waitForSection(page);
    await waitInPage(
      page,
      'the picture to end above the panel',
      () =>
        document.querySelector('#view')!.getBoundingClientRect().bottom <=
        document.querySelector('#panel')!.getBoundingClientRect().top + 0.5,
      [],
    );
    const canvas = await boxOf(page, '#view');
    const at = onRing(await torusBox(page));
    await tapAt(at.x, at.y);
    await waitForInspection(page);
    expect(canvas.y).toBeLessThanOrEqual(160);
    const tops = await page.$$eval('.toolbar button, .toolbar select', (list) =>
      list.map((el) => Math.round(el.getBoundingClientRect().top)),
    );
    expect(new Set(tops).size, 'the toolbar stays two rows with Inspect in it').toBe(2);
    expect(await page.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(844);
    await page.$eval('#inspector', (s) => s.scrollIntoView({ block: 'start' }));
    await screenshotPage(page, 'inspector-phone');
    const plot = await boxOf(page, '#inspect-plot');
    await tapAt(plot.x + plot.width * 0.6, plot.y + plot.height * 0.25);
    expect(await readout(page), 'a tap on the plot reads it out').toMatch(/^t = [\d.]+, F\(t\) = /);
    expect(await reachable(page, '#inspector-heading')).toBe(true);
    expect(await reachable(page, '#inspect')).toBe(true);
    await page.$eval('#copy-inspection', (b) => b.scrollIntoView({ block: 'center' }));
    expect(await reachable(page, '#copy-inspection')).toBe(true);
    await page.$eval('#save-video', (b) => b.scrollIntoView({ block: 'center' }));
    expect(await reachable(page, '#save-video')).toBe(true);
    expect(await axeViolations(page)).toEqual([]);
    await page.close();
  });
});
