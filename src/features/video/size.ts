// Reads the video size typed by the user, "W×H" in pixels. Both sides must be even (4:2:0 video
// keeps colour at half resolution in each direction, and H.264 encoders refuse odd sizes), at least
// MIN_VIDEO_SIDE, and no larger than the GPU renders. A size that cannot be used comes with the
// nearest one that can (the same shape where it is too large), for the field to suggest.

import type { Checked } from '../../ui/typed-field';

export const MIN_VIDEO_SIDE = 16;

export interface VideoSizeValue {
  readonly width: number;
  readonly height: number;
}

export type VideoSize =
  | { readonly ok: true; readonly width: number; readonly height: number }
  | { readonly ok: false; readonly reason: string; readonly suggestion: string | null };

const SIZE_PATTERN = /^\s*(\d{1,6})\s*[x×X*]\s*(\d{1,6})\s*$/;

/** The nearest even size within [MIN_VIDEO_SIDE, maxSide] a side, scaled down whole if too large. */
function nearestSize(width: number, height: number, maxSide: number): string {
  const shrink = Math.min(1, maxSide / Math.max(width, height, 1));
  const side = (v: number) => {
    const even = Math.floor((v * shrink) / 2) * 2;
    return Math.min(maxSide - (maxSide % 2), Math.max(MIN_VIDEO_SIDE, even));
  };
  return `${side(width)}x${side(height)}`;
}

/** The size in `text`, or why it cannot be used; `maxSide` is the GPU's largest texture side. */
export function parseVideoSize(text: string, maxSide: number): VideoSize {
  const match = SIZE_PATTERN.exec(text);
  if (!match) {
    return {
      ok: false,
      reason: `"${text.trim()}" is not a video size: type width×height, e.g. 640x360.`,
      suggestion: null,
    };
  }
  const width = Number(match[1]);
  const height = Number(match[2]);
  const suggestion = nearestSize(width, height, maxSide);
  if (Math.min(width, height) < MIN_VIDEO_SIDE) {
    return {
      ok: false,
      reason: `${width} × ${height} is too small: a video needs at least ${MIN_VIDEO_SIDE} pixels a side.`,
      suggestion,
    };
  }
  if (Math.max(width, height) > maxSide) {
    return {
      ok: false,
      reason: `${width} × ${height} is larger than this GPU renders: at most ${maxSide} pixels a side.`,
      suggestion,
    };
  }
  if (width % 2 !== 0 || height % 2 !== 0) {
    return {
      ok: false,
      reason: `${width} × ${height} has an odd side; video needs even sides (colour is stored at half resolution).`,
      suggestion,
    };
  }
  return { ok: true, width, height };
}

/** The video size rule as a typed field checks it, the text written the one way ("640x360"). */
export function checkVideoSize(text: string, maxSide: number): Checked<VideoSizeValue> {
  const size = parseVideoSize(text, maxSide);
  if (!size.ok) return size;
  return { ok: true, value: { width: size.width, height: size.height }, text: `${size.width}x${size.height}` };
}
