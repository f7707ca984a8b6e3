// One press of "Save video": reads the size, records the turn with progress, saves the file and
// says how it went, or why there is none, as typed events. Loaded with the recorder on the first
// save, so that the first frame's script stays as small as it was.

import type { VideoFormatName, VideoQuality } from './codecs';
import { failed, type VideoListener } from './events';
import { VideoCancelled, recordTurn, type VideoSource } from './export';
import type { TurnFrames } from './turn-frames';
import { parseVideoSize } from './size';

export interface VideoChoices {
  readonly size: string;
  readonly quality: string;
  readonly format: string;
}

export interface RecordingApp extends VideoSource {
  readonly maxImageSize: number;
}

/** Records one video as chosen; progress and every outcome, cancelled or failed included, go to `report`. */
export async function recordVideo(
  app: RecordingApp,
  frames: TurnFrames,
  choices: VideoChoices,
  report: VideoListener,
  signal: AbortSignal,
): Promise<void> {
  const size = parseVideoSize(choices.size, app.maxImageSize);
  if (!size.ok) {
    report({ kind: 'failed', message: size.reason });
    return;
  }
  const started = performance.now();
  const request = {
    width: size.width,
    height: size.height,
    fps: frames.fps,
    quality: choices.quality as VideoQuality,
    format: choices.format as VideoFormatName | 'auto',
  };
  const onFrame = (done: number) =>
    report({ kind: 'progress', message: `Recording frame ${done} of ${frames.count}…`, done: done / frames.count });
  try {
    const video = await recordTurn(app, request, frames, onFrame, signal);
    download(video.file, video.fileName);
    const took = ((performance.now() - started) / 1000).toFixed(1);
    const kilobytes = Math.max(1, Math.round(video.file.size / 1024));
    const message = `Saved ${video.fileName}: ${video.format.label}, ${video.frames} frames, ${kilobytes} KB, in ${took} s.`;
    report({ kind: 'saved', message });
  } catch (error) {
    report(
      error instanceof VideoCancelled
        ? { kind: 'cancelled', message: 'Video cancelled; nothing was saved.' }
        : failed('The video could not be made', error),
    );
  }
}

function download(file: Blob, name: string): void {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(file);
  link.download = name;
  link.click();
  // The download has its own reference to the file by then.
  setTimeout(() => URL.revokeObjectURL(link.href), 60_000);
}
