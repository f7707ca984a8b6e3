// The tests' oracle (tests/browser/support/contract-names.ts) and the app (src/scene/state.ts,
// src/scene/params.ts) each write the contract's names and choices out on their own, so that one
// can catch the other. This test fails on any name or value one side has and the other lacks, and
// on a parameter the two read as different kinds (a switch, a choice, a number).

import { describe, expect, it } from 'vitest';
import { PAGE_PARAM_NAMES } from '../../../src/scene/page-params';
import { PARAM_NAMES, applyParams, formatState, parseQuery } from '../../../src/scene/params';
import {
  BUILT_IN_PATTERNS,
  DEFAULT_STATE,
  FILTERS,
  LIGHT_FRAMES,
  SOLVERS,
  SPIN_AXES,
  VIEWS,
} from '../../../src/scene/state';
import {
  CHOICE_NAMES,
  NUMBER_NAMES,
  PAGE_NAMES,
  PARAMETER_NAMES,
  SWITCH_NAMES,
} from '../../browser/support/contract-names';

/** "the app has X but the oracle lacks it" and the other way round, for one table. */
function differences(table: string, app: readonly string[], oracle: readonly string[]): string[] {
  return [
    ...app.filter((v) => !oracle.includes(v)).map((v) => `${table}: the app has ${v}, the oracle lacks it`),
    ...oracle.filter((v) => !app.includes(v)).map((v) => `${table}: the oracle has ${v}, the app lacks it`),
  ];
}

/** Whether the app takes `value` for `name`, as a URL would carry it: it says nothing against it. */
const accepts = (name: string, value: string): boolean =>
  applyParams(DEFAULT_STATE, [[name, value]]).warnings.length === 0;

const APP_CHOICES: Record<string, readonly string[]> = {
  view: VIEWS,
  pattern: BUILT_IN_PATTERNS,
  filter: FILTERS,
  lightFrame: LIGHT_FRAMES,
  spinAxis: SPIN_AXES,
  solver: SOLVERS,
};

describe('the oracle and the app name the same things', () => {
  it('the same parameters', () => {
    expect(differences('parameters', PARAM_NAMES, PARAMETER_NAMES)).toEqual([]);
    expect(new Set(PARAMETER_NAMES).size, 'no parameter twice in the oracle').toBe(PARAMETER_NAMES.length);
  });

  it('the same choice parameters, each with the same values', () => {
    expect(differences('choice parameters', Object.keys(APP_CHOICES), Object.keys(CHOICE_NAMES))).toEqual([]);
    const found = Object.entries(APP_CHOICES).flatMap(([name, values]) =>
      differences(name, values, CHOICE_NAMES[name] ?? []),
    );
    expect(found).toEqual([]);
  });

  it('choices the app takes exactly as the oracle lists them, and no other', () => {
    const wrong: string[] = [];
    for (const [name, values] of Object.entries(CHOICE_NAMES)) {
      for (const value of values) if (!accepts(name, value)) wrong.push(`${name}=${value} refused`);
      if (name !== 'pattern' && accepts(name, 'no-such-value')) wrong.push(`${name}=no-such-value taken`);
    }
    expect(wrong).toEqual([]);
  });

  it('switches the app reads as 0 or 1 only, numbers it reads as numbers', () => {
    const wrong: string[] = [];
    for (const name of SWITCH_NAMES) {
      if (!accepts(name, '0') || !accepts(name, '1')) wrong.push(`${name} refuses 0 or 1`);
      if (accepts(name, '2')) wrong.push(`${name} takes 2`);
    }
    for (const name of NUMBER_NAMES) {
      if (accepts(name, 'many')) wrong.push(`${name} takes a word`);
      if (accepts(name, '1,2,3')) wrong.push(`${name} takes a point`);
    }
    expect(wrong).toEqual([]);
  });

  it('every parameter the app reports is one the oracle checks', () => {
    const reported = Object.keys(formatState({ ...DEFAULT_STATE, eye: [0, 1, 3], size: { width: 4, height: 3 } }));
    expect(differences('state()', reported, PARAMETER_NAMES)).toEqual([]);
  });

  it('the same page parameters, which the scene neither warns about nor reports', () => {
    expect(differences('page parameters', PAGE_PARAM_NAMES, PAGE_NAMES)).toEqual([]);
    expect(PAGE_NAMES.filter((name) => PARAMETER_NAMES.includes(name))).toEqual([]);
    for (const name of PAGE_NAMES) {
      const parsed = parseQuery(`${name}=0.5,0.5&${name}=2,x`);
      expect(parsed.warnings, name).toEqual([]);
      expect(Object.keys(formatState(parsed.state))).not.toContain(name);
    }
  });
});
