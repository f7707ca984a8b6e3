// The level part of a codec string (vp09.00.LL.08, av01.0.LLM.08, avc1.6400LL): the lowest level
// of the codec's spec whose limits hold the picture size, the luma sample rate and the bitrate.
// Sizes and rates count luma samples (H.264 whole 16×16 macroblocks); bitrates are bits per second.

export interface CodecLevel {
  /** The level as written in the codec string. */
  readonly code: string;
  readonly maxPictureSamples: number;
  readonly maxSampleRate: number;
  readonly maxBitrate: number;
}

type Row = readonly [code: string, maxPictureSamples: number, maxSampleRate: number, maxBitrate: number];
const levels = (rows: readonly Row[]): readonly CodecLevel[] =>
  rows.map(([code, maxPictureSamples, maxSampleRate, maxBitrate]) => ({
    code,
    maxPictureSamples,
    maxSampleRate,
    maxBitrate,
  }));

/** VP9 spec, Annex A (profile 0). */
export const VP9_LEVELS = levels([
  ['10', 36_864, 829_440, 200e3],
  ['11', 73_728, 2_764_800, 800e3],
  ['20', 122_880, 4_608_000, 1.8e6],
  ['21', 245_760, 9_216_000, 3.6e6],
  ['30', 552_960, 20_736_000, 7.2e6],
  ['31', 983_040, 36_864_000, 12e6],
  ['40', 2_228_224, 83_558_400, 18e6],
  ['41', 2_228_224, 160_432_128, 30e6],
  ['50', 8_912_896, 311_951_360, 60e6],
  ['51', 8_912_896, 588_251_136, 120e6],
  ['52', 8_912_896, 1_176_502_272, 180e6],
  ['60', 35_651_584, 1_176_502_272, 180e6],
  ['61', 35_651_584, 2_353_004_544, 240e6],
  ['62', 35_651_584, 4_706_009_088, 480e6],
]);

/** AV1 spec, Annex A.3 (seq_level_idx, main tier). */
export const AV1_LEVELS = levels([
  ['00', 147_456, 4_423_680, 1.5e6],
  ['01', 278_784, 8_363_520, 3e6],
  ['04', 665_856, 19_975_680, 6e6],
  ['05', 1_065_024, 31_950_720, 10e6],
  ['08', 2_359_296, 70_778_880, 12e6],
  ['09', 2_359_296, 141_557_760, 20e6],
  ['12', 8_912_896, 267_386_880, 30e6],
  ['13', 8_912_896, 534_773_760, 40e6],
  ['14', 8_912_896, 1_069_547_520, 60e6],
  ['16', 35_651_584, 1_069_547_520, 60e6],
  ['17', 35_651_584, 2_139_095_040, 100e6],
  ['18', 35_651_584, 4_278_190_080, 160e6],
]);

/** H.264 Table A-1 (MaxFS and MaxMBPS in samples, High profile MaxBR = 1.25 × the table's). */
export const AVC_LEVELS = levels(
  (
    [
      ['0a', 99, 1_485, 64],
      ['0b', 396, 3_000, 192],
      ['0c', 396, 6_000, 384],
      ['0d', 396, 11_880, 768],
      ['14', 396, 11_880, 2_000],
      ['15', 792, 19_800, 4_000],
      ['16', 1_620, 20_250, 4_000],
      ['1e', 1_620, 40_500, 10_000],
      ['1f', 3_600, 108_000, 14_000],
      ['20', 5_120, 216_000, 20_000],
      ['28', 8_192, 245_760, 20_000],
      ['29', 8_192, 245_760, 50_000],
      ['2a', 8_704, 522_240, 50_000],
      ['32', 22_080, 589_824, 135_000],
      ['33', 36_864, 983_040, 240_000],
      ['34', 36_864, 2_073_600, 240_000],
      ['3c', 139_264, 4_177_920, 240_000],
      ['3d', 139_264, 8_355_840, 480_000],
      ['3e', 139_264, 16_711_680, 800_000],
    ] as const
  ).map(([code, frameMacroblocks, macroblockRate, kbps]): Row => [
    code,
    frameMacroblocks * 256,
    macroblockRate * 256,
    kbps * 1250,
  ]),
);

/**
 * The lowest level holding `width`×`height` at `fps` and `bitrate`, or null. `block` is the unit
 * the codec counts a picture in (16 for H.264's macroblocks). Each side is also kept within
 * √(8 · maxPictureSamples), the longest side H.264 and AV1 allow at a level (VP9's is close to it).
 */
export function levelFor(
  table: readonly CodecLevel[],
  width: number,
  height: number,
  fps: number,
  bitrate: number,
  block = 1,
): CodecLevel | null {
  const samples = Math.ceil(width / block) * Math.ceil(height / block) * block * block;
  const side = Math.max(width, height);
  return (
    table.find(
      (level) =>
        samples <= level.maxPictureSamples &&
        samples * fps <= level.maxSampleRate &&
        bitrate <= level.maxBitrate &&
        side <= Math.sqrt(8 * level.maxPictureSamples),
    ) ?? null
  );
}
