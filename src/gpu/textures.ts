// Pattern textures: images decoded by the browser and copied into sRGB textures with full mip
// chains, so the sampler returns linear values and the file's colours reach the screen unchanged;
// plus the fallback shown when an image cannot be had.

import { imageSize, type ImageSize } from './image-size';
import { mipLevelCount, type MipmapGenerator } from './mipmaps';

export class TextureLoadError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'TextureLoadError';
  }
}

export const PATTERN_FORMAT: GPUTextureFormat = 'rgba8unorm-srgb';

/** What uploading an image needs: the device, and the mip generator for the rest of the chain. */
export interface TextureUploader {
  readonly device: GPUDevice;
  readonly mipmaps: MipmapGenerator;
}

export interface LoadedImage {
  readonly texture: GPUTexture;
  /** Set when the image was larger than the device allows and was scaled down. */
  readonly downscaledFrom: { width: number; height: number } | null;
}

/** An image file's bytes; rejects with TextureLoadError. */
export async function fetchImage(url: string, label = url): Promise<Blob> {
  let response: Response;
  try {
    response = await fetch(url);
  } catch (error) {
    throw new TextureLoadError(`could not fetch ${label}: ${String(error)}`);
  }
  if (!response.ok) throw new TextureLoadError(`could not fetch ${label}: HTTP ${response.status}`);
  try {
    return await response.blob();
  } catch (error) {
    throw new TextureLoadError(`could not fetch ${label}: ${String(error)}`);
  }
}

/** Files above this are refused before decoding: they would not fit a texture anyway. */
export const MAX_IMAGE_BYTES = 64 * 1024 * 1024;

/** Decodes `blob` and uploads it with its mip chain, scaled down to fit `maxTextureDimension2D` if need be. */
export async function textureFromBlob(uploader: TextureUploader, blob: Blob, label: string): Promise<LoadedImage> {
  const { device } = uploader;
  if (blob.size === 0) throw new TextureLoadError(`${label} is empty`);
  if (blob.size > MAX_IMAGE_BYTES)
    throw new TextureLoadError(`${label} is larger than ${MAX_IMAGE_BYTES / 1024 / 1024} MB`);
  const limit = device.limits.maxTextureDimension2D;
  const declared = await imageSize(blob);
  let downscaledFrom: LoadedImage['downscaledFrom'] = null;
  let bitmap: ImageBitmap;
  try {
    // An image known from its header to be too large is decoded straight to a size that fits.
    bitmap = await createImageBitmap(blob, {
      premultiplyAlpha: 'none',
      ...(declared ? fitWithin(declared, limit) : {}),
    });
  } catch {
    throw new TextureLoadError(
      `${label} could not be decoded: it is not an image this browser can read, or it is corrupt, truncated or too large to decode`,
    );
  }
  if (declared && (declared.width > limit || declared.height > limit)) downscaledFrom = declared;
  if (bitmap.width > limit || bitmap.height > limit) {
    downscaledFrom = { width: bitmap.width, height: bitmap.height };
    const resize = fitWithin(downscaledFrom, limit);
    bitmap.close();
    try {
      bitmap = await createImageBitmap(blob, { premultiplyAlpha: 'none', ...resize });
    } catch {
      throw new TextureLoadError(`${label} is too large to scale down to ${limit} pixels`);
    }
  }
  const texture = device.createTexture({
    label: `PatternTexture(${label})`,
    size: [bitmap.width, bitmap.height],
    format: PATTERN_FORMAT,
    mipLevelCount: mipLevelCount(bitmap.width, bitmap.height),
    usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | GPUTextureUsage.RENDER_ATTACHMENT,
  });
  device.queue.copyExternalImageToTexture({ source: bitmap }, { texture }, [bitmap.width, bitmap.height]);
  bitmap.close();
  uploader.mipmaps.generate(texture);
  return { texture, downscaledFrom };
}

/** Resize options for createImageBitmap that bring `size` within `limit` (none if it fits). */
function fitWithin(
  size: ImageSize,
  limit: number,
): { resizeWidth?: number; resizeHeight?: number; resizeQuality?: ResizeQuality } {
  if (size.width <= limit && size.height <= limit) return {};
  const factor = limit / Math.max(size.width, size.height);
  return {
    resizeWidth: Math.max(1, Math.floor(size.width * factor)),
    resizeHeight: Math.max(1, Math.floor(size.height * factor)),
    resizeQuality: 'high',
  };
}

/** Magenta and grey squares: unmistakably "the image is missing". */
export function fallbackTexture(device: GPUDevice): GPUTexture {
  const size = 8;
  const texels = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const magenta = (x + y) % 2 === 0;
      texels.set(magenta ? [230, 0, 200, 255] : [90, 90, 90, 255], (y * size + x) * 4);
    }
  }
  const texture = device.createTexture({
    label: 'PatternTexture(fallback)',
    size: [size, size],
    format: PATTERN_FORMAT,
    usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST,
  });
  device.queue.writeTexture({ texture }, texels, { bytesPerRow: size * 4 }, [size, size]);
  return texture;
}
