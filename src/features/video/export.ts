// Records one turn of the spin as a video: each frame rendered off screen at its animated time and
// handed to mediabunny's VideoSampleSource, which configures the encoder, places the key frames,
// muxes into WebM or MP4 and holds the next frame back (await add()) while the encoder or the file
// is behind; the file streams into Blob parts as it goes. Loaded only when a video is first saved
// (its own chunk, with mediabunny).

import { Output, StreamTarget, VideoSample, VideoSampleSource } from 'mediabunny';
import type { Pixels } from '../../gpu/canvas-readback';
import { frameEnd, frameTime, type TurnFrames } from './turn-frames';
import { BlobFile } from './blob-file';
import { chooseCodec, outputFormat, type VideoFormat, type VideoRequest } from './codecs';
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

/** A key frame every two seconds, so that players can seek. */
const KEY_FRAME_SECONDS = 2;
/** The muxer hands the Blob parts this much at a time. */
const WRITE_CHUNK_BYTES = 1 << 20;

/** Records `frames` of `app` as `request` asks; `onFrame` hears how many frames are encoded. */
export async function recordTurn(
  app: VideoSource,
  request: VideoRequest,
  frames: TurnFrames,
  onFrame: (done: number) => void,
  signal: AbortSignal,
): Promise<RecordedVideo> {
  const choice = await chooseCodec(request);
  if (!choice.ok) throw new Error(choice.reason);
  const { format, quality } = choice;
  const series = app.imageSeries(request.width, request.height);
  const file = new BlobFile(format.container === 'webm' ? 'video/webm' : 'video/mp4');
  const output = new Output({
    format: outputFormat(format),
    target: new StreamTarget(file.writable, { chunked: true, chunkSize: WRITE_CHUNK_BYTES }),
  });
  const source = new VideoSampleSource({
    codec: format.codec,
    quality,
    keyFrameInterval: KEY_FRAME_SECONDS,
    latencyMode: 'quality',
  });
  output.addVideoTrack(source, { maximumPacketCount: frames.count });
  try {
    await output.start();
    for (let k = 0; k < frames.count; k++) {
      if (signal.aborted) throw new VideoCancelled();
      const sample = frameSample(await series.renderAt(frameTime(frames, k)), frames, k);
      try {
        await source.add(sample);
      } finally {
        sample.close();
      }
      onFrame(k + 1);
    }
    await output.finalize();
  } catch (error) {
    if (output.state !== 'canceled' && output.state !== 'finalized') await output.cancel();
    throw signal.aborted ? new VideoCancelled() : error;
  } finally {
    await series.close();
  }
  const name = `torus-turn-${request.width}x${request.height}-${request.fps}fps-${format.codec}.${format.container}`;
  return { file: file.finish(), fileName: name, format, frames: frames.count };
}

/** Frame k: shown from k/fps for its duration (the last one until the turn ends), in seconds. */
function frameSample(pixels: Pixels, frames: TurnFrames, k: number): VideoSample {
  const timestamp = frameTime(frames, k);
  return new VideoSample(pixels.data, {
    format: 'RGBA',
    codedWidth: pixels.width,
    codedHeight: pixels.height,
    timestamp,
    duration: frameEnd(frames, k) - timestamp,
    // The rendered bytes are sRGB-encoded, as on the canvas.
    colorSpace: { primaries: 'bt709', transfer: 'iec61966-2-1', matrix: 'rgb', fullRange: true },
  });
}
