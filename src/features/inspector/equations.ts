// The equations under the inspector's plot, as MathML trees (no library): the torus in its own
// frame, and the quartic F(t) of the inspected ray written out with its coefficients in world
// units, t the distance from the eye, as the plot draws it. mathText writes a tree as markup (for
// tests and copies); mathElement builds it in the page.

import { quarticAt } from './depressed-quartic';
import { formatNumber } from './words';
import type { QuarticAlongRay } from './plot';

export interface MathNode {
  readonly tag: string;
  readonly attributes?: Readonly<Record<string, string>>;
  readonly children: readonly (MathNode | string)[];
}

const MATHML = 'http://www.w3.org/1998/Math/MathML';
const node = (tag: string, ...children: (MathNode | string)[]): MathNode => ({ tag, children });
const mi = (name: string) => node('mi', name);
const mn = (text: string) => node('mn', text);
const mo = (text: string) => node('mo', text);
const power = (base: MathNode, exponent: number | string) => node('msup', base, mn(String(exponent)));

/**
 * F(t) = t⁴ + c3 t³ + c2 t² + c1 t + c0 for F(t) = R⁴·f(t/R + m), f = u⁴ + A u² + B u + C the
 * R = 1 frame's quartic and m = tMin: [c3, c2, c1, c0], world units.
 */
export function worldCoefficients({ coefficients, tMin: m, majorRadius: R }: QuarticAlongRay): number[] {
  const [a, b] = coefficients;
  return [
    4 * m * R,
    (6 * m * m + a) * R ** 2,
    (4 * m ** 3 + 2 * a * m + b) * R ** 3,
    R ** 4 * quarticAt(m, coefficients),
  ];
}

/** |value| as MathML: six significant digits, and a power of ten for the very large and small. */
function magnitude(value: number): MathNode[] {
  const v = Math.abs(value);
  if (v === 0 || (v >= 1e-4 && v < 1e6)) return [mn(formatNumber(v, 6))];
  const [mantissa = '', exponent = '0'] = v.toExponential(5).split('e');
  return [mn(String(Number(mantissa))), mo('×'), power(mn('10'), formatNumber(Number(exponent)))];
}

/** F(t) written out: t⁴ ± |c3| t³ ± … ± |c0|, leaving out exact zeros. */
export function quarticMath(quartic: QuarticAlongRay): MathNode {
  const t = mi('t');
  const terms: MathNode[] = [power(t, 4)];
  worldCoefficients(quartic).forEach((c, k) => {
    if (c === 0 || !Number.isFinite(c)) return;
    const degree = 3 - k;
    const variable = degree === 0 ? [] : degree === 1 ? [t] : [power(t, degree)];
    terms.push(mo(c < 0 ? '−' : '+'), ...magnitude(c), ...(variable.length ? [mo('\u2062'), ...variable] : []));
  });
  // Two lines, after the t² term, so that it fits a phone's panel.
  const cut = terms.findIndex((term, k) => k > 0 && term.tag === 'mo' && terms.slice(0, k).some(isSquare));
  const lines = cut > 0 ? [terms.slice(0, cut), terms.slice(cut)] : [terms];
  const row = (cells: MathNode[]) => node('mtr', node('mtd', node('mrow', ...cells)));
  return {
    tag: 'math',
    attributes: { display: 'block' },
    children: [
      {
        tag: 'mtable',
        attributes: { columnalign: 'left' },
        children: lines.map((line, k) =>
          row(k === 0 ? [mi('F'), mo('('), t, mo(')'), mo('='), ...line] : [INDENT, ...line]),
        ),
      },
    ],
  };
}

const INDENT: MathNode = { tag: 'mspace', attributes: { width: '2em' }, children: [] };

/** Whether a term is t². */
const isSquare = (term: MathNode) => mathText(term) === '<msup><mi>t</mi><mn>2</mn></msup>';

/** The torus in its own frame, axis y: (x² + y² + z² + R² − r²)² = 4R²(x² + z²). */
export function torusMath(): MathNode {
  const sq = (name: string) => power(mi(name), 2);
  const plus = mo('+');
  return {
    tag: 'math',
    attributes: { display: 'block' },
    children: [
      power(node('mrow', mo('('), sq('x'), plus, sq('y'), plus, sq('z'), plus, sq('R'), mo('−'), sq('r'), mo(')')), 2),
      mo('='),
      mn('4'),
      sq('R'),
      node('mrow', mo('('), sq('x'), plus, sq('z'), mo(')')),
    ],
  };
}

const escape = (text: string) => text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** The tree as MathML markup. */
export function mathText(tree: MathNode): string {
  const attributes = Object.entries(tree.attributes ?? {})
    .map(([k, v]) => ` ${k}="${escape(v)}"`)
    .join('');
  const inner = tree.children.map((c) => (typeof c === 'string' ? escape(c) : mathText(c))).join('');
  return `<${tree.tag}${attributes}>${inner}</${tree.tag}>`;
}

/** The tree as MathML elements of the page. */
export function mathElement(tree: MathNode): Element {
  const element = document.createElementNS(MATHML, tree.tag);
  for (const [k, v] of Object.entries(tree.attributes ?? {})) element.setAttribute(k, v);
  for (const c of tree.children) element.append(typeof c === 'string' ? c : mathElement(c));
  return element;
}
