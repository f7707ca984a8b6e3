// What the hostile-parameter fuzzing expects, shared by its two levels: the unit test, which runs
// thousands of sets and queries through the parser and the state rules, and the browser test,
// which sends the ones that need a page through torusApp.set() and page URLs. Pure code: written
// from the contract (docs/scene-contract.md), never from the app's own tables.

import type { TextEntry } from './expected-names';
import { wireText, type HostileSet, type WireValue } from './hostile-params';
import type { ReportedState } from './valid-state';

export const HOSTILE_SEED = Number(process.env.HOSTILE_SEED ?? 20_240_611);

/** Node's HTTP server refuses request headers over 16 KiB (431), as real hosts refuse long URLs. */
export const MAX_QUERY_LENGTH = 15_000;

/** What a set is put back to after it failed, so that the next set answers only for itself. */
export const BASELINE = {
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
};

/** The named parameters on first load (headless Chromium does not prefer reduced motion; under automation the frame-time display starts off). */
export const DEFAULT_NAMES: ReportedState = {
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
export const urlDefaults = (entries: readonly TextEntry[]): ReportedState => ({
  ...DEFAULT_NAMES,
  spinAxis: entries.length === 0 || entries.some(([name]) => name === 'spinAxis') ? 'torus' : 'world',
});

/** A set as readable text: long strings shortened. */
export function shown(value: unknown): string {
  return JSON.stringify(value, (_key, v: unknown) =>
    typeof v === 'string' && v.length > 80 ? `${v.slice(0, 40)}…(${v.length} chars)` : v,
  );
}

/** An object keeps the last value of a repeated name; a URL's first occurrence counts. */
export function setEntries(set: HostileSet): TextEntry[] {
  if (set.shape !== 'object') return [];
  const last = new Map<string, string | null>();
  for (const [name, value] of set.entries) last.set(name, 'other' in value ? null : wireText(value));
  return [...last];
}

export function firstOfEach(entries: readonly [string, string][]): TextEntry[] {
  return entries.filter(([name], k) => entries.findIndex(([n]) => n === name) === k);
}

/** The JavaScript value a wire value stands for (the page builds the same in hostile-page.ts). */
export function jsValue(value: WireValue): unknown {
  if ('text' in value) return value.text;
  if ('number' in value) return Number(value.number);
  const others = {
    null: () => null,
    undefined: () => undefined,
    true: () => true,
    false: () => false,
    numberArray: () => [1, 2, 3],
    emptyArray: () => [],
    object: () => ({ value: 1 }),
    symbol: () => Symbol('hostile'),
    bigint: () => BigInt(10),
    function: () => () => 1,
  };
  return others[value.other]();
}

/** What set() is handed for `set`: an object of its entries, or the thing that is not one. */
export function setArgument(set: HostileSet): unknown {
  if (set.shape === 'object') return Object.fromEntries(set.entries.map(([name, value]) => [name, jsValue(value)]));
  const notObject = { null: null, text: 'R=2&view=normal', number: 42, array: ['view', 'normal'] };
  return notObject[set.shape];
}

/** Tallies failures by case, showing the first few in full. */
export class FailureLog {
  private readonly failures: string[] = [];
  run = 0;

  constructor(
    private readonly seed: number,
    private readonly shownFailures = 10,
  ) {}

  /** Counts a case; true when it passed. */
  record(label: string, input: string, found: readonly string[]): boolean {
    this.run += 1;
    if (found.length > 0) this.failures.push(`seed ${this.seed}, ${label}: ${input}\n    ${found.join('\n    ')}`);
    return found.length === 0;
  }

  get count(): number {
    return this.failures.length;
  }

  summary(): string {
    const { failures, shownFailures } = this;
    const more = failures.length > shownFailures ? `\n…and ${failures.length - shownFailures} more` : '';
    return `${failures.length} of ${this.run} cases failed:\n${failures.slice(0, shownFailures).join('\n')}${more}`;
  }
}
