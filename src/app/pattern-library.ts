// The patterns of the menu: the built-in images in textures/ (fetched at run time, relative to the
// page, like any user image) and images the user adds. Textures are made on first use and kept.

import { BUILT_IN_PATTERNS } from '../scene/state';
import { TextureLoadError, fetchImage, textureFromBlob, type LoadedImage, type TextureUploader } from '../gpu/textures';

export interface Pattern {
  readonly name: string;
  readonly label: string;
  readonly load: (uploader: TextureUploader) => Promise<LoadedImage>;
}

type BuiltInPattern = (typeof BUILT_IN_PATTERNS)[number];

const isBuiltIn = (name: string): name is BuiltInPattern => (BUILT_IN_PATTERNS as readonly string[]).includes(name);

const BUILT_IN_URLS: Record<BuiltInPattern, string> = {
  checkered: new URL('../../textures/checkered.png', import.meta.url).href,
  geometric: new URL('../../textures/geometric.png', import.meta.url).href,
  waves: new URL('../../textures/waves.png', import.meta.url).href,
};

/** Menu labels of user images are cut to this many characters. */
const MAX_LABEL = 40;

const capitalised = (name: string): string => name.charAt(0).toUpperCase() + name.slice(1);

export class PatternLibrary {
  private readonly patterns: Pattern[] = BUILT_IN_PATTERNS.map((name) => ({
    name,
    label: capitalised(name),
    load: (uploader: TextureUploader) =>
      this.fetchBuiltIn(name).then((blob) => textureFromBlob(uploader, blob, `textures/${name}.png`)),
  }));
  /** Built-in image files, fetched once (the first one while the GPU starts). */
  private readonly files = new Map<string, Promise<Blob>>();
  private readonly textures = new Map<string, Promise<LoadedImage>>();
  private userCount = 0;

  list(): readonly Pattern[] {
    return this.patterns;
  }

  has(name: string): boolean {
    return this.patterns.some((p) => p.name === name);
  }

  /** Starts fetching a built-in pattern's file, so that the GPU's start and the download overlap. */
  prefetch(name: string): void {
    if (isBuiltIn(name)) this.fetchBuiltIn(name).catch(() => undefined);
  }

  private fetchBuiltIn(name: BuiltInPattern): Promise<Blob> {
    let pending = this.files.get(name);
    if (!pending) {
      pending = fetchImage(BUILT_IN_URLS[name], `textures/${name}.png`);
      // A failed download is not kept, so choosing the pattern again retries it.
      pending.catch(() => this.files.delete(name));
      this.files.set(name, pending);
    }
    return pending;
  }

  /** The pattern's texture, loading it on first use; rejects with TextureLoadError. */
  texture(uploader: TextureUploader, name: string): Promise<LoadedImage> {
    let pending = this.textures.get(name);
    if (!pending) {
      const pattern = this.patterns.find((p) => p.name === name);
      if (!pattern) return Promise.reject(new TextureLoadError(`unknown pattern ${name}`));
      pending = pattern.load(uploader);
      // A failed load is not cached, so choosing the pattern again retries it.
      pending.catch(() => this.textures.delete(name));
      this.textures.set(name, pending);
    }
    return pending;
  }

  /** Decodes a user's image; only an image that can be used joins the menu. */
  async addImage(
    uploader: TextureUploader,
    blob: Blob,
    fileName: string,
  ): Promise<{ pattern: Pattern; image: LoadedImage }> {
    const label = fileName.length > MAX_LABEL ? `${fileName.slice(0, MAX_LABEL - 1)}…` : fileName || 'pasted image';
    const image = await textureFromBlob(uploader, blob, label);
    this.userCount += 1;
    const pattern: Pattern = { name: `image-${this.userCount}`, label, load: (u) => textureFromBlob(u, blob, label) };
    this.patterns.push(pattern);
    this.textures.set(pattern.name, Promise.resolve(image));
    return { pattern, image };
  }

  /** Forgets every texture (after a device loss they belong to a dead device). */
  forgetTextures(): void {
    this.textures.clear();
  }
}
