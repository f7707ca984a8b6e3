// "Save video": one turn of the spin at the size, frame rate, quality and format chosen, with a
// progress bar and Cancel. The size is a typed field (typed-field.ts): the note under the button
// follows it as it is typed, and says beforehand when there is no turn or no encoder. The recorder
// (recording.ts, the encoder, the muxer) loads on the first save; its progress and outcome arrive
// as typed events, for the status line and `onEvent`. No GPU calls here.

import type { AppEvents } from '../../app/app-events';
import type { ImageSeries } from '../../app/offscreen-pictures';
import { planTurn, type TurnFrames } from './turn-frames';
import type { SceneState } from '../../scene/state';
import { TypedField } from '../../ui/typed-field';
import { checkVideoSize, type VideoSizeValue } from './size';
import { failed, type VideoEvent, type VideoListener } from './events';

export interface VideoApp extends AppEvents {
  getState(): SceneState;
  readonly scene: { readonly maxImageSize: number; imageSeries(width: number, height: number): ImageSeries };
}

export interface VideoElements {
  readonly size: HTMLInputElement;
  /** Under the size field: why a typed size cannot be used, and one that can. */
  readonly sizeProblem: HTMLElement;
  readonly fps: HTMLSelectElement;
  readonly quality: HTMLSelectElement;
  readonly format: HTMLSelectElement;
  readonly save: HTMLButtonElement;
  readonly progress: HTMLProgressElement;
  readonly cancel: HTMLButtonElement;
  /** What the next video will be, or why there is none; describes the button. */
  readonly note: HTMLElement;
  /** Progress and the outcome of the last video, in words (hidden; the notices show them). */
  readonly status: HTMLElement;
}

/** What the note says of a turn that can be recorded, at `size` where one is given. */
export function describeTurn(frames: TurnFrames, size?: VideoSizeValue): string {
  const at = size ? ` at ${size.width} × ${size.height}` : '';
  const turn = `One turn${at}: ${frames.count} frames, ${frames.turnSeconds.toFixed(2)} s`;
  if (frames.openMotions.length === 0) return `${turn}; the video loops.`;
  const [what, are, they] =
    frames.openMotions.length === 1
      ? [`The ${frames.openMotions[0]}`, 'moves and is', 'it']
      : ['The tilt and the light', 'move and are', 'they'];
  return `${turn}. ${what} also ${are} not back where ${they} started after one turn, so the loop jumps.`;
}

/** Binds the controls; `onEvent` hears each event of a recording (the page shows them as notices). */
export function bindVideoControls(elements: VideoElements, app: VideoApp, onEvent: VideoListener): void {
  const { size, fps, quality, format, save, progress, cancel, note, status } = elements;
  const encoderMissing = typeof VideoEncoder === 'undefined';
  let recording: AbortController | null = null;

  const plan = () => planTurn(app.getState(), Number(fps.value));
  const reflect = (): void => {
    const turn = plan();
    const typed = sizeField.checked;
    if (encoderMissing)
      note.textContent = 'Saving video needs WebCodecs, which this browser lacks; Save PNG still works.';
    else if (!turn.ok) note.textContent = turn.reason;
    else if (!typed.ok) note.textContent = 'Save video waits for a size it can use (see above).';
    else note.textContent = describeTurn(turn.frames, typed.value);
    save.disabled = recording !== null || encoderMissing || !turn.ok || !typed.ok;
  };
  const sizeField = new TypedField(size, elements.sizeProblem, {
    check: (text) => checkVideoSize(text, app.scene.maxImageSize),
    apply: reflect,
  });
  sizeField.onCheck(reflect);
  const setBusy = (busy: AbortController | null): void => {
    recording = busy;
    for (const input of [size, fps, quality, format]) input.disabled = busy !== null;
    progress.hidden = busy === null;
    cancel.hidden = busy === null;
    progress.value = 0;
    reflect();
  };

  const report = (event: VideoEvent): void => {
    status.textContent = event.message;
    if (event.kind === 'progress') progress.value = event.done;
    onEvent(event);
  };

  const record = async (): Promise<void> => {
    const turn = plan();
    const typed = sizeField.checked;
    if (!turn.ok || !typed.ok) {
      report({ kind: 'failed', message: turn.ok ? 'The video size cannot be used.' : turn.reason });
      return;
    }
    const controller = new AbortController();
    setBusy(controller);
    report({ kind: 'progress', message: 'Preparing the video…', done: 0 });
    try {
      const { recordVideo } = await import('./recording');
      const choices = {
        size: `${typed.value.width}x${typed.value.height}`,
        quality: quality.value,
        format: format.value,
      };
      await recordVideo(app.scene, turn.frames, choices, report, controller.signal);
    } catch (error) {
      report(failed('The video recorder could not be loaded', error));
    } finally {
      setBusy(null);
    }
  };

  save.addEventListener('click', () => void record());
  cancel.addEventListener('click', () => recording?.abort());
  fps.addEventListener('change', reflect);
  app.on('state', () => reflect());
  reflect();
}
