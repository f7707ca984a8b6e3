// The parameter tables of docs/scene-contract.md and the README against the app: every scene
// parameter has a row in each, and each row's default column gives the value the app starts with
// (formatState of DEFAULT_STATE). Names without a value to carry by default (a fitted `eye`, a
// `size` that fills the page) are matched by words, not checked here.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { PARAM_NAMES, formatState } from '../../src/scene/params';
import { DEFAULT_STATE } from '../../src/scene/state';

const DEFAULTS: Readonly<Record<string, string>> = formatState(DEFAULT_STATE);

/** Backticked texts of a table cell, in order: "`24`, `0`, `0`" → ["24", "0", "0"]. */
const quoted = (cell: string): string[] => [...cell.matchAll(/`([^`]*)`/g)].map((m) => m[1] ?? '');

/** Each documented parameter's default as the table states it, from the rows of a markdown table. */
function documentedDefaults(path: string): Map<string, string | null> {
  const found = new Map<string, string | null>();
  for (const line of readFileSync(new URL(`../../${path}`, import.meta.url), 'utf8').split('\n')) {
    if (!line.startsWith('| `')) continue;
    const cells = line.split(/(?<!\\)\|/).map((cell) => cell.trim());
    const names = quoted(cells[1] ?? '').filter((name) => (PARAM_NAMES as string[]).includes(name));
    // The default column is the last: its backticked values go, in order, to the names that carry one.
    const values = quoted(cells[cells.length - 2] ?? '');
    for (const name of names.filter((n) => DEFAULTS[n] === undefined)) found.set(name, null);
    names.filter((n) => DEFAULTS[n] !== undefined).forEach((name, i) => found.set(name, values[i] ?? ''));
  }
  return found;
}

describe.each(['docs/scene-contract.md', 'README.md'])("%s's parameter table", (path) => {
  const documented = documentedDefaults(path);

  it('has a row for every scene parameter', () => {
    expect(PARAM_NAMES.filter((name) => !documented.has(name))).toEqual([]);
  });

  it("gives each parameter's default as the app has it", () => {
    const wrong = PARAM_NAMES.filter((name) => documented.get(name) !== (DEFAULTS[name] ?? null)).map(
      (name) => `${name}: the table says ${String(documented.get(name))}, the app has ${DEFAULTS[name] ?? '(none)'}`,
    );
    expect(wrong).toEqual([]);
  });
});
