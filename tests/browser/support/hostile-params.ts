// Generated hostile parameter sets for the scene contract's URL parameters, from a seeded Random:
// mostly known names with values at, inside and past their ranges, mixed with wrong types, wrong
// names and the hostile texts of ./hostile-values. A set travels into the page as WireValues (so
// that NaN, -0 and non-string types survive) for torusApp.set(), or renders as a raw query string.
// Names and choices are the oracle's own (./contract-names), never the app's.

import type { Random } from '../../support/random';
import { CHOICE_NAMES, NUMBER_NAMES, PARAMETER_NAMES, SWITCH_NAMES } from './contract-names';
import { logUniform, uniform } from '../../support/random';
import {
  EXTREME_NUMBERS,
  MARKUP,
  RAW_QUERY_PIECES,
  STRANGE_NAMES,
  between,
  hostileText,
  longText,
  pick,
} from './hostile-values';

/** A value as handed to set(): text, a JS number (written with String()), or another JS type. */
export type WireValue = { readonly text: string } | { readonly number: string } | { readonly other: OtherValue };
export type OtherValue =
  'null' | 'undefined' | 'true' | 'false' | 'numberArray' | 'emptyArray' | 'object' | 'symbol' | 'bigint' | 'function';
export type Entry = readonly [name: string, value: WireValue];

/** What set() receives: normally an object of the entries; sometimes not an object at all. */
export type Shape = 'object' | 'null' | 'text' | 'number' | 'array';

export interface HostileSet {
  readonly shape: Shape;
  readonly entries: readonly Entry[];
}

const OTHER_VALUES: readonly OtherValue[] = [
  'null',
  'undefined',
  'true',
  'false',
  'numberArray',
  'emptyArray',
  'object',
  'symbol',
  'bigint',
  'function',
];

const text = (t: string): WireValue => ({ text: t });
const number = (n: number): WireValue => ({ number: Object.is(n, -0) ? '-0' : String(n) });

/** A plausible value for a number parameter: inside its range or exactly on an edge. */
function plausibleNumber(random: Random, name: string): number {
  switch (name) {
    case 'R':
      return random() < 0.3 ? pick(random, [1e-4, 1e4, 1, 9.99e-5, 1.0001e4]) : logUniform(random, 1e-4, 1e4);
    case 'r':
      return random() < 0.3
        ? pick(random, [0, -0.1, 1e-12, 1e-4, 0.4, 1, 2, 3, 3.0001, 1e5])
        : logUniform(random, 1e-6, 3e4);
    case 'fov':
      return random() < 0.3 ? pick(random, [0.01, 170, 0.00999, 170.0001, 180, 0, -45]) : uniform(random, 0.01, 170);
    case 'shininess':
      return random() < 0.3 ? pick(random, [1, 1000, 0.999, 1000.5, 0, -5]) : logUniform(random, 1, 1000);
    case 'split':
      return random() < 0.3 ? pick(random, [0, 1, -0, 0.5, -0.001, 1.0001, 2]) : uniform(random, 0, 1);
    case 'tilt':
    case 'spin':
      return random() < 0.2 ? pick(random, [1e308, -1e308, 360, -720]) : uniform(random, -720, 720);
    default:
      return random() < 0.3 ? pick(random, [3600, -3600, 3600.0001, 0]) : uniform(random, -3600, 3600);
  }
}

function plausiblePoint(random: Random): string {
  const scale = pick(random, [1, 10, 1e3, 1e6]);
  const parts = [uniform(random, -scale, scale), uniform(random, -scale, scale), uniform(random, -scale, scale)];
  if (random() < 0.2) parts[between(random, 0, 2)] = pick(random, [1e6, -1e6, 1e6 + 1, NaN, Infinity, 1e308]);
  return parts.join(',');
}

const WRONG_VECTORS = [
  '1,2',
  '1,2,3,4',
  '1,,3',
  ',,',
  '1;2;3',
  '1 2 3',
  '(1,2,3)',
  '[1,2,3]',
  '1,2,NaN',
  ' 1 , 2 , 3 ',
  '0,0,0',
  '-0,0,0',
  '',
];

function plausibleSize(random: Random): string {
  // Accepted sizes stay small: SwiftShader draws every pixel on the CPU.
  const accepted = [
    `${between(random, 1, 64)}x${between(random, 1, 64)}`,
    '1x1',
    '4096x1',
    '1x4096',
    ' 32x32 ',
    '016x016',
    '64x8',
  ];
  const rejected = [
    '0x0',
    '99999x1',
    '4097x1',
    '1x0',
    '-1x5',
    '48X48',
    '48x48x48',
    '48 x 48',
    '1e2x1e2',
    'NaNxNaN',
    'x',
    '',
    '48',
    '48x',
    'x48',
    '48,48',
    '٤٨x٤٨',
    '１x１',
    '4096x4097',
    '99999999999999999999x1',
    '32x32px',
  ];
  return random() < 0.6 ? pick(random, accepted) : pick(random, rejected);
}

function choiceValue(random: Random, name: string): WireValue {
  const allowed = CHOICE_NAMES[name] ?? [];
  const choice = pick(random, allowed);
  const variants = [
    choice,
    choice,
    ` ${choice} `,
    choice.toUpperCase(),
    choice.charAt(0).toUpperCase() + choice.slice(1),
    pick(random, Object.values(CHOICE_NAMES).flat()),
    `${choice}\u200b`,
    `${choice},${choice}`,
  ];
  const roll = random();
  if (roll < 0.6) return text(pick(random, variants));
  if (roll < 0.7) return number(pick(random, [0, 1, 2, NaN]));
  return text(hostileText(random));
}

function switchValue(random: Random): WireValue {
  const roll = random();
  if (roll < 0.5)
    return text(
      pick(random, ['0', '1', ' 1 ', '1.0', '0x1', '01', '1e0', '2', '-1', 'true', 'on', 'yes', '', 'O', 'l']),
    );
  if (roll < 0.7) return number(pick(random, [0, 1, 2, -0, NaN, 0.5]));
  return text(hostileText(random));
}

/** A value for `name`: mostly of its own kind, often of another kind or plainly hostile. */
export function valueFor(random: Random, name: string): WireValue {
  const roll = random();
  if (roll < 0.05) return { other: pick(random, OTHER_VALUES) };
  if (roll < 0.1) return number(pick(random, EXTREME_NUMBERS));
  if (roll < 0.2) return text(hostileText(random));
  if ((NUMBER_NAMES as readonly string[]).includes(name)) {
    const n = plausibleNumber(random, name);
    return random() < 0.5 ? number(n) : text(String(n));
  }
  if (name === 'eye' || name === 'target')
    return text(random() < 0.7 ? plausiblePoint(random) : pick(random, WRONG_VECTORS));
  if (name === 'light') {
    return text(
      pick(random, [
        `${uniform(random, -360, 360)},${uniform(random, -90, 90)}`,
        '10,90',
        '10,-90',
        '10,90.0001',
        '1e308,0',
        '10',
        '1,2,3',
        'NaN,0',
      ]),
    );
  }
  if (name === 'size') return random() < 0.9 ? text(plausibleSize(random)) : number(48);
  if (Object.hasOwn(CHOICE_NAMES, name)) return choiceValue(random, name);
  if (SWITCH_NAMES.includes(name)) return switchValue(random);
  return text(hostileText(random));
}

function randomName(random: Random): string {
  const roll = random();
  if (roll < 0.85) return pick(random, PARAMETER_NAMES);
  if (roll < 0.97) return pick(random, STRANGE_NAMES);
  return random() < 0.5 ? longText(random) : pick(random, MARKUP);
}

/** Scenarios that need two parameters together: the radii rules and eye equal to target. */
function pairedEntries(random: Random): Entry[] {
  const R = logUniform(random, 1e-4, 1e4);
  const pairs: (() => Entry[])[] = [
    () => [
      ['R', number(R)],
      ['r', number(R)],
    ],
    () => [
      ['R', number(R)],
      ['r', number(R * uniform(random, 1, 3))],
    ],
    () => [
      ['R', number(R)],
      ['r', number(R * uniform(random, 3, 10))],
    ],
    () => [
      ['R', number(R)],
      ['r', number(3 * R)],
    ],
    () => [
      ['R', number(R)],
      ['r', number(3 * R * (1 + 1e-12))],
    ],
    () => [
      ['R', number(R)],
      ['r', number(-R * random())],
    ],
    () => [
      ['R', number(R)],
      ['r', number(0)],
    ],
    () => [
      ['R', number(R)],
      ['r', number(1e-4 * R)],
    ],
    () => [
      ['R', number(R)],
      ['r', number(0.9e-4 * R)],
    ],
    () => [
      ['R', number(R)],
      ['r', number(1e-9 * R)],
    ],
    () => [
      ['R', number(R)],
      ['r', number(R * (1 - 1e-12))],
    ],
    () => [
      ['R', number(R)],
      ['r', number(R * (1 + 1e-12))],
    ],
    () => [
      ['r', number(R * 1.5)],
      ['cut', text('1')],
    ],
    () => [
      ['R', text('-1')],
      ['r', text('-2')],
    ],
    () => {
      const point = plausiblePoint(random);
      return [
        ['eye', text(point)],
        ['target', text(point)],
      ];
    },
    () => [['eye', text('0,0,0')]],
    () => [
      ['eye', text('1,2,3')],
      ['target', text('1.0,2.0,3.0')],
    ],
    () => [
      ['eye', text('0,0,0')],
      ['target', text('-0,0,0')],
    ],
  ];
  return pick(random, pairs)();
}

/** One set for torusApp.set(): a few entries, occasionally none, all, or not an object at all. */
export function hostileSet(random: Random): HostileSet {
  const shapeRoll = random();
  if (shapeRoll < 0.02) return { shape: pick(random, ['null', 'text', 'number', 'array'] as const), entries: [] };
  const entries: Entry[] = random() < 0.25 ? pairedEntries(random) : [];
  const count = random() < 0.05 ? PARAMETER_NAMES.length : between(random, 0, 5);
  for (let k = 0; k < count; k++) {
    const name = count === PARAMETER_NAMES.length ? (PARAMETER_NAMES[k] ?? 'R') : randomName(random);
    entries.push([name, valueFor(random, name)]);
  }
  return { shape: 'object', entries };
}

/** The text a URL carries for a value (what String() makes of other JS types). */
export function wireText(value: WireValue): string {
  if ('text' in value) return value.text;
  if ('number' in value) return value.number;
  const shown: Record<OtherValue, string> = {
    null: 'null',
    undefined: 'undefined',
    true: 'true',
    false: 'false',
    numberArray: '1,2,3',
    emptyArray: '',
    object: '[object Object]',
    symbol: 'Symbol()',
    bigint: '10',
    function: '() => 1',
  };
  return shown[value.other];
}

/** Lone surrogates made U+FFFD, as a browser does with a URL (encodeURIComponent refuses them). */
const wellFormed = (t: string): string =>
  t.replace(/[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/g, '\ufffd');
const encode = (t: string): string => encodeURIComponent(wellFormed(t));

/**
 * A raw query string (no leading `?`) of a set plus repeated names and pieces that bend the query
 * syntax; values are mostly percent-encoded, sometimes written as they are. `long` adds a known
 * name with a value of 10 000 characters or more.
 */
export function hostileQuery(random: Random, options: { long?: boolean } = {}): string {
  const entries = [...hostileSet(random).entries];
  if (options.long) entries.push([pick(random, PARAMETER_NAMES), text(longText(random))]);
  const pieces = entries.map(([name, value]) => {
    const raw = wireText(value);
    return random() < 0.8
      ? `${encode(name)}=${encode(raw)}`
      : `${encode(name)}=${wellFormed(raw).replace(/[&#]/g, encode)}`;
  });
  if (random() < 0.3 && entries.length > 0) {
    const [name] = pick(random, entries);
    pieces.push(`${encode(name)}=${encode(wireText(valueFor(random, name)))}`);
  }
  for (let k = between(random, 0, 2); k > 0; k--)
    pieces.splice(between(random, 0, pieces.length), 0, pick(random, RAW_QUERY_PIECES));
  return pieces.join('&');
}
