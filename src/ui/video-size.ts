// Reads the video size typed by the user, "W×H" in pixels. Both sides must be even (4:2:0 video
// keeps colour at half resolution in each direction, and H.264 encoders refuse odd sizes), at least
// MIN_VIDEO_SIDE, and no larger than the GPU renders.

export const MIN_VIDEO_SIDE = 16;

export type VideoSize =
  | { readonly ok: true; readonly width: number; readonly height: number }
  | { readonly ok: false; readonly reason: string };

const SIZE_PATTERN = /^\s*(\d{1,6})\s*[x×X*]\s*(\d{1,6})\s*$/;

/** The size in `text`, or why it cannot be used; `maxSide` is the GPU's largest texture side. */
export function parseVideoSize(text: string, maxSide: number): VideoSize {
  const match = SIZE_PATTERN.exec(text);
  if (!match) return { ok: false, reason: `"${text.trim()}" is not a video size: type width×height, e.g. 640x360.` };
  const width = Number(match[1]);
  const height = Number(match[2]);
  if (Math.min(width, height) < MIN_VIDEO_SIDE) {
    return {
      ok: false,
      reason: `${width} × ${height} is too small: a video needs at least ${MIN_VIDEO_SIDE} pixels a side.`,
    };
  }
  if (Math.max(width, height) > maxSide) {
    return {
      ok: false,
      reason: `${width} × ${height} is larger than this GPU renders: at most ${maxSide} pixels a side.`,
    };
  }
  if (width % 2 !== 0 || height % 2 !== 0) {
    const even = (side: number): number => Math.max(MIN_VIDEO_SIDE, side - (side % 2));
    return {
      ok: false,
      reason: `${width} × ${height} has an odd side; video needs even sides (colour is stored at half resolution): try ${even(width)} × ${even(height)}.`,
    };
  }
  return { ok: true, width, height };
}
