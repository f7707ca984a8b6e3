// Fuzzes the URL parameters in the page with generated hostile sets from a fixed seed
// (HOSTILE_SEED=n tries another): 100 applied through torusApp.set() on one page, chosen for what
// needs a page (Symbol and BigInt values, markup, huge sizes, the notices), and 40 opened as page
// URLs. After each, no page or console error, a state within the contract that follows its
// reading rules, a canvas of the requested size that is not blank once the torus is framed, and
// no text parsed as HTML. Thousands more go through the parser and the state rules alone, in
// tests/unit/scene/hostile-params.test.ts.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { seededRandom, type Random } from '../support/random';
import { BrowserSession } from './support/browser-session';
import { expectedNames, nameMismatches } from './support/expected-names';
import { PageWatch, applyInPage, pictureProblems } from './support/hostile-page';
import {
  BASELINE,
  FailureLog,
  HOSTILE_SEED,
  MAX_QUERY_LENGTH,
  firstOfEach,
  setEntries,
  shown,
  urlDefaults,
} from './support/hostile-cases';
import { hostileQuery, hostileSet, wireText, type HostileSet } from './support/hostile-params';
import { HOSTILE_MARKER } from './support/hostile-values';
import { guardMarkup } from './support/markup-guard';
import { stateViolations, type ReportedState } from './support/valid-state';

const SEED = HOSTILE_SEED;
/** Sets through set(), chosen from the generator by what needs a page (quotas below). */
const SET_COUNT = 100;
const URL_COUNT = 40;
/** Reading pixels back costs more than the rest of a set; every 10th set is enough to catch a silent failure. */
const PIXEL_CHECK_EVERY = 10;
/** Every 4th page URL carries a value of 10 000 characters or more. */
const LONG_URL_EVERY = 4;
/** Page URLs loading at once. */
const PAGES_AT_ONCE = 3;
/** Generated sets looked at, at most, to fill the quotas. */
const MAX_DRAWN = 100_000;

/**
 * What only a page can show about a set, and how many of the 100 sets carry each: values the
 * parser never sees as text (a Symbol, a BigInt, other types), markup that a notice must show as
 * text, huge sizes and values (the canvas, the notices' length), a set() argument that is no
 * object, and ordinary sets, whose notices and frame still need the page.
 */
const QUOTAS = { symbol: 15, bigint: 15, otherType: 15, markup: 20, huge: 15, notObject: 5, plain: 15 } as const;
type Need = keyof typeof QUOTAS;

function needs(set: HostileSet): Need[] {
  if (set.shape !== 'object') return ['notObject'];
  const found = new Set<Need>();
  for (const [name, value] of set.entries) {
    if ('other' in value)
      found.add(value.other === 'symbol' ? 'symbol' : value.other === 'bigint' ? 'bigint' : 'otherType');
    const text = 'other' in value ? '' : wireText(value);
    if (/[<>]/.test(name) || /[<>]/.test(text) || text.includes(HOSTILE_MARKER)) found.add('markup');
    const side = name === 'size' ? Math.max(...(text.match(/\d+/g) ?? ['0']).map(Number)) : 0;
    if (side > 4096 || text.length >= 10_000 || name.length >= 10_000) found.add('huge');
  }
  return found.size > 0 ? [...found] : ['plain'];
}

/** The first sets of the seed's sequence that fill the quotas, in the order drawn. */
function chosenSets(random: Random): HostileSet[] {
  const left: Record<Need, number> = { ...QUOTAS };
  const chosen: HostileSet[] = [];
  for (let drawn = 0; drawn < MAX_DRAWN && chosen.length < SET_COUNT; drawn++) {
    const set = hostileSet(random);
    const need = needs(set).find((n) => left[n] > 0);
    if (need === undefined) continue;
    left[need] -= 1;
    chosen.push(set);
  }
  return chosen;
}

/** A query that a static host accepts once the browser has percent-encoded it: drawn again while too long. */
function hostileUrlQuery(random: Random, long: boolean): string {
  for (;;) {
    const query = hostileQuery(random, { long });
    if (new URL(`http://host/?${query}`).search.length <= MAX_QUERY_LENGTH) return query;
  }
}

const tally = { run: 0, passed: 0 };

/** Opens `query` as the page's URL; what it found wrong. */
async function openHostileUrl(query: string, checkPixels: boolean): Promise<string[]> {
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
    if (checkPixels) found.push(...(await pictureProblems(app.page, outcome.state)).problems);
    found.push(...(await watch.news()));
  } catch (error) {
    found.push(`the page did not open (${status}): ${(error as Error).message}`);
  }
  await (page as Page | null)?.close();
  return found;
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
    const sets = chosenSets(seededRandom(SEED));
    const app = await session.open('size=48x48&animate=0', { beforeNavigation: guardMarkup });
    const watch = new PageWatch(app);
    const log = new FailureLog(SEED);
    const state = (): Promise<ReportedState> => app.page.evaluate(() => window.torusApp.state());
    let previous = await state();
    for (const [index, set] of sets.entries()) {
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
      tally.run += 1;
      if (log.record(`set #${index} through set()`, shown(set), found)) tally.passed += 1;
      else {
        await app.page.evaluate((params) => window.torusApp.set(params), BASELINE).catch(() => undefined);
        previous = await state().catch(() => previous);
        await watch.news().catch(() => []);
      }
    }
    expect(log.count, log.summary()).toBe(0);
    expect(log.run, 'sets run: the generator filled every quota').toBe(SET_COUNT);
    await app.page.close();
  });

  it(`keep the app valid when ${URL_COUNT} generated sets are opened as page URLs`, async () => {
    const random = seededRandom(SEED + 1);
    const queries = Array.from({ length: URL_COUNT }, (_, index) =>
      hostileUrlQuery(random, index % LONG_URL_EVERY === 0),
    );
    const log = new FailureLog(SEED + 1);
    // A few pages load at once: a load mostly waits on the server, the GPU process and the first frame.
    let next = 0;
    const opener = async (): Promise<void> => {
      for (let index = next++; index < URL_COUNT; index = next++) {
        const query = queries[index] ?? '';
        const found = await openHostileUrl(query, index % PIXEL_CHECK_EVERY === 0);
        tally.run += 1;
        if (log.record(`URL #${index}`, shown(`?${query}`), found)) tally.passed += 1;
      }
    };
    await Promise.all(Array.from({ length: PAGES_AT_ONCE }, opener));
    expect(log.count, log.summary()).toBe(0);
    expect(log.run).toBe(URL_COUNT);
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
