// The work a browser test file does, held to its budget: the largest drawing buffer it opened or
// read back must fit the file's "largest canvas" in docs/testing.md (SwiftShader draws every pixel
// on the CPU, so canvas size is what a browser test costs). Checked when the file's session closes;
// a file without a row there fails too. Outside vitest (the benchmark) nothing is checked.

import { relative } from 'node:path';
import { ROOT, readBudget } from '../../support/test-budget';

let largest = { width: 0, height: 0 };

/** Notes a drawing buffer the test used. */
export function recordCanvas(width: number, height: number): void {
  if (width * height > largest.width * largest.height) largest = { width, height };
}

/** Throws when this file used a larger canvas than its budget allows. */
export async function checkCanvasBudget(): Promise<void> {
  const used = largest;
  largest = { width: 0, height: 0 };
  if (!process.env.VITEST || used.width === 0) return;
  const { expect } = await import('vitest');
  const path = expect.getState().testPath;
  if (!path) return;
  const file = relative(ROOT, path);
  const budget = readBudget().files.get(file);
  if (!budget) throw new Error(`${file} has no row in the budget table of docs/testing.md: give it one.`);
  const { width, height } = budget.canvas;
  if (used.width * used.height > width * height) {
    throw new Error(
      `${file} drew a ${used.width}×${used.height} canvas, more pixels than the ${width}×${height} its budget ` +
        'in docs/testing.md allows: make the test smaller, or raise its budget there and say why.',
    );
  }
}
