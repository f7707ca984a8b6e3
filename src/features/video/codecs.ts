// The video formats the app writes (VP9 or AV1 in WebM, H.264 in MP4), the bitrate of each quality,
// and the choice of a codec this browser encodes, asked of mediabunny's canEncodeVideo (which builds
// the codec string and its level). "auto" takes the first that can, in the order of VIDEO_FORMATS.

import { Mp4OutputFormat, Quality, WebMOutputFormat, canEncodeVideo, type OutputFormat } from 'mediabunny';

export type VideoFormatName = 'webm-vp9' | 'webm-av1' | 'mp4-avc';
export type VideoQuality = 'low' | 'medium' | 'high' | 'best';

export interface VideoFormat {
  readonly name: VideoFormatName;
  readonly label: string;
  readonly container: 'webm' | 'mp4';
  /** The codec as mediabunny names it. */
  readonly codec: 'vp9' | 'av1' | 'avc';
  /** Bitrate for the same look relative to VP9. */
  readonly bitrateFactor: number;
}

/** In the order "auto" tries them: VP9 encodes fast and plays in every current browser. */
export const VIDEO_FORMATS: readonly VideoFormat[] = [
  { name: 'webm-vp9', label: 'VP9 (WebM)', container: 'webm', codec: 'vp9', bitrateFactor: 1 },
  { name: 'webm-av1', label: 'AV1 (WebM)', container: 'webm', codec: 'av1', bitrateFactor: 0.75 },
  { name: 'mp4-avc', label: 'H.264 (MP4)', container: 'mp4', codec: 'avc', bitrateFactor: 1.5 },
];

/** Bits per pixel per frame for VP9 at each quality. */
const BITS_PER_PIXEL: Record<VideoQuality, number> = { low: 0.04, medium: 0.08, high: 0.15, best: 0.3 };
/** Small videos still get enough bits for sharp edges. */
const MIN_BITRATE = 250e3;

export function videoBitrate(format: VideoFormat, quality: VideoQuality, width: number, height: number, fps: number) {
  return Math.round(Math.max(MIN_BITRATE, BITS_PER_PIXEL[quality] * format.bitrateFactor * width * height * fps));
}

/** The container of `format`; an MP4 reserves room at its start for the index, so it plays while loading. */
export function outputFormat(format: VideoFormat): OutputFormat {
  return format.container === 'webm' ? new WebMOutputFormat() : new Mp4OutputFormat({ fastStart: 'reserve' });
}

export interface VideoRequest {
  readonly width: number;
  readonly height: number;
  readonly fps: number;
  readonly quality: VideoQuality;
  readonly format: VideoFormatName | 'auto';
}

export type CodecChoice =
  | { readonly ok: true; readonly format: VideoFormat; readonly quality: Quality }
  | { readonly ok: false; readonly reason: string };

/** The first format of the request this browser can encode at its size, rate and bitrate, or why there is none. */
export async function chooseCodec(request: VideoRequest): Promise<CodecChoice> {
  if (typeof VideoEncoder === 'undefined') {
    return { ok: false, reason: 'This browser has no WebCodecs video encoder, so it cannot save video.' };
  }
  const { width, height, fps } = request;
  const candidates = VIDEO_FORMATS.filter((f) => request.format === 'auto' || f.name === request.format);
  for (const format of candidates) {
    const bitrate = videoBitrate(format, request.quality, width, height, fps);
    const quality = new Quality({ bitrate, bitrateMode: 'variable' });
    if (await canEncodeVideo(format.codec, { width, height, frameRate: fps, quality })) {
      return { ok: true, format, quality };
    }
  }
  const names = candidates.map((f) => f.label).join(', ');
  const what = `${width} × ${height} at ${fps} fps`;
  return {
    ok: false,
    reason:
      request.format === 'auto'
        ? `This browser encodes none of ${names} at ${what}, so it cannot save this video.`
        : `This browser cannot encode ${names} at ${what}: choose another format or size.`,
  };
}
