// The controls a maths tool has, through real input: a value typed into a slider's field (and a bad
// one, shown by the typed-value rule while the state stays), arrow keys for fine and coarse steps,
// the camera presets' eyes, the field of view keeping the fitted view, fullscreen, the time
// scrubber (typed and dragged, Play going on from there), typing on a phone by touch, and axe on
// the desktop and phone layouts with the new controls shown.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { fittedDistance } from '../../src/scene/camera';
import { wrapDegrees } from '../../src/scene/state';
import { STEPS } from '../../src/ui/slider-scale';
import { appState, afterTwoFrames, BrowserSession, type AppPage } from './support/browser-session';
import { axeViolations } from './support/axe';
import { readCanvas } from './support/images';
import { DESKTOP, boxOf, phone, screenshotPage, torusBox } from './support/layout';
import { waitForFrames, waitInPage } from './support/waits';

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

/** axe's script is let in past the page's content security policy. */
const allowAxe = (page: Page) => page.setBypassCSP(true);

/** The study controls load after the first frame: waits for the last of them to be built. */
const waitForStudyControls = (page: Page) =>
  waitInPage(page, 'the study controls to load', () => document.querySelector('#setting-spin-at-zero-value'), []);

/** Replaces a field's text as a user does (select all, type) and presses Enter. */
async function typeInto(page: Page, selector: string, text: string): Promise<void> {
  await page.click(selector, { clickCount: 3 });
  await page.keyboard.type(text);
  await page.keyboard.press('Enter');
  await afterTwoFrames(page);
}

const fieldValue = (page: Page, selector: string) => page.$eval(selector, (input) => (input as HTMLInputElement).value);
const vector = (text: string | undefined) => (text ?? '').split(',').map(Number);
const canvasAspect = (page: Page) =>
  page.$eval('#view', (canvas) => (canvas as HTMLCanvasElement).width / (canvas as HTMLCanvasElement).height);

describe('desktop, 1280 × 800', () => {
  let app: AppPage;
  let page: Page;
  beforeAll(async () => {
    app = await session.open('animate=0&aa=0', { ...DESKTOP, beforeNavigation: allowAxe });
    page = app.page;
    await waitForStudyControls(page);
  });
  afterAll(async () => page?.close());

  it('applies a value typed into a slider’s field; a bad one is named and the state stays', async () => {
    await typeInto(page, '#setting-light-azimuth-value', '45');
    expect(vector((await appState(page)).light)[0]).toBe(45);
    expect(await page.$eval('#setting-light-azimuth', (s) => (s as HTMLInputElement).value)).toBe('45');
    const before = await appState(page);
    await typeInto(page, '#setting-light-azimuth-value', 'abc');
    expect(await page.$eval('#setting-light-azimuth-value', (f) => f.getAttribute('aria-invalid'))).toBe('true');
    expect(await page.$eval('#setting-light-azimuth-problem', (p) => (p as HTMLElement).hidden)).toBe(false);
    expect(await page.$eval('#setting-light-azimuth-problem', (p) => p.textContent)).toMatch(/Azimuth takes a number/);
    await typeInto(page, '#setting-light-azimuth-value', '400');
    expect(await page.$eval('#setting-light-azimuth-problem', (p) => p.textContent)).toMatch(
      /Azimuth runs from -180 to 180°.*Use 180/,
    );
    expect(await appState(page)).toEqual(before);
    await page.keyboard.press('Escape');
    expect(await fieldValue(page, '#setting-light-azimuth-value')).toBe('45');
    expect(await page.$eval('#setting-light-azimuth-value', (f) => f.hasAttribute('aria-invalid'))).toBe(false);
  });

  it('adjusts finely with the arrow keys, and by ten steps with Shift or Page Up', async () => {
    await page.focus('#setting-light-azimuth-value');
    await page.keyboard.press('ArrowUp');
    expect(vector((await appState(page)).light)[0]).toBe(46);
    await page.keyboard.down('Shift');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.up('Shift');
    expect(vector((await appState(page)).light)[0]).toBe(56);
    await page.keyboard.press('PageDown');
    expect(vector((await appState(page)).light)[0]).toBe(46);
    await page.focus('#setting-light-azimuth');
    await page.keyboard.down('Shift');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.up('Shift');
    await afterTwoFrames(page);
    expect(vector((await appState(page)).light)[0]).toBe(56);
    await page.keyboard.press('ArrowLeft');
    await afterTwoFrames(page);
    expect(vector((await appState(page)).light)[0]).toBe(55);
    // The field follows the slider once it is not being edited.
    expect(await fieldValue(page, '#setting-light-azimuth-value')).toBe('55');
    // A logarithmic slider's field steps one track position: R moves by a fraction of a percent.
    await page.focus('#setting-major-radius-value');
    await page.keyboard.press('ArrowUp');
    const R = Number((await appState(page)).R);
    expect(R).toBeGreaterThan(1);
    expect(R).toBeLessThan(1.01);
    await typeInto(page, '#setting-major-radius-value', '1');
    await page.click('#reset-view');
  });

  it('moves the camera to each preset at the fitted distance, in the world’s frame', async () => {
    const aspect = await canvasAspect(page);
    const d = fittedDistance(1.4, 45, aspect);
    const expected: Record<string, number[]> = {
      front: [0, 0, d],
      side: [d, 0, 0],
      top: [0, d, 0],
    };
    for (const [preset, eye] of Object.entries(expected)) {
      await page.click(`#view-${preset}`);
      await afterTwoFrames(page);
      const state = await appState(page);
      vector(state.eye).forEach((c, k) => expect(c).toBeCloseTo(eye[k]!, 9));
      expect(state.target).toBe('0,0,0');
      expect(await page.$eval(`#view-${preset}`, (b) => b.getAttribute('aria-pressed'))).toBe('true');
    }
    // From the top the picture still shows the torus: the contract's basis looks straight down.
    const top = await torusBox(page);
    expect(top.width).toBeGreaterThan(20);
    await page.click('#view-default');
    await afterTwoFrames(page);
    const fitted = vector((await appState(page)).eye);
    expect(Math.hypot(...fitted)).toBeCloseTo(d, 9);
    expect(fitted[1]! / fitted[2]!).toBeCloseTo(0.55, 9);
    expect(await page.$eval('#view-default', (b) => b.getAttribute('aria-pressed'))).toBe('true');
    expect(await page.$eval('#reset-view', (b) => (b as HTMLButtonElement).disabled)).toBe(true);
  });

  it('changes the picture with the field of view and keeps the fitted view fitted', async () => {
    const aspect = await canvasAspect(page);
    const wide = await torusBox(page);
    const widePicture = await readCanvas(page);
    await typeInto(page, '#setting-fov-value', '20');
    // The perspective changes: nearer parts shrink, farther ones grow.
    const narrowPicture = await readCanvas(page);
    let changed = 0;
    for (let k = 0; k < widePicture.data.length; k += 4) {
      if (Math.abs(widePicture.data[k]! - narrowPicture.data[k]!) > 8) changed++;
    }
    expect(changed / (widePicture.width * widePicture.height)).toBeGreaterThan(0.01);
    let state = await appState(page);
    expect(state.fov).toBe('20');
    expect(Math.hypot(...vector(state.eye))).toBeCloseTo(fittedDistance(1.4, 20, aspect), 9);
    const narrow = await torusBox(page);
    // The torus keeps its size on screen (within a pixel or two of perspective), as a fitted view does.
    expect(Math.abs(narrow.width - wide.width)).toBeLessThan(0.08 * wide.width);
    // A preset's camera is fitted too: it keeps its direction at the new fitted distance.
    await page.click('#view-side');
    await page.focus('#setting-fov');
    await page.keyboard.press('End');
    await afterTwoFrames(page);
    state = await appState(page);
    expect(state.fov).toBe('170');
    const side = vector(state.eye);
    expect(side[0]).toBeCloseTo(fittedDistance(1.4, 170, aspect), 9);
    expect([side[1], side[2]]).toEqual([0, 0]);
    // An eye placed elsewhere stays where it is: the field of view zooms.
    await page.evaluate(() => window.torusApp.set({ eye: '0,2,9', fov: '45' }));
    await typeInto(page, '#setting-fov-value', '30');
    state = await appState(page);
    expect([state.eye, state.fov]).toEqual(['0,2,9', '30']);
    await page.click('#reset-view');
    await afterTwoFrames(page);
  });

  it('toggles fullscreen on the whole page, panel included', async () => {
    expect(await page.$eval('#fullscreen', (b) => (b as HTMLElement).hidden)).toBe(false);
    // The button follows the document's fullscreenchange event, which comes after the element changes.
    const pressed = (value: string) => document.querySelector('#fullscreen')?.getAttribute('aria-pressed') === value;
    await page.click('#fullscreen');
    await waitInPage(page, 'fullscreen', () => document.fullscreenElement === document.documentElement, []);
    await waitInPage(page, 'the button pressed', pressed, ['true']);
    expect(await page.$eval('#panel', (p) => p.getBoundingClientRect().width > 0)).toBe(true);
    await page.click('#fullscreen');
    await waitInPage(page, 'fullscreen to end', () => document.fullscreenElement === null, []);
    await waitInPage(page, 'the button released', pressed, ['false']);
  });

  it('sets the animated time by typing and dragging; Play goes on from there', async () => {
    // The default link's pose: spin 20° at time 0, 24°/s, the tilt still.
    await typeInto(page, '#setting-time-value', '5');
    let state = await appState(page);
    expect(Number(state.spin)).toBeCloseTo(140, 9);
    expect(await fieldValue(page, '#setting-spin-at-zero-value')).toBe('20');
    // The address carries the pose of that time: opened, it shows the same picture at its time 0.
    await waitInPage(page, 'the address to carry the pose', () => /[?&]spin=140(&|$)/.test(location.search), []);
    // The track spans one turn at 24°/s, 15 s: its middle is 7.5 s, and the time is exactly the
    // thumb's place in the turn. The field had focus until the click: it shows the new time once
    // it loses focus, without waiting for a frame.
    await page.$eval('#setting-time', (slider) => {
      slider.scrollIntoView({ block: 'center' });
      const input = slider as HTMLInputElement;
      input.addEventListener('input', () => (input.dataset.trackAt = input.value), { once: true });
    });
    const track = await boxOf(page, '#setting-time');
    await page.mouse.click(track.x + track.width / 2, track.y + track.height / 2);
    await afterTwoFrames(page);
    state = await appState(page);
    const dragged = Number(await fieldValue(page, '#setting-time-value'));
    const fraction = Number(await page.$eval('#setting-time', (s) => (s as HTMLElement).dataset.trackAt)) / STEPS;
    expect(Math.abs(dragged - 7.5)).toBeLessThan(0.5);
    expect(dragged).toBeCloseTo(15 * fraction, 2);
    expect(Number(state.spin)).toBeCloseTo(wrapDegrees(20 + 24 * dragged), 0);
    // The keyboard steps the track by a thousandth of the span, 15 ms: 0.36° of spin.
    await page.keyboard.press('ArrowRight');
    await afterTwoFrames(page);
    expect(Number((await appState(page)).spin) - Number(state.spin)).toBeCloseTo(0.36, 1);
    // The pose at time 0 moves the whole animation: at this time the spin follows it.
    await typeInto(page, '#setting-spin-at-zero-value', '50');
    expect(Number((await appState(page)).spin)).toBeCloseTo(wrapDegrees(50 + 24 * dragged), 0);
    await page.click('#pause');
    await waitForFrames(page, await page.evaluate(() => window.torusApp.debug.frameCount()), 3);
    await page.click('#pause');
    await afterTwoFrames(page);
    state = await appState(page);
    const later = Number(await fieldValue(page, '#setting-time-value'));
    expect(later).toBeGreaterThan(dragged);
    expect(Math.abs(wrapDegrees(Number(state.spin) - (50 + 24 * later)))).toBeLessThan(0.2);
    expect(await fieldValue(page, '#setting-spin-at-zero-value')).toBe('50');
  });

  it('shows a time set while its field has focus once the field loses it, before any frame', async () => {
    // All in one task: no frame comes between the input and the blur to bring the time in.
    const [heldWhileFocused, shown, expected] = await page.evaluate((steps) => {
      const field = document.querySelector('#setting-time-value') as HTMLInputElement;
      const slider = document.querySelector('#setting-time') as HTMLInputElement;
      const before = field.value;
      const turn = Math.floor(Number(before) / 15) * 15;
      field.focus();
      slider.value = String(steps / 4);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      const held = field.value === before;
      field.blur();
      return [held, field.value, (turn + 3.75).toFixed(2)];
    }, STEPS);
    expect(heldWhileFocused).toBe(true);
    expect(shown).toBe(expected);
  });

  it('passes axe with the new controls shown', async () => {
    await page.$eval('#camera-presets', (g) => g.scrollIntoView({ block: 'center' }));
    await screenshotPage(page, 'study-camera-desktop');
    await page.$eval('#setting-time', (s) => s.scrollIntoView({ block: 'center' }));
    await screenshotPage(page, 'study-controls-desktop');
    expect(await axeViolations(page)).toEqual([]);
    expect(app.problems).toEqual([]);
  });
});

describe('phone, 390 × 844', () => {
  it('takes a typed value by touch, keeps the toolbar in two rows, and passes axe', async () => {
    const onPhone = phone();
    const app = await session.open('animate=0&aa=0', {
      ...onPhone,
      beforeNavigation: async (p) => {
        await onPhone.beforeNavigation?.(p);
        await allowAxe(p);
      },
    });
    const { page } = app;
    await waitForStudyControls(page);
    const toggle = await boxOf(page, '#settings-toggle');
    await page.touchscreen.tap(toggle.x + toggle.width / 2, toggle.y + toggle.height / 2);
    await waitInPage(
      page,
      'the settings panel to open',
      () => !document.querySelector<HTMLElement>('#panel')!.hidden,
      [],
    );
    await page.$eval('#setting-light-azimuth-value', (f) => f.scrollIntoView({ block: 'center' }));
    const field = await boxOf(page, '#setting-light-azimuth-value');
    expect(field.height).toBeGreaterThanOrEqual(43.5);
    await page.touchscreen.tap(field.x + field.width / 2, field.y + field.height / 2);
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('setting-light-azimuth-value');
    await page.evaluate(() => (document.activeElement as HTMLInputElement).select());
    await page.keyboard.type('31.5');
    await page.keyboard.press('Enter');
    expect(vector((await appState(page)).light)[0]).toBe(31.5);
    const tops = await page.$$eval('.toolbar button:not([hidden]), .toolbar select', (list) =>
      list.map((el) => Math.round(el.getBoundingClientRect().top)),
    );
    expect(new Set(tops).size, 'the toolbar stays two rows').toBe(2);
    await page.$eval('#setting-time', (s) => s.scrollIntoView({ block: 'center' }));
    await screenshotPage(page, 'study-controls-phone');
    await page.$eval('#camera-presets', (g) => g.scrollIntoView({ block: 'center' }));
    await screenshotPage(page, 'study-camera-phone');
    const preset = await boxOf(page, '#view-top');
    expect(preset.height).toBeGreaterThanOrEqual(43.5);
    await page.touchscreen.tap(preset.x + preset.width / 2, preset.y + preset.height / 2);
    await afterTwoFrames(page);
    expect(vector((await appState(page)).eye)[1]).toBeGreaterThan(0);
    expect(await page.$eval('#view-top', (b) => b.getAttribute('aria-pressed'))).toBe('true');
    expect(await axeViolations(page)).toEqual([]);
    expect(app.problems).toEqual([]);
    await page.close();
  });
});
