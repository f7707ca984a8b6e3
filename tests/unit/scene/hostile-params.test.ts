// Fuzzes the parser and the state rules (applyParams, parseQuery, usableState) with the browser
// fuzzing's generated hostile sets and query strings, thousands of them, from fixed seeds
// (HOSTILE_SEED=n tries others). The oracles are the browser test's own, written from the contract
// and not from the app: every reported state is valid and follows the reading rules. What needs a
// page (the notices, markup, a frame) is tests/browser/hostile-urls.test.ts's.

import { describe, expect, it } from 'vitest';
import { usableState, type Capabilities } from '../../../src/app/usable-state';
import { resolveEye } from '../../../src/scene/frame-values';
import { applyParams, formatState, parseQuery } from '../../../src/scene/params';
import { BUILT_IN_PATTERNS, DEFAULT_STATE, type SceneState } from '../../../src/scene/state';
import { expectedNames, nameMismatches } from '../../browser/support/expected-names';
import {
  FailureLog,
  HOSTILE_SEED,
  firstOfEach,
  setArgument,
  setEntries,
  shown,
  urlDefaults,
} from '../../browser/support/hostile-cases';
import { hostileQuery, hostileSet } from '../../browser/support/hostile-params';
import { stateViolations, type ReportedState } from '../../browser/support/valid-state';
import { seededRandom } from '../../support/random';

const SET_COUNT = 5000;
const QUERY_COUNT = 500;
/** Every 4th query carries a value of 10 000 characters or more. */
const LONG_QUERY_EVERY = 4;

/** What SwiftShader's device allows: its 8192 above the contract's 4096, so the contract's limit holds. */
const CAN: Capabilities = {
  hasPattern: (name) => (BUILT_IN_PATTERNS as readonly string[]).includes(name),
  maxCanvasSide: 4096,
};

/** The state on first load of a page under automation: animated, without the frame-time display. */
const PAGE_DEFAULTS: SceneState = { ...DEFAULT_STATE, animate: true, stats: false };

/** What torusApp.state() reports of `state`: its URL values, the fitted eye written out. */
function reported(state: SceneState): ReportedState {
  const aspect = state.size ? state.size.width / state.size.height : 800 / 600;
  return formatState({ ...state, eye: resolveEye(state, aspect) });
}

/** torusApp.set() without the page: the parameters read on top of `previous`, then what the app can use. */
function applySet(previous: SceneState, argument: unknown): SceneState {
  const entries = Object.entries(argument ?? {});
  return usableState(applyParams(previous, entries).state, previous, CAN).state;
}

describe('hostile parameters, through the parser and the state rules', () => {
  it(`keep the state valid through ${SET_COUNT} generated sets, applied one after another`, () => {
    const random = seededRandom(HOSTILE_SEED + 2);
    const log = new FailureLog(HOSTILE_SEED + 2);
    let state = applySet(PAGE_DEFAULTS, {});
    for (let index = 0; index < SET_COUNT; index++) {
      const set = hostileSet(random);
      const found: string[] = [];
      const before = reported(state);
      try {
        state = applySet(state, setArgument(set));
        const after = reported(state);
        found.push(...stateViolations(after));
        found.push(...nameMismatches(after, expectedNames(before, setEntries(set))));
      } catch (error) {
        found.push(`set() threw: ${String(error)}`);
      }
      log.record(`set #${index}`, shown(set), found);
    }
    expect(log.count, log.summary()).toBe(0);
    expect(log.run).toBe(SET_COUNT);
  });

  it(`keep the state valid for ${QUERY_COUNT} generated query strings, each a page's first load`, () => {
    const random = seededRandom(HOSTILE_SEED + 3);
    const log = new FailureLog(HOSTILE_SEED + 3);
    for (let index = 0; index < QUERY_COUNT; index++) {
      const query = hostileQuery(random, { long: index % LONG_QUERY_EVERY === 0 });
      const found: string[] = [];
      try {
        // What location.search holds once the browser has read the address.
        const search = new URL(`http://127.0.0.1/?${query}`).search;
        const asked = parseQuery(search, PAGE_DEFAULTS).state;
        const state = reported(usableState(asked, asked, CAN).state);
        const entries = firstOfEach([...new URLSearchParams(search)]);
        found.push(...stateViolations(state));
        found.push(...nameMismatches(state, expectedNames(urlDefaults(entries), entries)));
      } catch (error) {
        found.push(`reading the query threw: ${String(error)}`);
      }
      log.record(`query #${index}`, shown(`?${query}`), found);
    }
    expect(log.count, log.summary()).toBe(0);
    expect(log.run).toBe(QUERY_COUNT);
  });

  it('are checked by oracles that refuse a broken state, so the checks above can fail', () => {
    const valid = reported(PAGE_DEFAULTS);
    expect(stateViolations(valid)).toEqual([]);
    expect(stateViolations({ ...valid, r: String(4 * Number(valid.R)) })).not.toEqual([]);
    expect(stateViolations({ ...valid, size: '4097x1' })).not.toEqual([]);
    expect(nameMismatches(valid, expectedNames(valid, [['view', ' normal ']]))).not.toEqual([]);
  });
});
