// Waiting for the event a test means, never for a fixed time: a wait polls its condition (in the
// page, once per animation frame, or on the Node side between animation frames) up to a generous
// timeout and then fails naming what it waited for. Every wait's time is recorded and printed when
// the file's browser session closes (and appended to tests/output/waits.jsonl), so that a run on a
// slow machine shows how close the slowest wait came to its timeout.

import { appendFileSync, mkdirSync } from 'node:fs';
import { relative, resolve } from 'node:path';
import type { EvaluateFunc, Page } from 'puppeteer-core';
import { OUTPUT_DIR, ROOT_DIR } from './golden';

/**
 * Long enough for a busy 2-core machine many times over (the slowest default wait seen here took
 * about 13 s); reaching it means the event never came.
 */
export const WAIT_TIMEOUT_MS = 120_000;

export interface WaitRecord {
  readonly what: string;
  readonly ms: number;
  readonly timeoutMs: number;
}

export const WAITS_LOG = resolve(OUTPUT_DIR, 'waits.jsonl');
const records: WaitRecord[] = [];

async function timed<T>(what: string, timeoutMs: number, run: () => Promise<T>): Promise<T> {
  const started = Date.now();
  const value = await run();
  records.push({ what, ms: Date.now() - started, timeoutMs });
  return value;
}

const timedOut = (what: string, timeoutMs: number, detail = ''): Error =>
  new Error(`Timed out after ${timeoutMs / 1000} s waiting for ${what}${detail ? ` (${detail})` : ''}.`);

/** Waits until `predicate(...args)`, run in the page once per animation frame, is truthy. */
export function waitInPage<Params extends unknown[]>(
  page: Page,
  what: string,
  predicate: EvaluateFunc<Params>,
  args: Params,
  timeoutMs = WAIT_TIMEOUT_MS,
): Promise<void> {
  return timed(what, timeoutMs, async () => {
    try {
      await page.waitForFunction(predicate, { timeout: timeoutMs, polling: 'raf' }, ...args);
    } catch (error) {
      if ((error as Error).name === 'TimeoutError') throw timedOut(what, timeoutMs);
      throw error;
    }
  });
}

/** Waits until the app has submitted `count` more frames than `since` (torusApp.debug.frameCount()). */
export function waitForFrames(page: Page, since: number, count: number, timeoutMs = WAIT_TIMEOUT_MS): Promise<void> {
  return waitInPage(
    page,
    `${count} more frames after frame ${since}`,
    (from: number, more: number) => window.torusApp.debug.frameCount() >= from + more,
    [since, count],
    timeoutMs,
  );
}

/** Waits until the app has nothing to draw: no frame scheduled, no GPU task queued. */
export function waitForIdle(page: Page, timeoutMs = WAIT_TIMEOUT_MS): Promise<void> {
  return waitInPage(page, 'the app to go idle', () => window.torusApp.debug.idle(), [], timeoutMs);
}

/** Resolves after the page's next animation frame: the pause between two Node-side checks. */
export const nextFrame = (page: Page): Promise<unknown> =>
  page.evaluate(() => new Promise((done) => requestAnimationFrame(done)));

/**
 * Checks `check` on the Node side, one animation frame apart, until it holds; `describe` says what
 * was last seen when it never does.
 */
export function pollUntil(
  page: Page,
  what: string,
  check: () => Promise<boolean>,
  describe: () => string = () => '',
  timeoutMs = WAIT_TIMEOUT_MS,
): Promise<void> {
  return timed(what, timeoutMs, async () => {
    const deadline = Date.now() + timeoutMs;
    while (!(await check())) {
      if (Date.now() > deadline) throw timedOut(what, timeoutMs, describe());
      await nextFrame(page);
    }
  });
}

/** Waits for `event` (a promise of it) to happen; the deadline only turns a lost event into an error. */
export function waitForEvent<T>(what: string, event: Promise<T>, timeoutMs = WAIT_TIMEOUT_MS): Promise<T> {
  return timed(what, timeoutMs, async () => {
    let deadline: ReturnType<typeof setTimeout> | undefined;
    const lost = new Promise<never>((_, reject) => {
      deadline = setTimeout(() => reject(timedOut(what, timeoutMs)), timeoutMs);
    });
    try {
      return await Promise.race([event, lost]);
    } finally {
      clearTimeout(deadline);
    }
  });
}

/**
 * Prints this test file's waits (the slowest first) and appends them to tests/output/waits.jsonl.
 * Vitest is imported only here, so that scripts outside it (the benchmark) can use the session.
 */
export async function reportWaits(): Promise<void> {
  if (records.length === 0 || !process.env.VITEST) return;
  const { expect } = await import('vitest');
  const path = expect.getState().testPath;
  const file = path ? relative(ROOT_DIR, path) : 'unknown';
  const slowest = [...records].sort((a, b) => b.ms / b.timeoutMs - a.ms / a.timeoutMs).slice(0, 3);
  const shown = slowest.map((w) => `${w.what}: ${(w.ms / 1000).toFixed(2)} s of ${w.timeoutMs / 1000} s`);
  console.log(`waits: ${records.length} in ${file}; slowest ${shown.join('; ')}`);
  mkdirSync(OUTPUT_DIR, { recursive: true });
  appendFileSync(WAITS_LOG, records.map((w) => `${JSON.stringify({ file, ...w })}\n`).join(''));
  records.length = 0;
}
