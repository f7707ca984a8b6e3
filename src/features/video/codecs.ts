// The video formats the app writes (VP9 or AV1 in WebM, H.264 in MP4), the bitrate of each quality,
// and the choice of an encoder configuration through VideoEncoder.isConfigSupported. "auto" takes
// the first this browser encodes at the size and rate asked for, in the order of VIDEO_FORMATS.

import { AV1_LEVELS, AVC_LEVELS, VP9_LEVELS, levelFor, type CodecLevel } from './codec-levels';

export type VideoFormatName = 'webm-vp9' | 'webm-av1' | 'mp4-avc';
export type VideoQuality = 'low' | 'medium' | 'high' | 'best';

export interface VideoFormat {
  readonly name: VideoFormatName;
  readonly label: string;
  readonly container: 'webm' | 'mp4';
  /** The codec's name for the muxer. */
  readonly codec: 'vp9' | 'av1' | 'avc';
  readonly levels: readonly CodecLevel[];
  /** The unit the codec's levels count a picture in. */
  readonly block: number;
  codecString(level: CodecLevel): string;
  /** Bitrate for the same look relative to VP9. */
  readonly bitrateFactor: number;
}

/** In the order "auto" tries them: VP9 encodes fast and plays in every current browser. */
export const VIDEO_FORMATS: readonly VideoFormat[] = [
  {
    name: 'webm-vp9',
    label: 'VP9 (WebM)',
    container: 'webm',
    codec: 'vp9',
    levels: VP9_LEVELS,
    block: 1,
    codecString: (level) => `vp09.00.${level.code}.08`,
    bitrateFactor: 1,
  },
  {
    name: 'webm-av1',
    label: 'AV1 (WebM)',
    container: 'webm',
    codec: 'av1',
    levels: AV1_LEVELS,
    block: 1,
    codecString: (level) => `av01.0.${level.code}M.08`,
    bitrateFactor: 0.75,
  },
  {
    name: 'mp4-avc',
    label: 'H.264 (MP4)',
    container: 'mp4',
    codec: 'avc',
    levels: AVC_LEVELS,
    block: 16,
    codecString: (level) => `avc1.6400${level.code}`,
    bitrateFactor: 1.5,
  },
];

/** Bits per pixel per frame for VP9 at each quality. */
const BITS_PER_PIXEL: Record<VideoQuality, number> = { low: 0.04, medium: 0.08, high: 0.15, best: 0.3 };
/** Small videos still get enough bits for sharp edges. */
const MIN_BITRATE = 250e3;

export function videoBitrate(format: VideoFormat, quality: VideoQuality, width: number, height: number, fps: number) {
  return Math.round(Math.max(MIN_BITRATE, BITS_PER_PIXEL[quality] * format.bitrateFactor * width * height * fps));
}

export interface VideoRequest {
  readonly width: number;
  readonly height: number;
  readonly fps: number;
  readonly quality: VideoQuality;
  readonly format: VideoFormatName | 'auto';
}

export type EncoderChoice =
  | { readonly ok: true; readonly format: VideoFormat; readonly config: VideoEncoderConfig }
  | { readonly ok: false; readonly reason: string };

/** The encoder configuration of `format` for `request`, or null where no level holds it. */
export function encoderConfig(format: VideoFormat, request: VideoRequest): VideoEncoderConfig | null {
  const { width, height, fps, quality } = request;
  const bitrate = videoBitrate(format, quality, width, height, fps);
  const level = levelFor(format.levels, width, height, fps, bitrate, format.block);
  if (!level) return null;
  return {
    codec: format.codecString(level),
    width,
    height,
    bitrate,
    framerate: fps,
    bitrateMode: 'variable',
    latencyMode: 'quality',
    ...(format.codec === 'avc' ? { avc: { format: 'avc' as const } } : {}),
  };
}

/** The first format of the request this browser can encode, or why there is none. */
export async function chooseEncoder(request: VideoRequest): Promise<EncoderChoice> {
  if (typeof VideoEncoder === 'undefined') {
    return { ok: false, reason: 'This browser has no WebCodecs video encoder, so it cannot save video.' };
  }
  const candidates = VIDEO_FORMATS.filter((f) => request.format === 'auto' || f.name === request.format);
  for (const format of candidates) {
    const config = encoderConfig(format, request);
    if (!config) continue;
    try {
      const support = await VideoEncoder.isConfigSupported(config);
      if (support.supported) return { ok: true, format, config };
    } catch {
      // A configuration the browser cannot even parse is one it does not support.
    }
  }
  const names = candidates.map((f) => f.label).join(', ');
  const what = `${request.width} × ${request.height} at ${request.fps} fps`;
  return {
    ok: false,
    reason:
      request.format === 'auto'
        ? `This browser encodes none of ${names} at ${what}, so it cannot save this video.`
        : `This browser cannot encode ${names} at ${what}: choose another format or size.`,
  };
}
