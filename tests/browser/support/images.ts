// RGBA8 images for the browser tests: reading the canvas through torusApp.pixels(), PNG files,
// the not-blank check (headless WebGPU failures are silent black) and per-pixel comparison.

import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { PNG } from 'pngjs';
import type { Page } from 'puppeteer-core';
import { recordCanvas } from './canvas-budget';

export interface Image {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
}

/** The canvas texture as read back by the app (top row first, RGBA). */
export async function readCanvas(page: Page): Promise<Image> {
  const { width, height, base64 } = await page.evaluate(async () => {
    const pixels = await window.torusApp.pixels();
    let binary = '';
    for (let i = 0; i < pixels.data.length; i += 0x8000) {
      binary += String.fromCharCode(...pixels.data.subarray(i, i + 0x8000));
    }
    return { width: pixels.width, height: pixels.height, base64: btoa(binary) };
  });
  recordCanvas(width, height);
  return { width, height, data: new Uint8Array(Buffer.from(base64, 'base64')) };
}

export function readPng(path: string): Image {
  const png = PNG.sync.read(readFileSync(path));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

export function writePng(path: string, image: Image): void {
  mkdirSync(dirname(path), { recursive: true });
  const png = new PNG({ width: image.width, height: image.height });
  png.data = Buffer.from(image.data);
  writeFileSync(path, PNG.sync.write(png));
}

export function pixelAt(image: Image, x: number, y: number): [number, number, number, number] {
  const i = (y * image.width + x) * 4;
  const d = image.data;
  return [d[i] ?? 0, d[i + 1] ?? 0, d[i + 2] ?? 0, d[i + 3] ?? 0];
}

/** Number of distinct RGB colours: a black or single-colour canvas has 1. */
export function distinctColours(image: Image): number {
  const seen = new Set<number>();
  for (let i = 0; i < image.data.length; i += 4) {
    seen.add(((image.data[i] ?? 0) << 16) | ((image.data[i + 1] ?? 0) << 8) | (image.data[i + 2] ?? 0));
  }
  return seen.size;
}

/** Throws unless the picture has structure: more than `minColours` colours and not all black. */
export function assertNotBlank(image: Image, minColours = 2): void {
  let lit = 0;
  for (let i = 0; i < image.data.length; i += 4) {
    if ((image.data[i] ?? 0) + (image.data[i + 1] ?? 0) + (image.data[i + 2] ?? 0) > 0) lit++;
  }
  const colours = distinctColours(image);
  if (lit === 0 || colours < minColours) {
    throw new Error(
      `The canvas is blank (${colours} colour(s), ${lit} non-black pixels): WebGPU probably failed silently.`,
    );
  }
}

export interface Comparison {
  /** Pixels with a channel more than `tolerance` apart. */
  readonly differing: number;
  readonly maxDelta: number;
  /** Red where pixels differ, a dim copy of the expected picture elsewhere. */
  readonly diff: Image;
}

export function compareImages(actual: Image, expected: Image, tolerance: number): Comparison {
  if (actual.width !== expected.width || actual.height !== expected.height) {
    throw new Error(
      `Size ${actual.width}×${actual.height} differs from the expected ${expected.width}×${expected.height}`,
    );
  }
  const diff = new Uint8Array(actual.data.length);
  let differing = 0;
  let maxDelta = 0;
  for (let i = 0; i < actual.data.length; i += 4) {
    let delta = 0;
    for (let k = 0; k < 3; k++)
      delta = Math.max(delta, Math.abs((actual.data[i + k] ?? 0) - (expected.data[i + k] ?? 0)));
    maxDelta = Math.max(maxDelta, delta);
    const off = delta > tolerance;
    if (off) differing++;
    const grey = ((expected.data[i] ?? 0) + (expected.data[i + 1] ?? 0) + (expected.data[i + 2] ?? 0)) / 12;
    diff.set(off ? [255, 0, 0, 255] : [grey, grey, grey, 255], i);
  }
  return { differing, maxDelta, diff: { width: actual.width, height: actual.height, data: diff } };
}
