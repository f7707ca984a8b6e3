// The camera with real input on the desktop (mouse, 1280 × 800) and phone (touch, 390 × 844)
// layouts: dragging orbits, right-, Shift- and two-finger drags pan, the wheel and a pinch zoom
// between a near limit outside the torus and a far limit where it still covers 1 % of the
// picture, double-click resets; glide goes on after a drag unless reduced motion is asked for.

import type { CDPSession, Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { orbitPose } from '../../src/scene/orbit';
import { length, sub, type Vec3 } from '../../src/math/vec3';
import { appState, afterTwoFrames, BrowserSession, type AppPage } from './support/browser-session';
import { pollUntil, waitInPage } from './support/waits';
import { saveScreenshot } from './support/golden';
import { readCanvas } from './support/images';
import { DESKTOP, phone } from './support/layout';

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => session?.close());

const vec = (text: string | undefined): Vec3 => (text ?? '').split(',').map(Number) as unknown as Vec3;
const eyeOf = async (page: Page): Promise<Vec3> => vec((await appState(page)).eye);
const targetOf = async (page: Page): Promise<Vec3> => vec((await appState(page)).target);

async function canvasCentre(page: Page): Promise<{ x: number; y: number }> {
  const box = (await (await page.$('#view'))!.boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

type Touch = { x: number; y: number };
/** Sends one touch event with these fingers (none: the touch ends). */
const touch = (client: CDPSession, type: 'touchStart' | 'touchMove' | 'touchEnd', points: Touch[]) =>
  client.send('Input.dispatchTouchEvent', {
    type,
    touchPoints: points.map((p, id) => ({ ...p, id: id + 1 })),
  });

/**
 * A quick drag to the right by real mouse events, sent without waiting between them so that the
 * release follows the last move as closely as a flick's does.
 */
async function flick(page: Page, steps = 6): Promise<void> {
  const { x, y } = await canvasCentre(page);
  const client = await page.createCDPSession();
  const send = (type: 'mousePressed' | 'mouseMoved' | 'mouseReleased', dx: number) =>
    client.send('Input.dispatchMouseEvent', {
      type,
      x: x + dx,
      y,
      button: 'left',
      buttons: type === 'mouseReleased' ? 0 : 1,
      clickCount: 1,
    });
  await send('mouseMoved', 0);
  await Promise.all([
    send('mousePressed', 0),
    ...Array.from({ length: steps }, (_, k) => send('mouseMoved', 30 * (k + 1))),
    send('mouseReleased', 30 * steps),
  ]);
  await client.detach();
}

/** Share of the picture the torus covers, in the mask view without anti-aliasing. */
async function coverage(page: Page, name: string): Promise<number> {
  const state = await appState(page);
  await page.evaluate(() => window.torusApp.set({ view: 'mask', aa: '0' }));
  const image = await readCanvas(page);
  saveScreenshot(name, image);
  await page.evaluate((s) => window.torusApp.set({ view: s.view!, aa: s.aa! }), state);
  let hits = 0;
  for (let i = 0; i < image.data.length; i += 4) if (image.data[i]! > 127) hits++;
  return hits / (image.width * image.height);
}

describe('camera with the mouse, 1280 × 800', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await session.open('animate=0&aa=0', DESKTOP);
  });

  it('orbits when the torus is dragged', async () => {
    const before = orbitPose(await eyeOf(app.page), [0, 0, 0]);
    const picture = await readCanvas(app.page);
    const { x, y } = await canvasCentre(app.page);
    await app.page.mouse.move(x, y);
    await app.page.mouse.down();
    for (let k = 1; k <= 10; k++) await app.page.mouse.move(x - 10 * k, y + 4 * k);
    await app.page.mouse.up();
    const after = orbitPose(await eyeOf(app.page), [0, 0, 0]);
    expect(after.azimuth - before.azimuth).toBeCloseTo(100 * 0.4, 0);
    expect(after.elevation - before.elevation).toBeCloseTo(40 * 0.4, 0);
    expect(after.distance).toBeCloseTo(before.distance, 6);
    const moved = await readCanvas(app.page);
    expect(Buffer.compare(Buffer.from(picture.data), Buffer.from(moved.data))).not.toBe(0);
  });

  it('zooms with the wheel, by e^(0.0015 · deltaY)', async () => {
    // The page sees the wheel's deltaY in CSS pixels, which an emulated pixel ratio scales.
    await app.page.evaluate(() => {
      const seen: number[] = [];
      (window as unknown as { wheelDeltas: number[] }).wheelDeltas = seen;
      document.querySelector('#view')!.addEventListener('wheel', (event) => seen.push((event as WheelEvent).deltaY));
    });
    const deltas = () =>
      app.page.evaluate(() => (window as unknown as { wheelDeltas: number[] }).wheelDeltas.splice(0));
    const before = orbitPose(await eyeOf(app.page), [0, 0, 0]).distance;
    const { x, y } = await canvasCentre(app.page);
    await app.page.mouse.move(x, y);
    await app.page.mouse.wheel({ deltaY: 100 });
    await afterTwoFrames(app.page);
    const out = orbitPose(await eyeOf(app.page), [0, 0, 0]).distance;
    const [first] = await deltas();
    expect(first).toBeGreaterThan(0);
    expect(out / before).toBeCloseTo(Math.exp(first! * 0.0015), 6);
    await app.page.mouse.wheel({ deltaY: -200 });
    await afterTwoFrames(app.page);
    const [second] = await deltas();
    expect(orbitPose(await eyeOf(app.page), [0, 0, 0]).distance / out).toBeCloseTo(Math.exp(second! * 0.0015), 6);
  });

  it('pans with a right-drag and a Shift-drag, eye and target together', async () => {
    const { x, y } = await canvasCentre(app.page);
    for (const how of ['right', 'shift'] as const) {
      const [eye, target] = [await eyeOf(app.page), await targetOf(app.page)];
      if (how === 'shift') await app.page.keyboard.down('Shift');
      await app.page.mouse.move(x, y);
      await app.page.mouse.down({ button: how === 'right' ? 'right' : 'left' });
      for (let k = 1; k <= 5; k++) await app.page.mouse.move(x + 8 * k, y);
      await app.page.mouse.up({ button: how === 'right' ? 'right' : 'left' });
      if (how === 'shift') await app.page.keyboard.up('Shift');
      const [eye2, target2] = [await eyeOf(app.page), await targetOf(app.page)];
      expect(length(sub(target2, target)), how).toBeGreaterThan(0.05);
      expect(length(sub(sub(eye2, target2), sub(eye, target))), how).toBeLessThan(1e-9);
    }
    await app.page.evaluate(() => window.torusApp.set({ target: '0,0,0', eye: '0,2,4' }));
  });

  it('stops zooming out where the torus still covers 1 % of the picture (60 wheel notches)', async () => {
    const { x, y } = await canvasCentre(app.page);
    await app.page.mouse.move(x, y);
    for (let k = 0; k < 60; k++) await app.page.mouse.wheel({ deltaY: 100 });
    const distance = length(await eyeOf(app.page));
    const share = await coverage(app.page, 'camera-zoomed-out-desktop');
    console.log(`zoomed out: distance ${distance.toFixed(2)}, torus covers ${(100 * share).toFixed(2)} %`);
    expect(distance).toBeLessThan(30);
    expect(share).toBeGreaterThanOrEqual(0.01);
  });

  it('stops zooming in outside the torus (20 wheel notches)', async () => {
    const { x, y } = await canvasCentre(app.page);
    await app.page.mouse.move(x, y);
    for (let k = 0; k < 20; k++) await app.page.mouse.wheel({ deltaY: -100 });
    expect(length(await eyeOf(app.page))).toBeCloseTo(1.05 * 1.4, 6);
  });

  it('resets the view on double-click, after which the camera is fitted again', async () => {
    const { x, y } = await canvasCentre(app.page);
    await app.page.mouse.click(x, y, { count: 2 });
    await afterTwoFrames(app.page);
    await waitInPage(
      app.page,
      'the address to lose its eye',
      () => !new URLSearchParams(location.search).has('eye'),
      [],
    );
    const fitted = orbitPose(await eyeOf(app.page), [0, 0, 0]);
    expect(fitted.azimuth).toBeCloseTo(0, 6);
    expect(fitted.elevation).toBeCloseTo((Math.atan2(0.55, 1) * 180) / Math.PI, 6);
  });

  it('glides on after a quick drag when Glide is on, and stops at the next press', async () => {
    await app.page.click('#camera-glide');
    await flick(app.page);
    const released = (await appState(app.page)).eye;
    await waitInPage(
      app.page,
      'the glide to move the camera after the release',
      (eye) => window.torusApp.state().eye !== eye,
      [released],
    );
    const { x, y } = await canvasCentre(app.page);
    await app.page.mouse.move(x, y);
    await app.page.mouse.down();
    await app.page.mouse.up();
    const stopped = (await appState(app.page)).eye;
    await afterTwoFrames(app.page);
    await afterTwoFrames(app.page);
    expect((await appState(app.page)).eye).toBe(stopped);
    await app.page.click('#camera-glide');
  });

  it('carries the camera at most 45° on after a 240 px flick released moving', async () => {
    await app.page.click('#camera-glide');
    const azimuth = (eye: Vec3, target: Vec3) => (Math.atan2(eye[0] - target[0], eye[2] - target[2]) * 180) / Math.PI;
    const target = await targetOf(app.page);
    const started = Date.now();
    await flick(app.page, 8);
    const flickMs = Date.now() - started;
    // The turn after the release, summed frame by frame until the glide stops.
    let [carried, previous, still] = [0, azimuth(await eyeOf(app.page), target), 0];
    await pollUntil(app.page, 'the glide to stop', async () => {
      const now = azimuth(await eyeOf(app.page), target);
      const step = ((now - previous + 540) % 360) - 180;
      [carried, previous, still] = [carried + step, now, step === 0 ? still + 1 : 0];
      return still >= 3;
    });
    console.log(`a 240 px flick sent in ${flickMs} ms carried the camera ${Math.abs(carried).toFixed(1)}° on`);
    expect(Math.abs(carried)).toBeGreaterThan(5);
    expect(Math.abs(carried)).toBeLessThanOrEqual(45);
    await app.page.click('#camera-glide');
  });
});

describe('camera under prefers-reduced-motion', () => {
  it('stops at once when the drag ends, even with Glide on, and says so', async () => {
    const app = await session.open('animate=0&aa=0&size=160x120', {
      width: 1280,
      height: 800,
      beforeNavigation: (page) => page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]),
    });
    await app.page.click('#camera-glide');
    expect(await app.page.$eval('#camera-glide-note', (n) => (n as HTMLElement).hidden)).toBe(false);
    await flick(app.page);
    const released = (await appState(app.page)).eye;
    for (let k = 0; k < 5; k++) await afterTwoFrames(app.page);
    expect((await appState(app.page)).eye).toBe(released);
    await app.page.close();
  });
});

describe('camera by touch, 390 × 844', () => {
  let app: AppPage;
  let client: CDPSession;
  beforeAll(async () => {
    app = await session.open('animate=0&aa=0', phone());
    client = await app.page.createCDPSession();
  });

  it('orbits with a one-finger swipe, and the page does not scroll under it', async () => {
    const before = orbitPose(await eyeOf(app.page), [0, 0, 0]);
    const { x, y } = await canvasCentre(app.page);
    await touch(client, 'touchStart', [{ x, y }]);
    for (let k = 1; k <= 8; k++) await touch(client, 'touchMove', [{ x: x + 10 * k, y: y - 12 * k }]);
    await touch(client, 'touchEnd', []);
    const after = orbitPose(await eyeOf(app.page), [0, 0, 0]);
    expect(after.azimuth - before.azimuth).toBeCloseTo(-80 * 0.4, 0);
    expect(after.elevation - before.elevation).toBeCloseTo(-96 * 0.4, 0);
    const scroll = await app.page.evaluate(() => [window.scrollY, document.scrollingElement?.scrollTop ?? 0]);
    expect(scroll).toEqual([0, 0]);
  });

  it('zooms with a pinch and pans with a two-finger drag', async () => {
    const before = length(sub(await eyeOf(app.page), await targetOf(app.page)));
    const { x, y } = await canvasCentre(app.page);
    const pair = (spread: number, dy = 0) => [
      { x: x - spread, y: y + dy },
      { x: x + spread, y: y + dy },
    ];
    await touch(client, 'touchStart', pair(60));
    for (let spread = 70; spread <= 120; spread += 10) await touch(client, 'touchMove', pair(spread));
    await touch(client, 'touchEnd', []);
    const pinched = length(sub(await eyeOf(app.page), await targetOf(app.page)));
    expect(pinched / before).toBeCloseTo(60 / 120, 2);
    const target = await targetOf(app.page);
    await touch(client, 'touchStart', pair(80));
    for (let dy = 10; dy <= 60; dy += 10) await touch(client, 'touchMove', pair(80, dy));
    await touch(client, 'touchEnd', []);
    expect(length(sub(await targetOf(app.page), target))).toBeGreaterThan(0.05);
  });

  it('stops a pinch out where the torus still covers 1 % of the picture', async () => {
    await app.page.evaluate(() => window.torusApp.set({ target: '0,0,0' }));
    const { x, y } = await canvasCentre(app.page);
    const pair = (spread: number) => [
      { x: x - spread, y },
      { x: x + spread, y },
    ];
    for (let round = 0; round < 4; round++) {
      await touch(client, 'touchStart', pair(150));
      for (let spread = 140; spread >= 20; spread -= 20) await touch(client, 'touchMove', pair(spread));
      await touch(client, 'touchEnd', []);
    }
    const share = await coverage(app.page, 'camera-zoomed-out-phone');
    console.log(`pinched out on the phone: torus covers ${(100 * share).toFixed(2)} %`);
    expect(share).toBeGreaterThanOrEqual(0.01);
  });
});
