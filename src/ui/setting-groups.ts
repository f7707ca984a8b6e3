// The settings panel's controls, group by group. Size R grows the torus in a fixed view (a refitted
// view would hide it), and the camera Size R fixed backs off just enough to keep a torus that was
// in the picture in it (size-camera.ts); the tube slider covers the whole family the accuracy suite
// verifies (ring, horn and spindle tori), marks the horn torus and is finest next to it, and a
// fitted view refits to it by itself; the cut opens the tube; the filter menu says what each mode
// does and costs.

import {
  DEFAULT_MINOR_RATIO,
  FILTERS,
  LIGHT_FRAMES,
  MAX_MINOR_RATIO,
  MIN_MINOR_RATIO,
  SHININESS_RANGE,
  SOLVERS,
  SPIN_AXES,
  VIEWS,
  wrapDegrees,
} from '../scene/state';
import type { Filter, SceneState } from '../scene/state';
import type { Common, RangeSetting, SettingGroup, SwitchSetting } from './settings-spec';
import { backedOffEye, SizeCamera } from './size-camera';

/** r/R the sliders allow: the whole family, the range the accuracy suite holds to 0 wrong pixels. */
export const RATIO_RANGE = [MIN_MINOR_RATIO, MAX_MINOR_RATIO] as const;
/** The tube slider's marked value: r = R, the horn torus, between the ring and the spindle tori. */
export const HORN_RATIO = 1;

/** r/R in words: four decimals where three would hide it (thin tubes, next to the horn torus). */
export function formatRatio(ratio: number): string {
  if (ratio === HORN_RATIO) return '1 (horn)';
  const fine = ratio < 0.01 || Math.abs(ratio - HORN_RATIO) < 0.01;
  return ratio.toFixed(fine ? 4 : 3);
}

const DEG = '°';

/** The page's one panel: the eye its Size R slider fixed. */
const sizeCamera = new SizeCamera();

/** Views that show the light: the shaded picture and the shadow mask. */
const lit = (s: SceneState) => s.view === 'shaded' || s.view === 'shadow';
const shaded = (s: SceneState) => s.view === 'shaded';

/** What each filter does and costs: frame times against Nearest, measured on a software GPU (docs/results/2026-12-17-ux.md). */
export const FILTER_NOTES: Record<Filter, { label: string; what: string }> = {
  nearest: {
    label: 'Nearest (sharp)',
    what: 'Each texel a hard square, so edges are stair-stepped up close. Cheapest; choose Linear to smooth them.',
  },
  linear: {
    label: 'Linear (smooth)',
    what: 'Blends the four nearest texels: smooth edges where the pattern is magnified (zoom in: from the default distance the change is slight). About the cost of Nearest.',
  },
  trilinear: {
    label: 'Trilinear',
    what: 'Also blends between mipmap levels, so a far or turning pattern does not shimmer. 1.1–1.3× the frame time.',
  },
  anisotropic: {
    label: 'Anisotropic',
    what: "Up to 16 samples along each pixel's footprint: sharp at grazing angles too. About twice the frame time.",
  },
};

const speed = (id: string, label: string, key: 'spinSpeed' | 'tiltSpeed' | 'lightSpeed'): RangeSetting => ({
  kind: 'range',
  id,
  label,
  min: -180,
  max: 180,
  step: 1,
  unit: `${DEG}/s`,
  digits: 0,
  read: (s) => s[key],
  write: (v) => ({ [key]: String(v) }),
});

type Flag = 'specular' | 'shadows' | 'aa' | 'stats' | 'cut' | 'compare';
const toggle = (id: string, label: string, key: Flag, note?: Common['note']): SwitchSetting => ({
  kind: 'switch',
  id,
  label,
  note,
  read: (s) => s[key],
  write: (on) => ({ [key]: on ? '1' : '0' }),
});

const choices = (list: readonly string[], labels: Record<string, string> = {}) =>
  list.map((value) => ({ value, label: labels[value] ?? value }));

export const SETTING_GROUPS: readonly SettingGroup[] = [
  {
    legend: 'Shape',
    settings: [
      {
        kind: 'range',
        id: 'major-radius',
        label: 'Size R',
        min: 0.1,
        max: 10,
        log: true,
        middle: 1,
        digits: 2,
        read: (s) => s.majorRadius,
        // The camera stays where it is, so the torus visibly grows or shrinks.
        write: (v, { state, eye }) => ({
          R: String(v),
          r: String(v * (state.minorRadius / state.majorRadius)),
          eye: sizeCamera.fix(eye.join(',')),
        }),
      },
      {
        kind: 'range',
        id: 'tube-ratio',
        label: 'Tube r/R',
        min: RATIO_RANGE[0],
        max: RATIO_RANGE[1],
        log: true,
        middle: DEFAULT_MINOR_RATIO,
        mark: HORN_RATIO,
        digits: 3,
        format: formatRatio,
        read: (s) => s.minorRadius / s.majorRadius,
        write: (v, { state, eye, aspect }) => {
          const { majorRadius: R, minorRadius: r } = state;
          const tube = { r: String(v * R) };
          if (!sizeCamera.owns(state.eye)) return tube;
          const backed = backedOffEye(eye, state.target, state.fov, aspect, R + r, R + v * R);
          return backed ? { ...tube, eye: sizeCamera.fix(backed.join(',')) } : tube;
        },
      },
      toggle('cut', 'Cut open', 'cut'),
    ],
  },
  {
    legend: 'Motion',
    note: (s) => (s.animate ? null : 'Paused: the speeds show once you press Play.'),
    settings: [
      speed('spin-speed', 'Spin', 'spinSpeed'),
      {
        kind: 'choice',
        id: 'spin-axis',
        label: 'Spin about',
        options: choices(SPIN_AXES, { torus: 'its own axis', world: 'the vertical' }),
        read: (s) => s.spinAxis,
        write: (v) => ({ spinAxis: v }),
      },
      speed('tilt-speed', 'Tilt', 'tiltSpeed'),
      speed('light-speed', 'Light turn', 'lightSpeed'),
    ],
  },
  {
    legend: 'Light',
    note: (s) => (lit(s) ? null : `The ${s.view} view shows no lighting; choose View: shaded.`),
    settings: [
      {
        kind: 'range',
        id: 'light-azimuth',
        label: 'Azimuth',
        min: -180,
        max: 180,
        step: 1,
        unit: DEG,
        digits: 0,
        // −180 and 180 are the same direction: the one set stays on the slider.
        read: (s) => (Math.abs(s.light[0]) <= 180 ? s.light[0] : wrapDegrees(s.light[0])),
        write: (v, { state }) => ({ light: `${v},${state.light[1]}` }),
      },
      {
        kind: 'range',
        id: 'light-elevation',
        label: 'Elevation',
        min: -90,
        max: 90,
        step: 1,
        unit: DEG,
        digits: 0,
        read: (s) => s.light[1],
        write: (v, { state }) => ({ light: `${state.light[0]},${v}` }),
      },
      {
        kind: 'choice',
        id: 'light-frame',
        label: 'Light moves with',
        options: choices(LIGHT_FRAMES, { object: 'the torus', world: 'the world' }),
        read: (s) => s.lightFrame,
        write: (v) => ({ lightFrame: v }),
      },
      toggle('specular', 'Highlights', 'specular', (s) =>
        shaded(s) ? null : 'Only the shaded view shows highlights.',
      ),
      {
        kind: 'range',
        id: 'shininess',
        label: 'Shininess',
        min: SHININESS_RANGE[0],
        max: SHININESS_RANGE[1],
        log: true,
        digits: 0,
        note: (s) => (s.specular ? null : 'No effect while Highlights are off.'),
        read: (s) => s.shininess,
        write: (v) => ({ shininess: String(Math.round(v)) }),
      },
      toggle('shadows', 'Shadows', 'shadows', (s) => (shaded(s) ? null : 'Only the shaded view shows shadows.')),
    ],
  },
  {
    legend: 'Picture',
    settings: [
      {
        kind: 'choice',
        id: 'view',
        label: 'View',
        options: choices(VIEWS),
        read: (s) => s.view,
        write: (v) => ({ view: v }),
      },
      {
        kind: 'choice',
        id: 'filter',
        label: 'Filtering',
        options: FILTERS.map((value) => ({ value, label: FILTER_NOTES[value].label })),
        describe: (v) => FILTER_NOTES[v as Filter]?.what ?? '',
        note: (s) =>
          !s.texture
            ? 'No effect while the texture is off.'
            : shaded(s)
              ? null
              : 'Only the shaded view shows the texture.',
        read: (s) => s.filter,
        write: (v) => ({ filter: v }),
      },
      toggle('aa', 'Anti-aliasing', 'aa', (s) =>
        s.view === 'shaded' || s.view === 'mask' ? null : 'Debug views trace one ray per pixel centre.',
      ),
      {
        kind: 'choice',
        id: 'solver',
        label: 'Solver',
        options: choices(SOLVERS, { robust: 'Robust (ours)', classic: 'Classic' }),
        note: (s) => (s.compare ? 'Compare draws both: classic left, robust right.' : null),
        read: (s) => s.solver,
        write: (v) => ({ solver: v }),
      },
      toggle('compare', 'Compare solvers', 'compare'),
      toggle('stats', 'Frame time', 'stats'),
    ],
  },
];
