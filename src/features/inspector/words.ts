// What the ray inspector's panel says about one inspection, as plain text: whether the three root
// lists agree and where they do not, why a ray misses, and one row per detail of a hit (t, the
// point, the normal, the angles, the texel, the light, the anti-aliasing, the solver that decided
// it). Numbers are world units; angles are shown in degrees. No DOM here.

import { SAME_ROOT, type MissReason, type RayInspection } from './inspection';

/** Rays an anti-aliased pixel blends (shaders/supersample.wgsl's AA_SAMPLES; a unit test holds the two). */
export const AA_RAYS = 8;

/** Five significant digits, a real minus sign, no exponent for ordinary sizes. */
export function formatNumber(value: number, digits = 5): string {
  if (!Number.isFinite(value)) return String(value);
  const text =
    Math.abs(value) >= 1e-4 && Math.abs(value) < 1e6
      ? String(Number(value.toPrecision(digits)))
      : value.toPrecision(digits);
  return text.replace(/^-/, '−');
}

export const formatList = (values: readonly number[], digits = 5): string =>
  `(${values.map((v) => formatNumber(v, digits)).join(', ')})`;

const plural = (count: number, word: string) => `${count} ${word}${count === 1 ? '' : 's'}`;

/** a, b and c. */
function joinWords(parts: readonly string[]): string {
  if (parts.length <= 1) return parts.join('');
  return `${parts.slice(0, -1).join(', ')} and ${parts[parts.length - 1] ?? ''}`;
}

const SOLVER_NAMES = { robust: 'robust solver', classic: 'classic solver' } as const;

/**
 * Sentences comparing each solver's roots (world distances ahead of the eye, ascending) with the
 * float64 reference's: a different count, or a root further from its reference than
 * `tolerance + SAME_ROOT·distance` (the inspector's own rule, src/app/ray-inspection.ts). When all
 * three agree, one sentence saying so.
 */
export function rootWords(roots: RayInspection['roots'], tolerance: number): string[] {
  const { reference } = roots;
  const listed = (values: readonly number[]) => values.map((t) => formatNumber(t, 6)).join(', ');
  const sentences: string[] = [];
  for (const kind of ['robust', 'classic'] as const) {
    const found = roots[kind];
    const name = SOLVER_NAMES[kind];
    if (found.length !== reference.length) {
      const theirs = found.length > 0 ? `: ${listed(found)}` : '';
      const ours = reference.length > 0 ? `: ${listed(reference)}` : '';
      sentences.push(
        `The ${name} finds ${plural(found.length, 'root')}${theirs}; the reference finds ${reference.length}${ours}.`,
      );
      continue;
    }
    found.forEach((t, k) => {
      const expected = reference[k] ?? t;
      if (Math.abs(t - expected) <= tolerance + SAME_ROOT * Math.abs(expected)) return;
      sentences.push(
        `The ${name}'s root ${k + 1} is at ${formatNumber(t, 7)}; the reference's at ${formatNumber(expected, 7)}.`,
      );
    });
  }
  if (sentences.length > 0) return sentences;
  if (reference.length === 0) return ['The three solvers agree: no root ahead of the eye.'];
  const at = joinWords(reference.map((t) => formatNumber(t, 6)));
  return [`The three solvers agree: ${plural(reference.length, 'root')} ahead of the eye, at ${at}.`];
}

const MISS_WORDS: Record<MissReason, string> = {
  'outside the bound': 'The ray misses: it passes outside the sphere that bounds the torus.',
  'no real root': 'The ray misses: F(t) has no real root along it (it passes the tube, or through the hole).',
  'roots only behind the eye': 'The ray misses: F(t) has roots only behind the eye.',
};

export const missWords = (reason: MissReason): string => MISS_WORDS[reason];

/** One line for the top of the panel: the pixel, and a hit's distance or why it misses. */
export function summaryWords(inspection: RayInspection, size: readonly [number, number]): string {
  const [x, y] = inspection.pixel;
  const where = `Pixel (${x}, ${y}) of ${size[0]} × ${size[1]}`;
  if (inspection.hit && inspection.t !== null)
    return `${where}: the ray hits the torus at t = ${formatNumber(inspection.t, 6)}.`;
  return `${where}: ${inspection.miss ? missWords(inspection.miss) : 'the ray misses.'}`;
}

const degrees = (radians: number) => `${formatNumber((radians * 180) / Math.PI, 4)}°`;

const SOLVED_BY: Record<RayInspection['solvedBy'], string> = {
  march: 'the straight-line march (it was certain)',
  'full search': 'the full root search (the march was unsure: a grazing ray)',
  classic: 'the closed-form classic solver (solver=classic)',
};

const SIDES = {
  left: 'left of the divider, where the classic solver draws',
  right: 'right of the divider, where the robust solver draws',
} as const;

/** The light of a hit in words: the factors, then lit, in shadow or facing away. */
function lightWords(light: NonNullable<RayInspection['light']>): string {
  const terms = `ambient ${formatNumber(light.ambient, 3)}, diffuse ${formatNumber(light.diffuse, 3)}, highlight ${formatNumber(light.highlight, 3)}`;
  const state = light.facingAway ? 'facing away from the light' : light.inShadow ? 'in shadow' : 'lit';
  return `${terms}; ${state}`;
}

/** The details of a hit as [term, text] rows; a miss has only its reason and the solver. */
export function detailRows(inspection: RayInspection): [string, string][] {
  const rows: [string, string][] = [];
  const { point, normal, angles, uv, texel, light } = inspection;
  if (inspection.hit && inspection.t !== null) rows.push(['t', formatNumber(inspection.t, 7)]);
  if (point) {
    rows.push(['point (object)', formatList(point.object)]);
    rows.push(['point (world)', formatList(point.world)]);
  }
  if (normal) rows.push(['normal (world)', formatList(normal, 4)]);
  if (angles) rows.push(['(φ, θ)', `(${degrees(angles.phi)}, ${degrees(angles.theta)})`]);
  if (uv) rows.push(['(u, v)', formatList(uv, 4)]);
  if (texel) {
    const [w, h] = texel.size;
    rows.push(['texel', `${formatList(texel.coordinate, 5)} of ${w} × ${h}`]);
  }
  if (light) rows.push(['light', lightWords(light)]);
  if (inspection.antialiased) {
    rows.push([
      'anti-aliased',
      `the shown colour blends ${AA_RAYS} rays through the pixel; these values are its centre ray's`,
    ]);
  }
  if (!inspection.hit && inspection.miss) rows.push(['miss', missWords(inspection.miss)]);
  rows.push(['decided by', SOLVED_BY[inspection.solvedBy]]);
  if (inspection.side) rows.push(['split picture', SIDES[inspection.side]]);
  return rows;
}

/** A linear-light colour as a CSS sRGB colour (each channel clamped to [0, 1]). */
export function cssColour(linear: readonly number[]): string {
  const encode = (c: number) => {
    const v = Math.min(1, Math.max(0, c));
    return Math.round(255 * (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055));
  };
  return `rgb(${encode(linear[0] ?? 0)} ${encode(linear[1] ?? 0)} ${encode(linear[2] ?? 0)})`;
}
