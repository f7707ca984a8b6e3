// Non-fatal messages (an image that failed to load, a value that was replaced), shown beside the
// canvas, never over it. Text only: nothing here is ever parsed as HTML.

const MAX_NOTICES = 4;

export class Notices {
  constructor(private readonly list: HTMLElement) {}

  show(message: string): void {
    const item = document.createElement('li');
    const text = document.createElement('span');
    text.textContent = message;
    const dismiss = document.createElement('button');
    dismiss.type = 'button';
    dismiss.className = 'dismiss';
    dismiss.textContent = '×';
    dismiss.setAttribute('aria-label', 'Dismiss notice');
    dismiss.addEventListener('click', () => item.remove());
    item.append(text, dismiss);
    this.list.append(item);
    while (this.list.children.length > MAX_NOTICES) this.list.firstElementChild?.remove();
  }
}
