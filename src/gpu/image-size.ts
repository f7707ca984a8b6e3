// Width and height of an encoded image read from its header, before decoding: PNG, GIF, BMP,
// WebP and JPEG. An image too large for the GPU can then be decoded straight to a size that fits,
// instead of at full size first. Null when the format or header is not recognised.

export interface ImageSize {
  readonly width: number;
  readonly height: number;
}

/** How much of the file to read: JPEG frame headers can follow large metadata. */
const HEADER_BYTES = 512 * 1024;

function jpegSize(bytes: DataView): ImageSize | null {
  let at = 2;
  while (at + 9 < bytes.byteLength) {
    if (bytes.getUint8(at) !== 0xff) return null;
    const marker = bytes.getUint8(at + 1);
    const length = bytes.getUint16(at + 2);
    // Start-of-frame markers C0–CF, except C4 (Huffman tables), C8 (reserved) and CC (arithmetic).
    if (marker >= 0xc0 && marker <= 0xcf && marker !== 0xc4 && marker !== 0xc8 && marker !== 0xcc) {
      return { height: bytes.getUint16(at + 5), width: bytes.getUint16(at + 7) };
    }
    at += 2 + length;
  }
  return null;
}

function webpSize(bytes: DataView): ImageSize | null {
  const chunk = String.fromCharCode(bytes.getUint8(12), bytes.getUint8(13), bytes.getUint8(14), bytes.getUint8(15));
  if (chunk === 'VP8X' && bytes.byteLength >= 30) {
    const read24 = (at: number) => bytes.getUint8(at) | (bytes.getUint8(at + 1) << 8) | (bytes.getUint8(at + 2) << 16);
    return { width: read24(24) + 1, height: read24(27) + 1 };
  }
  if (chunk === 'VP8 ' && bytes.byteLength >= 30) {
    return { width: bytes.getUint16(26, true) & 0x3fff, height: bytes.getUint16(28, true) & 0x3fff };
  }
  if (chunk === 'VP8L' && bytes.byteLength >= 25) {
    const bits = bytes.getUint32(21, true);
    return { width: (bits & 0x3fff) + 1, height: ((bits >> 14) & 0x3fff) + 1 };
  }
  return null;
}

export function imageSizeFromHeader(bytes: DataView): ImageSize | null {
  const byte = (at: number) => (at < bytes.byteLength ? bytes.getUint8(at) : -1);
  if (byte(0) === 0x89 && byte(1) === 0x50 && byte(2) === 0x4e && byte(3) === 0x47 && bytes.byteLength >= 24) {
    return { width: bytes.getUint32(16), height: bytes.getUint32(20) };
  }
  if (byte(0) === 0x47 && byte(1) === 0x49 && byte(2) === 0x46 && bytes.byteLength >= 10) {
    return { width: bytes.getUint16(6, true), height: bytes.getUint16(8, true) };
  }
  if (byte(0) === 0x42 && byte(1) === 0x4d && bytes.byteLength >= 26) {
    return { width: Math.abs(bytes.getInt32(18, true)), height: Math.abs(bytes.getInt32(22, true)) };
  }
  if (byte(0) === 0x52 && byte(1) === 0x49 && byte(8) === 0x57 && byte(9) === 0x45 && bytes.byteLength >= 16)
    return webpSize(bytes);
  if (byte(0) === 0xff && byte(1) === 0xd8) return jpegSize(bytes);
  return null;
}

export async function imageSize(blob: Blob): Promise<ImageSize | null> {
  try {
    return imageSizeFromHeader(new DataView(await blob.slice(0, HEADER_BYTES).arrayBuffer()));
  } catch {
    return null;
  }
}
