// The user's own images, from the file picker, a file dropped on the page, or a paste. Each goes
// to the app, which decodes and checks it; what cannot be used is explained and the current
// texture stays, until a later image loads. Images never leave the device: they are decoded here
// and uploaded to the GPU.

import type { Notices } from './notices';

export interface ImageApp {
  addImage(image: Blob, fileName: string): Promise<string>;
}

export function bindImageInput(
  input: HTMLInputElement,
  dropZone: HTMLElement,
  app: ImageApp,
  notices: Pick<Notices, 'show' | 'clear'>,
): void {
  // One notice a failed file; all of them go once an image loads, since the picture moved on.
  const failed = new Set<string>();
  let serial = 0;
  const take = (files: Iterable<File>) => {
    for (const file of files) {
      const key = `image:${(serial += 1)}`;
      app.addImage(file, file.name).then(
        () => {
          for (const old of failed) notices.clear(old);
          failed.clear();
        },
        (error: unknown) => {
          failed.add(key);
          notices.show(error instanceof Error ? error.message : String(error), { key });
        },
      );
    }
  };
  input.addEventListener('change', () => {
    if (input.files) take(input.files);
    input.value = '';
  });
  dropZone.addEventListener('dragover', (event) => {
    if (!event.dataTransfer?.types.includes('Files')) return;
    event.preventDefault();
    event.dataTransfer.dropEffect = 'copy';
    dropZone.classList.add('dropping');
  });
  dropZone.addEventListener('dragleave', () => dropZone.classList.remove('dropping'));
  dropZone.addEventListener('drop', (event) => {
    dropZone.classList.remove('dropping');
    const files = event.dataTransfer?.files;
    if (!files || files.length === 0) return;
    event.preventDefault();
    take(files);
  });
  document.addEventListener('paste', (event) => {
    const files = event.clipboardData?.files;
    if (!files || files.length === 0) return;
    event.preventDefault();
    take(files);
  });
}
