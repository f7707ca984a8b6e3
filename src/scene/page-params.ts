// Parameters of the page, outside the scene state: the inspector's place in a link, `inspect=fx,fy`,
// fractions (0 to 1) of the canvas's width and height, `embed=1`, the picture alone for an
// iframe, and `ahead=0`, which builds nothing ahead in idle time (app/build-ahead.ts); read with
// the contract's rules (Number() of the trimmed text). torusApp.state() leaves them out; the
// address carries them, Copy link the inspector's while it is open. Converts between a fraction
// and the drawing-buffer pixel it falls in.

export type Fraction = readonly [fx: number, fy: number];

export const INSPECT_PARAM = 'inspect';
export const EMBED_PARAM = 'embed';
export const AHEAD_PARAM = 'ahead';

/** Names the scene's parser leaves to the page: never warned about as unknown, never in state(). */
export const PAGE_PARAM_NAMES: readonly string[] = [INSPECT_PARAM, EMBED_PARAM, AHEAD_PARAM];

/** A switch's value (`embed=`, `ahead=`): true for 1, false for 0, a reason for anything else. */
export function parsePageSwitch(text: string): boolean | string {
  const value = text.trim() === '' ? Number.NaN : Number(text.trim());
  return value === 1 || (value === 0 ? false : 'must be 1 or 0');
}

/** Digits a link keeps: a step of 1e-4 is finer than half a pixel of a 4096-pixel side. */
const DIGITS = 4;

export type ParsedFraction = { ok: true; fraction: Fraction } | { ok: false; reason: string };

export function parseFraction(text: string): ParsedFraction {
  const parts = text.split(',');
  const values = parts.map((part) => (part.trim() === '' ? Number.NaN : Number(part.trim())));
  if (parts.length !== 2 || values.some((v) => !Number.isFinite(v))) {
    return { ok: false, reason: 'must be two numbers, fx,fy' };
  }
  const [fx = 0, fy = 0] = values;
  if (fx < 0 || fx > 1 || fy < 0 || fy > 1) return { ok: false, reason: 'must be two fractions from 0 to 1' };
  return { ok: true, fraction: [fx, fy] };
}

export const formatFraction = ([fx, fy]: Fraction): string =>
  `${Number(fx.toFixed(DIGITS))},${Number(fy.toFixed(DIGITS))}`;

/** The drawing-buffer pixel that the fraction falls in (1 itself falls in the last pixel). */
export function pixelAt([fx, fy]: Fraction, width: number, height: number): [number, number] {
  const at = (f: number, size: number) => Math.min(size - 1, Math.max(0, Math.floor(f * size)));
  return [at(fx, width), at(fy, height)];
}

/** The fraction of a pixel's centre. */
export const fractionOf = ([x, y]: readonly [number, number], width: number, height: number): Fraction => [
  (x + 0.5) / width,
  (y + 0.5) / height,
];

/** The page parameters a link carries for the inspector: `inspect=` with a fraction, none without. */
export function fractionParams(fraction: Fraction | null): Record<string, string> {
  return fraction ? { [INSPECT_PARAM]: formatFraction(fraction) } : {};
}
