// The user's own images, from the file picker, a file dropped on the page, or a paste. Each goes
// to the app, which decodes and checks it; what cannot be used is explained and the current
// texture stays. Images never leave the device: they are decoded here and uploaded to the GPU.

export interface ImageApp {
  addImage(image: Blob, fileName: string): Promise<string>;
}

export function bindImageInput(
  input: HTMLInputElement,
  dropZone: HTMLElement,
  app: ImageApp,
  report: (error: unknown) => void,
): void {
  const take = (files: Iterable<File>) => {
    for (const file of files) app.addImage(file, file.name).catch(report);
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
