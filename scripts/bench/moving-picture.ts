// The moving picture, as a user sees it: frames the animation loop puts on the screen per second
// once its quality has settled (no copy armed), and how close those frames are to the still
// picture: PSNR over the RGB bytes of the whole canvas of 10 loop frames (debug.loopFrame())
// against the full-quality picture of each frame's own state, the median. Beside each, in the
// same page: the rate of a trivial pass (clearing alone) and of the peer at the same size.

import type { Page } from 'puppeteer-core';
import type { AppBrowser } from '../../tools/browser/app-browser';

export interface MovingCase {
  readonly name: string;
  readonly query: string;
  readonly viewport: {
    width: number;
    height: number;
    deviceScaleFactor: number;
    isMobile?: boolean;
    hasTouch?: boolean;
  };
  /** Drag the picture in a 60 px circle, one pointer event every 16 ms, while measuring. */
  readonly drag?: boolean;
}

export interface MovingResult {
  readonly name: string;
  readonly canvas: readonly [number, number];
  readonly fps: number;
  readonly quality: { scale: number; antialias: boolean };
  readonly psnrMedian: number;
  readonly psnrWorst: number;
  readonly trivialFps: number;
  readonly peerFps: number;
}

const desktop = { width: 1280, height: 800 };
const phone = { width: 390, height: 844, deviceScaleFactor: 3, isMobile: true, hasTouch: true };

export const MOVING_CASES: readonly MovingCase[] = [
  {
    name: 'animation (default: spin about its own axis), ratio 1',
    query: 'spinAxis=torus',
    viewport: { ...desktop, deviceScaleFactor: 1 },
  },
  {
    name: 'animation, spinAxis=world, ratio 1',
    query: 'spinAxis=world',
    viewport: { ...desktop, deviceScaleFactor: 1 },
  },
  {
    name: 'drag while it spins, ratio 1',
    query: 'spinAxis=torus',
    viewport: { ...desktop, deviceScaleFactor: 1 },
    drag: true,
  },
  { name: 'animation (default), ratio 2', query: 'spinAxis=torus', viewport: { ...desktop, deviceScaleFactor: 2 } },
  { name: 'animation (default), 390×844 phone, ratio 3', query: 'spinAxis=torus', viewport: phone },
];

/** The pointer circling 60 px about the picture's centre, one move every 16 ms, until stopped. */
function startDrag(page: Page, centre: readonly [number, number]): () => Promise<void> {
  let going = true;
  const run = (async () => {
    const [cx, cy] = centre;
    await page.mouse.move(cx + 60, cy);
    await page.mouse.down();
    for (let k = 0; going; k++) {
      const angle = (k * 16 * 2 * Math.PI) / 2000;
      const next = new Promise((done) => setTimeout(done, 16));
      await page.mouse.move(cx + 60 * Math.cos(angle), cy + 60 * Math.sin(angle));
      await next;
    }
    await page.mouse.up();
  })();
  return async () => {
    going = false;
    await run;
  };
}

/** In the page: waits until the loop's quality has held for 8 frames (at most 20 s), then counts frames for `seconds`. */
const countFrames = (seconds: number) => `(async () => {
  const t = window.torusApp;
  const frame = () => new Promise((done) => requestAnimationFrame(done));
  const settling = performance.now();
  let last = JSON.stringify(t.debug.loopQuality());
  let since = t.debug.frameCount();
  while (performance.now() - settling < 20000) {
    await frame();
    const now = JSON.stringify(t.debug.loopQuality());
    if (now !== last) { last = now; since = t.debug.frameCount(); }
    else if (t.debug.frameCount() - since >= 8) break;
  }
  const start = t.debug.frameCount();
  const started = performance.now();
  await new Promise((done) => setTimeout(done, ${seconds * 1000}));
  const fps = (t.debug.frameCount() - start) / ((performance.now() - started) / 1000);
  window.benchMoving = [];
  for (let k = 0; k < 10; k++) window.benchMoving.push(await t.debug.loopFrame());
  return { fps, quality: t.debug.loopQuality() };
})()`;

/** In the page, paused: PSNR of each kept loop frame against its state's still picture; then the floor's and peer's rates. */
const compareAndFloor = (seconds: number) => `(async () => {
  const t = window.torusApp;
  await t.set({ animate: '0' });
  const psnr = [];
  for (const moving of window.benchMoving) {
    await t.set({ ...moving.state, animate: '0' });
    const still = await t.pixels();
    let squares = 0;
    for (let i = 0; i < still.data.length; i += 4)
      for (let c = 0; c < 3; c++) { const d = still.data[i + c] - moving.data[i + c]; squares += d * d; }
    psnr.push(squares === 0 ? Infinity : 10 * Math.log10((255 * 255 * 3 * still.width * still.height) / squares));
  }
  psnr.sort((a, b) => a - b);
  const rate = async (draw) => {
    const frame = () => new Promise((done) => requestAnimationFrame(done));
    let n = 0;
    const started = performance.now();
    while (performance.now() - started < ${seconds * 1000}) { await frame(); await draw(); n++; }
    return n / ((performance.now() - started) / 1000);
  };
  const trivialFps = await rate(() => t.debug.trivialFrame());
  const peerFps = await rate(() => t.debug.peerFrame());
  const canvas = [window.benchMoving[0].width, window.benchMoving[0].height];
  window.benchMoving = null;
  return { psnrMedian: psnr[Math.floor(psnr.length / 2)], psnrWorst: psnr[0], trivialFps, peerFps, canvas };
})()`;

export async function measureMoving(session: AppBrowser, c: MovingCase, seconds: number): Promise<MovingResult> {
  const app = await session.open(`${c.query}&stats=1`, c.viewport);
  let stop: (() => Promise<void>) | null = null;
  if (c.drag) {
    const box = await app.page.$eval('#view', (canvas) => {
      const r = canvas.getBoundingClientRect();
      return [r.x + r.width / 2, r.y + r.height / 2] as const;
    });
    stop = startDrag(app.page, box);
  }
  try {
    const loop = (await app.page.evaluate(countFrames(seconds))) as Pick<MovingResult, 'fps' | 'quality'>;
    await stop?.();
    stop = null;
    const rest = (await app.page.evaluate(compareAndFloor(Math.min(seconds, 3)))) as Omit<
      MovingResult,
      'name' | 'fps' | 'quality'
    >;
    if (app.problems.length > 0) throw new Error(app.problems.join('\n'));
    return { name: c.name, ...loop, ...rest };
  } finally {
    await stop?.();
    await app.page.close();
  }
}
