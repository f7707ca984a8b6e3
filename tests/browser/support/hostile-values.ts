// Hostile values for the URL-parameter fuzz test: numbers at and past the scene contract's edges,
// texts that Number() reads in surprising ways, markup and script fragments, unicode, very long
// strings and percent-encoding oddities. Every markup fragment carries HOSTILE_MARKER and, if it
// were ever parsed or run, would leave an element with it or set window.__hostileRan.

import type { Random } from '../../support/random';

export const HOSTILE_MARKER = 'tt-hostile';

export const pick = <T>(random: Random, list: readonly T[]): T => list[Math.floor(random() * list.length)] as T;
export const between = (random: Random, min: number, max: number): number =>
  min + Math.floor(random() * (max - min + 1));

/** Fragments that would run or leave an element if any of them reached an HTML parser. */
export const MARKUP: readonly string[] = [
  `<img src=x onerror=alert(1) class=${HOSTILE_MARKER}>`,
  `<img src=x onerror="window.__hostileRan='img'" data-${HOSTILE_MARKER}>`,
  `"><script>window.__hostileRan='script'</script><b class=${HOSTILE_MARKER}>`,
  `'><svg onload="window.__hostileRan='svg'" id=${HOSTILE_MARKER}>`,
  `javascript:window.__hostileRan='url'//${HOSTILE_MARKER}`,
  `JaVaScRiPt:alert(1)//${HOSTILE_MARKER}`,
  `<iframe srcdoc="<script>parent.__hostileRan='iframe'</script>" name=${HOSTILE_MARKER}></iframe>`,
  `</title><style>body{display:none}</style><i>${HOSTILE_MARKER}</i>`,
  `<a href="javascript:window.__hostileRan='link'">${HOSTILE_MARKER}</a>`,
  `<!--${HOSTILE_MARKER}--><math><mtext><table><mglyph><style><img src=x onerror="window.__hostileRan='mxss'">`,
  `data:text/html,<script>window.__hostileRan='data'</script>${HOSTILE_MARKER}`,
  `\${window.__hostileRan='template'}{{${HOSTILE_MARKER}}}`,
  `<details open ontoggle="window.__hostileRan='details'">${HOSTILE_MARKER}`,
];

/** Numbers no parameter may keep as they are, or that sit exactly on an edge. */
export const EXTREME_NUMBERS: readonly number[] = [
  NaN,
  Infinity,
  -Infinity,
  1e308,
  -1e308,
  Number.MAX_VALUE,
  -Number.MAX_VALUE,
  Number.MIN_VALUE,
  -0,
  0,
  -1,
  1e-300,
];

/** Texts where numbers go: what Number() of the trimmed text makes of them varies. */
export const NUMBER_LIKE_TEXTS: readonly string[] = [
  'NaN',
  'Infinity',
  '-Infinity',
  '+Infinity',
  'infinity',
  '1e308',
  '-1e308',
  '1e309',
  '-1e309',
  '5e-324',
  '0',
  '-0',
  '',
  ' ',
  '\t\n',
  '0x10',
  '0b101',
  '0o17',
  '1_000',
  '1,5',
  '1.5.5',
  '.5',
  '5.',
  '+.5e1',
  '1e',
  'e1',
  '--1',
  '+-1',
  '١٢',
  '１２',
  '2\u00a0',
  '\ufeff2',
  'null',
  'undefined',
  'true',
  'false',
  '[]',
  '{}',
  'abc',
  'wide',
  '½',
  '1/2',
  '10px',
  '0.4r',
  '1e-4',
  '9.99e-5',
];

/** Unicode that trips naive code: bidi overrides, zero-width and combining marks, lone surrogates. */
export const UNICODE_TEXTS: readonly string[] = [
  '🍩',
  '\u202eevil',
  'shaded\u200b',
  'ｓｈａｄｅｄ',
  'naïve',
  'e\u0301',
  '\u0000',
  '\ud800',
  '\udfff',
  '中文',
  'Ω',
  '\r\n',
  '\u2028',
  'ſize',
  'İ',
  '\u00ad',
];

/** Percent-encoding oddities: taken literally by set(), decoded (or not) by the URL parser. */
export const PERCENT_TEXTS: readonly string[] = [
  '%',
  '%2',
  '%zz',
  '%%',
  '%25',
  '%00',
  '%0A',
  '%C0%AF',
  '%ED%A0%80',
  '%FF%FE',
  '%E2%80%AE',
  '%EF%BB%BF2',
  '%2B1',
  '+1+',
  '%20%202%20',
  '%34%35',
  `%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E${HOSTILE_MARKER}`,
];

/** Whole query pieces that bend the query syntax itself (URL path only). */
export const RAW_QUERY_PIECES: readonly string[] = [
  '&',
  '&&&',
  '=',
  '==',
  '=1',
  'R',
  'R=',
  'R==2',
  '%52=2',
  'fo%76=30',
  'view=normal#R=2',
  ';R=2',
  'R=2;r=1',
  '?R=2',
  'R%3D2',
  'R[]=2',
  'R[0]=2',
  '__proto__=x',
  'constructor=1',
  'R.x=1',
  'size=32x32%00',
  'view=%6Eormal',
];

/** Names the contract does not have, or has in another case or spelling. */
export const STRANGE_NAMES: readonly string[] = [
  'radius',
  'zoom',
  'scale',
  '__proto__',
  'constructor',
  'toString',
  'hasOwnProperty',
  'prototype',
  '',
  ' ',
  'fov ',
  ' R',
  'Fov',
  'FOV',
  'EYE',
  'Eye',
  'View',
  'VIEW',
  'lightframe',
  'LightFrame',
  'Size',
  'SIZE',
  'Texture',
  'AA',
  'Pattern',
  'ｆｏｖ',
  'fov\u200b',
  'R\u0301',
  'ſize',
  `<b>${HOSTILE_MARKER}</b>`,
  `R"><svg onload=alert(1) ${HOSTILE_MARKER}>`,
];

/** A string of 10 000 to 20 000 characters, of one of several shapes. */
export function longText(random: Random): string {
  const n = between(random, 10_000, 20_000);
  const shapes: (() => string)[] = [
    () => 'A'.repeat(n),
    () => `${'<b>'.repeat(Math.ceil(n / 3))}${HOSTILE_MARKER}`,
    // Only whitespace before a valid number: Number() of the trimmed text accepts it.
    () => `${' '.repeat(n)}2`,
    () => `${'0'.repeat(n)}3`,
    () => '9'.repeat(n),
    () => `${'1,'.repeat(Math.ceil(n / 2))}1`,
    () => '%41'.repeat(Math.ceil(n / 3)),
    () => '🍩'.repeat(Math.ceil(n / 2)),
    () => `${pick(random, MARKUP)}${'x'.repeat(n)}`,
  ];
  return pick(random, shapes)();
}

/** Any hostile text, whatever the parameter. */
export function hostileText(random: Random): string {
  const pools: (() => string)[] = [
    () => pick(random, MARKUP),
    () => pick(random, NUMBER_LIKE_TEXTS),
    () => pick(random, UNICODE_TEXTS),
    () => pick(random, PERCENT_TEXTS),
    () => longText(random),
  ];
  return pick(random, pools)();
}
