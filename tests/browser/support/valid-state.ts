// The scene contract's ranges, checked on what torusApp.state() reports (URL names, value strings):
// each value one a URL may carry, and the rules between them (1e-4·R ≤ r ≤ 3·R, eye ≠ target).
// Written from docs/scene-contract.md, not from the app's own tables, so that the two can
// disagree; its names and choices are the oracle's own (./contract-names).

import { CHOICE_NAMES, NUMBER_NAMES, PARAMETER_NAMES, SWITCH_NAMES } from './contract-names';

export type ReportedState = Readonly<Record<string, string>>;

const KNOWN = new Set(PARAMETER_NAMES);
const MAX_COORDINATE = 1e6;
const MAX_CANVAS_SIDE = 4096;

/** Finite numbers separated by commas, written as String() writes them; null if not. */
function numbers(text: string | undefined, count: number): number[] | null {
  if (text === undefined) return null;
  const parts = text.split(',');
  if (parts.length !== count || parts.some((p) => p === '' || p.trim() !== p)) return null;
  const values = parts.map(Number);
  return values.every(Number.isFinite) ? values : null;
}

/** Every way `state` breaks the contract; empty when it is valid. */
export function stateViolations(state: ReportedState): string[] {
  const found: string[] = [];
  const say = (name: string, why: string): void => {
    found.push(`${name}=${JSON.stringify(state[name]?.slice(0, 60))} ${why}`);
  };
  for (const name of Object.keys(state)) if (!KNOWN.has(name)) say(name, 'is not a parameter of the contract');
  for (const name of NUMBER_NAMES) if (!numbers(state[name], 1)) say(name, 'is not a finite number');
  const [R = NaN] = numbers(state.R, 1) ?? [];
  const [r = NaN] = numbers(state.r, 1) ?? [];
  if (!(R >= 1e-4 && R <= 1e4)) say('R', 'is outside [1e-4, 1e4]');
  if (!(r <= 3 * R && r >= 1e-4 * R)) say('r', `breaks 1e-4·R ≤ r ≤ 3·R with R=${R}`);
  const [fov = NaN] = numbers(state.fov, 1) ?? [];
  if (!(fov >= 0.01 && fov <= 170)) say('fov', 'is outside [0.01, 170]');
  for (const name of ['spinSpeed', 'tiltSpeed', 'lightSpeed']) {
    const [speed = NaN] = numbers(state[name], 1) ?? [];
    if (!(Math.abs(speed) <= 3600)) say(name, 'is outside [-3600, 3600]');
  }
  const [shininess = NaN] = numbers(state.shininess, 1) ?? [];
  if (!(shininess >= 1 && shininess <= 1000)) say('shininess', 'is outside [1, 1000]');
  const [split = NaN] = numbers(state.split, 1) ?? [];
  if (!(split >= 0 && split <= 1)) say('split', 'is outside [0, 1]');
  const eye = numbers(state.eye, 3);
  const target = numbers(state.target, 3);
  for (const [name, point] of [
    ['eye', eye],
    ['target', target],
  ] as const) {
    if (!point) say(name, 'is not three finite numbers');
    else if (point.some((v) => Math.abs(v) > MAX_COORDINATE)) say(name, `has a coordinate beyond ±${MAX_COORDINATE}`);
  }
  if (eye && target && eye.every((v, k) => v === target[k])) say('eye', 'equals target');
  const light = numbers(state.light, 2);
  if (!light) say('light', 'is not two finite numbers');
  else if (Math.abs(light[1] ?? NaN) > 90) say('light', 'has an elevation outside [-90, 90]');
  for (const [name, allowed] of Object.entries(CHOICE_NAMES)) {
    if (!allowed.includes(state[name] ?? '')) say(name, `is not one of ${allowed.join(', ')}`);
  }
  for (const name of SWITCH_NAMES) if (state[name] !== '0' && state[name] !== '1') say(name, "is not '0' or '1'");
  if (state.size !== undefined) {
    const match = /^(\d+)x(\d+)$/.exec(state.size);
    const sides = match ? [Number(match[1]), Number(match[2])] : [];
    if (sides.length !== 2 || sides.some((side) => side < 1 || side > MAX_CANVAS_SIDE))
      say('size', `is not WxH with 1 ≤ W, H ≤ ${MAX_CANVAS_SIDE}`);
  }
  return found;
}

/** The drawing-buffer size the state fixes, or null when the canvas fills its area. */
export function fixedSize(state: ReportedState): { width: number; height: number } | null {
  const match = /^(\d+)x(\d+)$/.exec(state.size ?? '');
  return match ? { width: Number(match[1]), height: Number(match[2]) } : null;
}
