// The time scrubber: the animated time as a number (seconds, following the frames while playing),
// set by dragging the track (one turn of the fastest motion, see scrub-time.ts) or by typing
// (ui/typed-field.ts's rule); a playing animation goes on from the time set. Links need nothing
// new: state() folds the pose of the moment, as it always has.

import type { AppEvents } from '../../app/app-events';
import type { SceneState } from '../../scene/state';
import { STEPS } from '../../ui/slider-scale';
import { LATEST_TIME_S, scrubSpan, timeAtTrack, trackFraction } from './scrub-time';
import { typedValueField } from './typed-slider';

export interface ScrubbedApp extends AppEvents {
  getState(): SceneState;
  animatedTime(): number;
  setAnimatedTime(seconds: number): Promise<void>;
}

/** The time as the field shows it while it moves: hundredths of a second. */
const shown = (seconds: number) => seconds.toFixed(2);

/** Builds the Time row (slider, field, note) and returns it. */
export function timeScrubber(app: ScrubbedApp, report: (error: unknown) => void): HTMLElement {
  const row = document.createElement('div');
  row.className = 'setting';
  const label = document.createElement('label');
  const slider = document.createElement('input');
  slider.type = 'range';
  slider.id = 'setting-time';
  slider.min = '0';
  slider.max = String(STEPS);
  slider.step = '1';
  label.htmlFor = slider.id;
  label.textContent = 'Time';
  const note = document.createElement('p');
  note.className = 'setting-about';
  note.id = 'setting-time-about';
  slider.setAttribute('aria-describedby', note.id);
  row.append(label, slider, note);
  const scale = { label: 'Time', min: 0, max: LATEST_TIME_S, step: 0.01, unit: 's' };
  const set = (seconds: number) => void app.setAnimatedTime(seconds).catch(report);
  const field = typedValueField(slider, scale, 0, set, { label: 'Time', min: 0, max: STEPS, step: 1 });
  // A drag keeps to the turn it started in; a key press moves on from the time it finds.
  let anchor: number | null = null;
  slider.addEventListener('pointerdown', () => (anchor = app.animatedTime()));
  for (const end of ['pointerup', 'pointercancel', 'blur'] as const)
    slider.addEventListener(end, () => (anchor = null));
  slider.addEventListener('input', () => {
    const span = scrubSpan(app.getState());
    set(timeAtTrack(anchor ?? app.animatedTime(), Number(slider.value) / STEPS, span));
  });
  const reflect = () => {
    const state = app.getState();
    const seconds = app.animatedTime();
    const span = scrubSpan(state);
    if (anchor === null) slider.value = String(Math.round(STEPS * trackFraction(seconds, span)));
    slider.setAttribute('aria-valuetext', `${shown(seconds)} s`);
    field.follow(shown(seconds));
    const still = state.spinSpeed === 0 && state.tiltSpeed === 0 && state.lightSpeed === 0;
    const about = still
      ? 'Nothing moves at these speeds: set one in Motion.'
      : `The track spans one turn of the fastest motion, ${shown(span)} s; type any time.`;
    if (note.textContent !== about) note.textContent = about;
  };
  app.on('state', reflect);
  app.on('frame', reflect);
  reflect();
  return row;
}
