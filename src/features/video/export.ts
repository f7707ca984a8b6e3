// Records one turn of the spin as a video: each frame rendered off screen at its animated time,
// encoded with WebCodecs and muxed by mediabunny into WebM or MP4, streamed into Blob parts as it
// goes. Loaded only when a video is first saved (its own chunk, with mediabunny).

import {
  EncodedPacket,
  EncodedVideoPacketSource,
  Mp4OutputFormat,
  Output,
  StreamTarget,
  WebMOutputFormat,
} from 'mediabunny';
import type { Pixels } from '../../gpu/canvas-readback';
import { frameEnd, frameTime, type TurnFrames } from './turn-frames';
import { BlobFile } from './blob-file';
import { chooseEncoder, type VideoFormat, type VideoRequest } from './codecs';
import type { ImageSeries } from '../../app/offscreen-pictures';

export interface VideoSource {
  imageSeries(width: number, height: number): ImageSeries;
}

export interface RecordedVideo {
  readonly file: Blob;
  readonly fileName: string;
  readonly format: VideoFormat;
  readonly frames: number;
}

/** Thrown when the recording was cancelled; nothing was saved. */
export class VideoCancelled extends Error {
  constructor() {
    super('The video was cancelled.');
  }
}

/** Frames waiting in the encoder before the next is rendered: enough to keep it busy. */
const MAX_ENCODE_QUEUE = 4;
/** A key frame every two seconds, so that players can seek. */
const KEY_FRAME_SECONDS = 2;
/** The muxer hands the Blob parts this much at a time. */
const WRITE_CHUNK_BYTES = 1 << 20;

const microseconds = (seconds: number): number => Math.round(seconds * 1e6);

/** Records `frames` of `app` as `request` asks; `onFrame` hears how many frames are encoded. */
export async function recordTurn(
  app: VideoSource,
  request: VideoRequest,
  frames: TurnFrames,
  onFrame: (done: number) => void,
  signal: AbortSignal,
): Promise<RecordedVideo> {
  const choice = await chooseEncoder(request);
  if (!choice.ok) throw new Error(choice.reason);
  const { format, config } = choice;
  const series = app.imageSeries(request.width, request.height);
  const file = new BlobFile(format.container === 'webm' ? 'video/webm' : 'video/mp4');
  const output = new Output({
    format: format.container === 'webm' ? new WebMOutputFormat() : new Mp4OutputFormat({ fastStart: 'reserve' }),
    target: new StreamTarget(file.writable, { chunked: true, chunkSize: WRITE_CHUNK_BYTES }),
  });
  const track = new EncodedVideoPacketSource(format.codec);
  output.addVideoTrack(track, { maximumPacketCount: frames.count });
  const trouble = new Trouble();
  // Packets reach the muxer one at a time, in the order the encoder emits them (decode order).
  let muxed = Promise.resolve();
  const encoder = new VideoEncoder({
    output: (chunk, meta) => {
      muxed = muxed.then(() => track.add(EncodedPacket.fromEncodedChunk(chunk), meta)).catch(trouble.report);
    },
    error: trouble.report,
  });
  try {
    await output.start();
    encoder.configure(config);
    const keyEvery = Math.max(1, Math.round(KEY_FRAME_SECONDS * frames.fps));
    for (let k = 0; k < frames.count; k++) {
      if (signal.aborted) throw new VideoCancelled();
      trouble.check();
      const pixels = await series.renderAt(frameTime(frames, k));
      encodeFrame(encoder, pixels, frames, k, k % keyEvery === 0);
      while (encoder.encodeQueueSize > MAX_ENCODE_QUEUE && !trouble.error) {
        await Promise.race([dequeued(encoder), trouble.reported]);
      }
      await muxed;
      onFrame(k + 1);
    }
    await encoder.flush();
    await muxed;
    trouble.check();
    await output.finalize();
  } catch (error) {
    if (encoder.state !== 'closed') encoder.close();
    if (output.state !== 'canceled' && output.state !== 'finalized') await output.cancel();
    throw signal.aborted ? new VideoCancelled() : error;
  } finally {
    await series.close();
  }
  if (encoder.state !== 'closed') encoder.close();
  const name = `torus-turn-${request.width}x${request.height}-${request.fps}fps-${format.codec}.${format.container}`;
  return { file: file.finish(), fileName: name, format, frames: frames.count };
}

/** Frame k: shown from k/fps for its duration (the last one until the turn ends). */
function encodeFrame(encoder: VideoEncoder, pixels: Pixels, frames: TurnFrames, k: number, keyFrame: boolean): void {
  const start = microseconds(frameTime(frames, k));
  const end = microseconds(frameEnd(frames, k));
  const frame = new VideoFrame(pixels.data, {
    format: 'RGBA',
    codedWidth: pixels.width,
    codedHeight: pixels.height,
    timestamp: start,
    duration: end - start,
    // The rendered bytes are sRGB-encoded, as on the canvas.
    colorSpace: { primaries: 'bt709', transfer: 'iec61966-2-1', matrix: 'rgb', fullRange: true },
  });
  try {
    encoder.encode(frame, { keyFrame });
  } finally {
    frame.close();
  }
}

/** The first error of the encoder or the muxer, which arrive in callbacks. */
class Trouble {
  error: Error | null = null;
  private settle = (): void => undefined;
  readonly reported = new Promise<void>((resolve) => (this.settle = resolve));

  readonly report = (error: unknown): void => {
    this.error ??= error instanceof Error ? error : new Error(String(error));
    this.settle();
  };

  check(): void {
    if (this.error) throw this.error;
  }
}

function dequeued(encoder: VideoEncoder): Promise<void> {
  return new Promise((resolve) => encoder.addEventListener('dequeue', () => resolve(), { once: true }));
}
