// URL parameters of the scene contract: parsing with the contract's rules (Number() of the trimmed
// text, first occurrence wins, bad values ignored with a warning) and formatting back to strings.
// One table defines every parameter with its reading rules; `applyParams` also serves
// `torusApp.set()`.

import { PAGE_PARAM_NAMES } from './page-params';
import type { Vec3 } from '../math/vec3';
import {
  DEFAULT_MINOR_RATIO,
  DEFAULT_STATE,
  FILTERS,
  LIGHT_FRAMES,
  MAX_CANVAS_SIZE,
  MAX_COORDINATE,
  MAX_MINOR_RATIO,
  MIN_MINOR_RATIO,
  OLDER_LINK_DEFAULTS,
  SHININESS_RANGE,
  SPIN_AXES,
  SPEED_LIMIT,
  SOLVERS,
  VIEWS,
  type CanvasSize,
  type SceneState,
} from './state';

type Parsed<T> = { ok: true; value: T } | { ok: false; reason: string };

interface ParamSpec<K extends keyof SceneState> {
  readonly key: K;
  parse(text: string): Parsed<SceneState[K]>;
  format(value: SceneState[K]): string | null;
}

const ok = <T>(value: T): Parsed<T> => ({ ok: true, value });
const fail = <T>(reason: string): Parsed<T> => ({ ok: false, reason });

function parseNumber(text: string): Parsed<number> {
  const trimmed = text.trim();
  if (trimmed === '') return fail('is empty');
  const value = Number(trimmed);
  return Number.isFinite(value) ? ok(value) : fail('is not a finite number');
}

function numberIn(min: number, max: number, options: { maxExclusive?: boolean } = {}) {
  return (text: string): Parsed<number> => {
    const parsed = parseNumber(text);
    if (!parsed.ok) return parsed;
    const v = parsed.value;
    const aboveMax = options.maxExclusive ? v >= max : v > max;
    if (v < min || aboveMax) return fail(`is outside [${min}, ${max}${options.maxExclusive ? ')' : ']'}`);
    return parsed;
  };
}

function parseList(text: string, count: number): Parsed<number[]> {
  const parts = text.split(',');
  if (parts.length !== count) return fail(`needs ${count} comma-separated numbers`);
  const values: number[] = [];
  for (const part of parts) {
    const parsed = parseNumber(part);
    if (!parsed.ok) return parsed;
    values.push(parsed.value);
  }
  return ok(values);
}

function parsePoint(text: string): Parsed<Vec3> {
  const parsed = parseList(text, 3);
  if (!parsed.ok) return parsed;
  if (parsed.value.some((v) => Math.abs(v) > MAX_COORDINATE)) return fail(`has a coordinate beyond ±${MAX_COORDINATE}`);
  const [x = 0, y = 0, z = 0] = parsed.value;
  return ok([x, y, z]);
}

function parseLight(text: string): Parsed<readonly [number, number]> {
  const parsed = parseList(text, 2);
  if (!parsed.ok) return parsed;
  const [azimuth = 0, elevation = 0] = parsed.value;
  if (elevation < -90 || elevation > 90) return fail('has an elevation outside [-90, 90]');
  return ok([azimuth, elevation]);
}

function parseSwitch(text: string): Parsed<boolean> {
  const parsed = parseNumber(text);
  if (!parsed.ok) return parsed;
  if (parsed.value === 1) return ok(true);
  if (parsed.value === 0) return ok(false);
  return fail('must be 0 or 1');
}

function parseChoice<T extends string>(choices: readonly T[]) {
  return (text: string): Parsed<T> => {
    const trimmed = text.trim();
    const found = choices.find((c) => c === trimmed);
    return found === undefined ? fail(`must be one of ${choices.join(', ')}`) : ok(found);
  };
}

function parsePattern(text: string): Parsed<string> {
  const trimmed = text.trim();
  return /^[a-z][a-z0-9-]{0,63}$/.test(trimmed) ? ok(trimmed) : fail('is not a pattern name');
}

function parseSize(text: string): Parsed<CanvasSize | null> {
  const match = /^(\d+)x(\d+)$/.exec(text.trim());
  if (!match) return fail('must be WxH, e.g. 256x256');
  const width = Number(match[1]);
  const height = Number(match[2]);
  if (width < 1 || height < 1 || width > MAX_CANVAS_SIZE || height > MAX_CANVAS_SIZE) {
    return fail(`must have 1 ≤ W, H ≤ ${MAX_CANVAS_SIZE}`);
  }
  return ok({ width, height });
}

const formatNumber = (v: number): string => String(v);
const formatList = (v: readonly number[]): string => v.map(formatNumber).join(',');
const formatSwitch = (v: boolean): string => (v ? '1' : '0');
const formatText = (v: string): string => v;

function spec<K extends keyof SceneState>(s: ParamSpec<K>): ParamSpec<K> {
  return s;
}

/** URL name → parameter. Names are case-sensitive, as in the contract. */
const PARAMS = {
  R: spec({ key: 'majorRadius', parse: numberIn(1e-4, 1e4), format: formatNumber }),
  r: spec({ key: 'minorRadius', parse: numberIn(0, MAX_MINOR_RATIO * 1e4), format: formatNumber }),
  eye: spec({ key: 'eye', parse: parsePoint, format: (v) => (v ? formatList(v) : null) }),
  target: spec({ key: 'target', parse: parsePoint, format: formatList }),
  fov: spec({ key: 'fov', parse: numberIn(0.01, 170), format: formatNumber }),
  tilt: spec({ key: 'tilt', parse: parseNumber, format: formatNumber }),
  spin: spec({ key: 'spin', parse: parseNumber, format: formatNumber }),
  spinAxis: spec({ key: 'spinAxis', parse: parseChoice(SPIN_AXES), format: formatText }),
  light: spec({ key: 'light', parse: parseLight, format: formatList }),
  lightFrame: spec({ key: 'lightFrame', parse: parseChoice(LIGHT_FRAMES), format: formatText }),
  pattern: spec({ key: 'pattern', parse: parsePattern, format: formatText }),
  texture: spec({ key: 'texture', parse: parseSwitch, format: formatSwitch }),
  view: spec({ key: 'view', parse: parseChoice(VIEWS), format: formatText }),
  aa: spec({ key: 'aa', parse: parseSwitch, format: formatSwitch }),
  filter: spec({ key: 'filter', parse: parseChoice(FILTERS), format: formatText }),
  size: spec({ key: 'size', parse: parseSize, format: (v) => (v ? `${v.width}x${v.height}` : null) }),
  animate: spec({ key: 'animate', parse: parseSwitch, format: formatSwitch }),
  spinSpeed: spec({ key: 'spinSpeed', parse: numberIn(-SPEED_LIMIT, SPEED_LIMIT), format: formatNumber }),
  tiltSpeed: spec({ key: 'tiltSpeed', parse: numberIn(-SPEED_LIMIT, SPEED_LIMIT), format: formatNumber }),
  lightSpeed: spec({ key: 'lightSpeed', parse: numberIn(-SPEED_LIMIT, SPEED_LIMIT), format: formatNumber }),
  solver: spec({ key: 'solver', parse: parseChoice(SOLVERS), format: formatText }),
  stats: spec({ key: 'stats', parse: parseSwitch, format: formatSwitch }),
  specular: spec({ key: 'specular', parse: parseSwitch, format: formatSwitch }),
  shininess: spec({ key: 'shininess', parse: numberIn(...SHININESS_RANGE), format: formatNumber }),
  shadows: spec({ key: 'shadows', parse: parseSwitch, format: formatSwitch }),
  cut: spec({ key: 'cut', parse: parseSwitch, format: formatSwitch }),
  compare: spec({ key: 'compare', parse: parseSwitch, format: formatSwitch }),
  split: spec({ key: 'split', parse: numberIn(0, 1), format: formatNumber }),
} as const;

export type ParamName = keyof typeof PARAMS;
export const PARAM_NAMES = Object.keys(PARAMS) as ParamName[];

export type ParamInput = Readonly<Record<string, unknown>>;

/** A value that was not used, and what is used instead. */
export interface ParamWarning {
  /** The parameter's name as given (it may be no parameter at all). */
  readonly name: string;
  /** The value as given, as text; null for a value that is not text or a number. */
  readonly value: string | null;
  /** Why it was not used, as the end of a sentence: "is not a finite number". */
  readonly reason: string;
  /** What is used instead, in words or as URL text; null for nothing (an unknown name). */
  readonly using: string | null;
  /** The whole story in one line, for the console. */
  readonly message: string;
  /** A later occurrence of a name given before (the first one counts). */
  readonly repeat?: true;
}

export interface ApplyResult {
  readonly state: SceneState;
  readonly warnings: ParamWarning[];
}

function isParamName(name: string): name is ParamName {
  return Object.prototype.hasOwnProperty.call(PARAMS, name);
}

/** Text of a value handed to `set()`: strings as they are, finite numbers through String(). */
function inputText(value: unknown): string | null {
  if (typeof value === 'string') return value;
  if (typeof value === 'number' || typeof value === 'boolean')
    return String(value === true ? 1 : value === false ? 0 : value);
  if (Array.isArray(value) && value.every((v) => typeof v === 'number')) return value.join(',');
  return null;
}

function describe(text: string): string {
  const shown = text.length > 40 ? `${text.slice(0, 40)}…` : text;
  return JSON.stringify(shown);
}

/** A warning about `name`, its console line built from the other parts. */
export function paramWarning(name: string, value: string | null, reason: string, using: string | null): ParamWarning {
  const given = value === null ? describe(name) : `${name}=${describe(value)}`;
  const message = `Ignored ${given}: it ${reason}${using === null ? '' : `; using ${using}`}.`;
  return { name, value, reason, using, message };
}

/**
 * Applies named values on top of `base`. Bad values are skipped with a warning; afterwards the
 * cross-parameter rules hold: `1e-4·R ≤ r ≤ 3·R` (else `r` falls back), `eye ≠ target` (else both
 * fall back).
 */
export function applyParams(base: SceneState, input: Iterable<readonly [string, unknown]>): ApplyResult {
  const warnings: ParamWarning[] = [];
  const next: Record<string, unknown> = { ...base };
  const seen = new Map<string, unknown>();
  for (const [name, raw] of input) {
    if (seen.has(name)) {
      // A repeated scene parameter is named, so that the value the user meant is not lost silently.
      if (isParamName(name)) warnings.push(repeatWarning(name, inputText(raw), inputText(seen.get(name))));
      continue;
    }
    seen.set(name, raw);
    if (PAGE_PARAM_NAMES.includes(name)) continue;
    if (!isParamName(name)) {
      warnings.push(paramWarning(name, null, 'is no parameter of this page (names are case-sensitive)', null));
      continue;
    }
    const text = inputText(raw);
    const parsed =
      text === null ? fail<never>('has an unsupported type') : (PARAMS[name].parse(text) as Parsed<unknown>);
    if (!parsed.ok) {
      warnings.push(paramWarning(name, text, parsed.reason, formatParam(name, base) ?? 'the default'));
      continue;
    }
    next[PARAMS[name].key] = parsed.value;
  }
  const state = next as unknown as SceneState;
  return { state: enforceInvariants(state, base, warnings), warnings };
}

/** A second value of `name` in one query: the first one counts. */
function repeatWarning(name: ParamName, value: string | null, first: string | null): ParamWarning {
  const firstShown = first !== null && /^[\w .,+-]{1,40}$/.test(first) ? ` (${first})` : '';
  return { ...paramWarning(name, value, `repeats ${name}; the first one${firstShown} counts`, null), repeat: true };
}

function enforceInvariants(state: SceneState, base: SceneState, warnings: ParamWarning[]): SceneState {
  let result = state;
  const R = result.majorRadius;
  const r = result.minorRadius;
  if (!validMinor(r, R)) {
    const fallback = validMinor(base.minorRadius, R) ? base.minorRadius : DEFAULT_MINOR_RATIO * R;
    const reason = `must satisfy ${MIN_MINOR_RATIO}·R ≤ r ≤ ${MAX_MINOR_RATIO}·R with R=${R}`;
    warnings.push(paramWarning('r', String(r), reason, String(fallback)));
    result = { ...result, minorRadius: fallback };
  }
  const eye = result.eye;
  const target = result.target;
  if (eye && eye[0] === target[0] && eye[1] === target[1] && eye[2] === target[2]) {
    warnings.push(paramWarning('eye', eye.join(','), 'equals the target', 'the default view'));
    result = { ...result, eye: DEFAULT_STATE.eye, target: DEFAULT_STATE.target };
  }
  return result;
}

function validMinor(r: number, R: number): boolean {
  return r <= MAX_MINOR_RATIO * R && r >= MIN_MINOR_RATIO * R;
}

/**
 * Parses a query string (`?R=1&r=0.3`); the first occurrence of a name counts. A non-empty query
 * without `spinAxis` was written before it existed: what it left out means the defaults of then.
 */
export function parseQuery(query: string, base: SceneState = DEFAULT_STATE): ApplyResult {
  const params = new URLSearchParams(query);
  const older = params.size > 0 && !params.has('spinAxis');
  return applyParams(older ? { ...base, ...OLDER_LINK_DEFAULTS } : base, params.entries());
}

export function formatParam(name: ParamName, state: SceneState): string | null {
  const p = PARAMS[name] as ParamSpec<keyof SceneState>;
  return p.format(state[p.key]);
}

/** Every parameter of `state` as URL value strings (parameters with no value are left out). */
export function formatState(state: SceneState): Record<string, string> {
  const out: Record<string, string> = {};
  for (const name of PARAM_NAMES) {
    const text = formatParam(name, state);
    if (text !== null) out[name] = text;
  }
  return out;
}

/**
 * A query string of every parameter of `state` that has a value, so that a later change of a
 * default never changes what the link shows (a fitted camera and a page-filling canvas have none).
 */
export function formatQuery(state: SceneState): string {
  return new URLSearchParams(formatState(state)).toString();
}
