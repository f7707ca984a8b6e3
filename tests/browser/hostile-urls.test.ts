// Fuzzes the URL parameters with generated hostile sets from a fixed seed (HOSTILE_SEED=n tries
// another): 1000 applied through torusApp.set() on one page, 40 opened as page URLs. After each,
// no page or console error, a state within the contract that follows its reading rules, a canvas
// of the requested size that is not blank once the torus is framed, and no text parsed as HTML.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { seededRandom, type Random } from '../support/random';
import { BrowserSession } from './support/browser-session';
import { expectedNames, nameMismatches, type TextEntry } from './support/expected-names';
import { PageWatch, applyInPage, pictureProblems } from './support/hostile-page';
import { hostileQuery, hostileSet, wireText, type HostileSet } from './support/hostile-params';
import { HOSTILE_MARKER } from './support/hostile-values';
import { guardMarkup } from './support/markup-guard';
import { stateViolations, type ReportedState } from './support/valid-state';

const SEED = Number(process.env.HOSTILE_SEED ?? 20_240_611);
const SET_COUNT = 1000;
const URL_COUNT = 40;
/** Reading pixels back costs more than the rest of a set; every 10th set is enough to catch a silent failure. */
const PIXEL_CHECK_EVERY = 10;
/** Failures shown in full; the rest are counted. */
const SHOWN_FAILURES = 10;
/** Node's HTTP server refuses request headers over 16 KiB (431), as real hosts refuse long URLs. */
const MAX_QUERY_LENGTH = 15_000;
/** Every 4th page URL carries a value of 10 000 characters or more. */
const LONG_URL_EVERY = 4;
/** What a set is put back to after it failed, so that the next set answers only for itself. */
const BASELINE = {
  R: '1',
  r: '0.4',
  eye: '0,0,0',
  target: '0,0,0',
  fov: '45',
  tilt: '28',
  spin: '20',
  light: '50,40',
  lightFrame: 'object',
  pattern: 'checkered',
  texture: '1',
  view: 'shaded',
  aa: '0',
  filter: 'nearest',
  size: '48x48',
  animate: '0',
  solver: 'robust',
  specular: '1',
  shininess: '40',
  shadows: '1',
  cut: '0',
  compare: '0',
  split: '0.5',
};

/** The named parameters on first load (headless Chromium does not prefer reduced motion; under automation the frame-time display starts off). */
const DEFAULT_NAMES: ReportedState = {
  view: 'shaded',
  pattern: 'checkered',
  filter: 'nearest',
  lightFrame: 'object',
  solver: 'robust',
  texture: '1',
  aa: '1',
  animate: '1',
  stats: '0',
  specular: '1',
  shadows: '1',
  cut: '0',
  compare: '0',
};

/**
 * The defaults a page URL's values fall back to: a non-empty query that names no spinAxis is an
 * older link, spun about the vertical (the contract's "Older links"); a bare one, or one that
 * names it, gets today's default.
 */
const urlDefaults = (entries: readonly TextEntry[]): ReportedState => ({
  ...DEFAULT_NAMES,
  spinAxis: entries.length === 0 || entries.some(([name]) => name === 'spinAxis') ? 'torus' : 'world',
});

const tally = { run: 0, passed: 0 };

/** A set as readable text: long strings shortened. */
function shown(value: unknown): string {
  return JSON.stringify(value, (_key, v: unknown) =>
    typeof v === 'string' && v.length > 80 ? `${v.slice(0, 40)}…(${v.length} chars)` : v,
  );
}

/** An object keeps the last value of a repeated name; a URL's first occurrence counts. */
function setEntries(set: HostileSet): TextEntry[] {
  if (set.shape !== 'object') return [];
  const last = new Map<string, string | null>();
  for (const [name, value] of set.entries) last.set(name, 'other' in value ? null : wireText(value));
  return [...last];
}

function firstOfEach(entries: readonly [string, string][]): TextEntry[] {
  return entries.filter(([name], k) => entries.findIndex(([n]) => n === name) === k);
}

/** Counts a set; true when it passed. */
function record(failures: string[], label: string, input: string, found: string[]): boolean {
  tally.run += 1;
  if (found.length === 0) tally.passed += 1;
  else failures.push(`seed ${SEED}, ${label}: ${input}\n    ${found.join('\n    ')}`);
  return found.length === 0;
}

function summary(failures: readonly string[], run: number): string {
  const more = failures.length > SHOWN_FAILURES ? `\n…and ${failures.length - SHOWN_FAILURES} more` : '';
  return `${failures.length} of ${run} sets failed:\n${failures.slice(0, SHOWN_FAILURES).join('\n')}${more}`;
}

/** A query that a static host accepts once the browser has percent-encoded it: drawn again while too long. */
function hostileUrlQuery(random: Random, long: boolean): string {
  for (;;) {
    const query = hostileQuery(random, { long });
    if (new URL(`http://host/?${query}`).search.length <= MAX_QUERY_LENGTH) return query;
  }
}

let session: BrowserSession;
beforeAll(async () => {
  session = await BrowserSession.start();
});
afterAll(async () => {
  console.log(`hostile URLs: ${tally.run} run, ${tally.passed} passed`);
  await session?.close();
});

describe('hostile URL parameters', () => {
  it(`keep the app valid through ${SET_COUNT} generated sets applied with torusApp.set()`, async () => {
    const app = await session.open('size=48x48&animate=0', { beforeNavigation: guardMarkup });
    const watch = new PageWatch(app);
    const random = seededRandom(SEED);
    const failures: string[] = [];
    const state = (): Promise<ReportedState> => app.page.evaluate(() => window.torusApp.state());
    let previous = await state();
    let run = 0;
    for (let index = 0; index < SET_COUNT; index++) {
      const set = hostileSet(random);
      const found: string[] = [];
      try {
        const outcome = await applyInPage(app.page, set);
        if (outcome.error) found.push(`set() or frame() failed: ${outcome.error}`);
        found.push(...stateViolations(outcome.state));
        found.push(...nameMismatches(outcome.state, expectedNames(previous, setEntries(set))));
        previous = outcome.state;
        if (index % PIXEL_CHECK_EVERY === 0) {
          const picture = await pictureProblems(app.page, outcome.state);
          found.push(...picture.problems);
          previous = picture.state;
        }
        found.push(...(await watch.news()));
      } catch (error) {
        found.push(`the page stopped answering: ${(error as Error).message}`);
      }
      run += 1;
      if (!record(failures, `set #${index} through set()`, shown(set), found)) {
        await app.page.evaluate((params) => window.torusApp.set(params), BASELINE).catch(() => undefined);
        previous = await state().catch(() => previous);
        await watch.news().catch(() => []);
      }
    }
    expect(failures.length, summary(failures, run)).toBe(0);
    expect(run).toBeGreaterThanOrEqual(1000);
    await app.page.close();
  });

  it(`keep the app valid when ${URL_COUNT} generated sets are opened as page URLs`, async () => {
    const random = seededRandom(SEED + 1);
    const failures: string[] = [];
    for (let index = 0; index < URL_COUNT; index++) {
      const query = hostileUrlQuery(random, index % LONG_URL_EVERY === 0);
      let page: Page | null = null;
      let status = 'no response';
      const found: string[] = [];
      try {
        const app = await session.open(query, {
          width: 160,
          height: 160,
          beforeNavigation: async (p) => {
            page = p;
            p.once('response', (response) => (status = `HTTP ${response.status()}`));
            await guardMarkup(p);
          },
        });
        const watch = new PageWatch(app);
        const outcome = await app.page.evaluate(() => ({
          state: window.torusApp.state(),
          entries: [...new URLSearchParams(window.location.search)],
        }));
        found.push(...stateViolations(outcome.state));
        const entries = firstOfEach(outcome.entries);
        found.push(...nameMismatches(outcome.state, expectedNames(urlDefaults(entries), entries)));
        if (index % PIXEL_CHECK_EVERY === 0) found.push(...(await pictureProblems(app.page, outcome.state)).problems);
        found.push(...(await watch.news()));
      } catch (error) {
        found.push(`the page did not open (${status}): ${(error as Error).message}`);
      }
      record(failures, `URL #${index}`, shown(`?${query}`), found);
      await (page as Page | null)?.close();
    }
    expect(failures.length, summary(failures, URL_COUNT)).toBe(0);
  });

  it('are checked by a recorder that sees text written as HTML, so the checks above can fail', async () => {
    const app = await session.open('size=48x48&animate=0', { beforeNavigation: guardMarkup });
    const watch = new PageWatch(app);
    expect(await watch.news()).toEqual([]);
    await app.page.evaluate((marker) => {
      const probe = document.createElement('p');
      probe.innerHTML = `<b class="${marker}">probe</b>`;
      document.body.append(probe);
    }, HOSTILE_MARKER);
    const news = await watch.news();
    expect(news.filter((n) => n.startsWith('text parsed as HTML: innerHTML'))).toHaveLength(1);
    expect(news.filter((n) => n.startsWith('marker in the DOM'))).toHaveLength(1);
    await app.page.close();
  });
});
