// What the contract's reading rules make of the named parameters (choices, switches, size) after a
// set of entries: Number() or the exact name of the trimmed text when allowed (names are
// case-sensitive), else the value they had. Numbers and vectors are left to stateViolations: their
// cross rules (r falling back, eye = target) allow more than one outcome.

import { CHOICE_NAMES, SWITCH_NAMES } from './contract-names';
import type { ReportedState } from './valid-state';

/** A name and the text it carries; null where the value is not text or a number (not checked). */
export type TextEntry = readonly [name: string, text: string | null];

const MAX_CANVAS_SIDE = 4096;

function readSwitch(trimmed: string): string | undefined {
  const value = trimmed === '' ? NaN : Number(trimmed);
  return value === 0 || value === 1 ? String(value) : undefined;
}

function readSize(trimmed: string): string | undefined {
  const match = /^(\d+)x(\d+)$/.exec(trimmed);
  if (!match) return undefined;
  const [width, height] = [Number(match[1]), Number(match[2])];
  return width >= 1 && height >= 1 && width <= MAX_CANVAS_SIDE && height <= MAX_CANVAS_SIDE
    ? `${width}x${height}`
    : undefined;
}

function read(name: string, trimmed: string): string | undefined {
  if (name === 'size') return readSize(trimmed);
  if (SWITCH_NAMES.includes(name)) return readSwitch(trimmed);
  return CHOICE_NAMES[name]?.includes(trimmed) ? trimmed : undefined;
}

/**
 * The value each checked name must have once `entries` (one per name, already chosen by the
 * caller's repeat rule) are applied on top of `previous`; an absent size is `undefined`.
 */
export function expectedNames(previous: ReportedState, entries: readonly TextEntry[]): Map<string, string | undefined> {
  const expected = new Map<string, string | undefined>();
  for (const name of [...Object.keys(CHOICE_NAMES), ...SWITCH_NAMES, 'size']) {
    const entry = entries.find(([n]) => n === name);
    if (entry && entry[1] === null) continue;
    const accepted = entry ? read(name, (entry[1] ?? '').trim()) : undefined;
    expected.set(name, accepted ?? previous[name]);
  }
  return expected;
}

/** Where `state` differs from what `expectedNames` said. */
export function nameMismatches(state: ReportedState, expected: Map<string, string | undefined>): string[] {
  const found: string[] = [];
  for (const [name, value] of expected) {
    if (state[name] !== value)
      found.push(`${name} is ${JSON.stringify(state[name])}, expected ${JSON.stringify(value)}`);
  }
  return found;
}
