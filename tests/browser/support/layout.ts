// Page-layout helpers for the browser tests: the desktop and phone viewports, element boxes, what
// covers a point, where the torus is on screen (from the mask view), and screenshots of the whole
// page for tests/output. Layouts are tested at their CSS sizes with a device pixel ratio of 1/4:
// the layout is the same, and the drawing buffer has a sixteenth of the pixels to draw.

import { PNG } from 'pngjs';
import type { Page } from 'puppeteer-core';
import type { OpenOptions } from './browser-session';
import { saveScreenshot } from './golden';
import { readCanvas } from './images';

/** The device pixel ratio of the layout tests: a 1280 × 800 page draws a 236 × 188 picture. */
export const LAYOUT_DPR = 0.25;

export const DESKTOP: OpenOptions = { width: 1280, height: 800, deviceScaleFactor: LAYOUT_DPR };

/** A 390 × 844 phone (or 844 × 390 turned), touch and a mobile viewport. */
export function phone(landscape = false): OpenOptions {
  const [width, height] = landscape ? [844, 390] : [390, 844];
  return {
    width,
    height,
    beforeNavigation: (page) => phoneViewport(page, landscape),
  };
}

export const phoneViewport = (page: Page, landscape = false): Promise<void> =>
  page.setViewport({
    width: landscape ? 844 : 390,
    height: landscape ? 390 : 844,
    deviceScaleFactor: LAYOUT_DPR,
    isMobile: true,
    hasTouch: true,
    isLandscape: landscape,
  });

export interface Box {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

export const intersects = (a: Box, b: Box): boolean =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

export function boxOf(page: Page, selector: string): Promise<Box> {
  return page.$eval(selector, (el) => {
    const r = el.getBoundingClientRect();
    return { x: r.x, y: r.y, width: r.width, height: r.height };
  });
}

/** Boxes of every visible control (buttons, menus, inputs, the progress bar), by id or tag. */
export function controlBoxes(page: Page): Promise<Record<string, Box>> {
  return page.evaluate(() => {
    const boxes: Record<string, { x: number; y: number; width: number; height: number }> = {};
    const list = document.querySelectorAll<HTMLElement>('button, select, input:not([type=file]), progress, #view');
    list.forEach((el, k) => {
      const r = el.getBoundingClientRect();
      if (r.width > 0) boxes[el.id || `${el.tagName}-${k}`] = { x: r.x, y: r.y, width: r.width, height: r.height };
    });
    return boxes;
  });
}

/** Whether the element is what a pointer at its centre would reach (in view, nothing over it). */
export function reachable(page: Page, selector: string): Promise<boolean> {
  return page.$eval(selector, (el) => {
    const r = el.getBoundingClientRect();
    const x = r.x + r.width / 2;
    const y = r.y + r.height / 2;
    if (r.width === 0 || x < 0 || y < 0 || x > window.innerWidth || y > window.innerHeight) return false;
    const hit = document.elementFromPoint(x, y);
    return hit === el || (hit !== null && el.contains(hit));
  });
}

/** The torus's box on screen, in CSS pixels, from the mask view (the view is put back after). */
export async function torusBox(page: Page): Promise<Box> {
  const state = await page.evaluate(() => window.torusApp.state());
  await page.evaluate(() => window.torusApp.set({ view: 'mask', aa: '0' }));
  const image = await readCanvas(page);
  await page.evaluate((s) => window.torusApp.set({ view: s.view!, aa: s.aa! }), state);
  let [minI, minJ, maxI, maxJ] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let j = 0; j < image.height; j++) {
    for (let i = 0; i < image.width; i++) {
      if (image.data[(j * image.width + i) * 4]! < 128) continue;
      [minI, minJ, maxI, maxJ] = [Math.min(minI, i), Math.min(minJ, j), Math.max(maxI, i), Math.max(maxJ, j)];
    }
  }
  if (!Number.isFinite(minI)) throw new Error('the torus is not in the picture');
  const canvas = await boxOf(page, '#view');
  const sx = canvas.width / image.width;
  const sy = canvas.height / image.height;
  return {
    x: canvas.x + minI * sx,
    y: canvas.y + minJ * sy,
    width: (maxI - minI + 1) * sx,
    height: (maxJ - minJ + 1) * sy,
  };
}

/** A screenshot of the whole page into tests/output/screenshots/<name>.png, at 1 CSS pixel a pixel. */
export async function screenshotPage(page: Page, name: string): Promise<void> {
  const [width, height, dpr] = await page.evaluate(() => [innerWidth, innerHeight, devicePixelRatio]);
  const clip = { x: 0, y: 0, width: width!, height: height!, scale: 1 / dpr! };
  const png = PNG.sync.read(Buffer.from(await page.screenshot({ clip })));
  saveScreenshot(name, { width: png.width, height: png.height, data: new Uint8Array(png.data) });
}
