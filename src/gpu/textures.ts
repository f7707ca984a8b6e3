// Pattern textures: images decoded by the browser and copied into sRGB textures with full mip
// chains, so the sampler returns linear values and the file's colours reach the screen unchanged;
// plus the fallback shown when an image cannot be had.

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

/** fetch → createImageBitmap → copyExternalImageToTexture, then the mip chain. */
export async function loadTexture(uploader: TextureUploader, url: string, label = url): Promise<LoadedImage> {
  let response: Response;
  try {
    response = await fetch(url);
  } catch (error) {
    throw new TextureLoadError(`could not fetch ${label}: ${String(error)}`);
  }
  if (!response.ok) throw new TextureLoadError(`could not fetch ${label}: HTTP ${response.status}`);
  return textureFromBlob(uploader, await response.blob(), label);
}

/** Files above this are refused before decoding: they would not fit a texture anyway. */
export const MAX_IMAGE_BYTES = 64 * 1024 * 1024;

/** Decodes `blob` and uploads it with its mip chain, scaled down to fit `maxTextureDimension2D` if need be. */
export async function textureFromBlob(uploader: TextureUploader, blob: Blob, label: string): Promise<LoadedImage> {
  const { device } = uploader;
  if (blob.size === 0) throw new TextureLoadError(`${label} is empty`);
  if (blob.size > MAX_IMAGE_BYTES) throw new TextureLoadError(`${label} is larger than ${MAX_IMAGE_BYTES / 1024 / 1024} MB`);
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(blob, { premultiplyAlpha: 'none' });
  } catch {
    throw new TextureLoadError(`${label} could not be decoded: it is not an image this browser can read, or it is corrupt or truncated`);
  }
  const limit = device.limits.maxTextureDimension2D;
  let downscaledFrom: LoadedImage['downscaledFrom'] = null;
  if (bitmap.width > limit || bitmap.height > limit) {
    downscaledFrom = { width: bitmap.width, height: bitmap.height };
    const factor = limit / Math.max(bitmap.width, bitmap.height);
    const resizeWidth = Math.max(1, Math.floor(bitmap.width * factor));
    const resizeHeight = Math.max(1, Math.floor(bitmap.height * factor));
    bitmap.close();
    try {
      bitmap = await createImageBitmap(blob, { premultiplyAlpha: 'none', resizeWidth, resizeHeight, resizeQuality: 'high' });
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
