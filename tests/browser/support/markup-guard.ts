// Watches a page for text turned into markup: before the page's script runs, every HTML-parsing
// entry point (innerHTML and outerHTML setters, insertAdjacentHTML, document.write, ...) and
// alert() is wrapped to record its calls. `markupReport` also searches the DOM for a marker that
// only hostile input carries, and reads window.__hostileRan, which hostile scripts would set.

import type { Page } from 'puppeteer-core';

export interface MarkupReport {
  /** Calls of an HTML-parsing entry point, each as `name: first characters of its text`. */
  readonly writes: string[];
  /** Elements, attributes, text or comments that contain the marker. */
  readonly marked: string[];
  /** What a hostile script would have set, if one ran. */
  readonly hostileRan: unknown;
}

/** Installs the recorder in every document the page opens from now on. */
export async function guardMarkup(page: Page): Promise<void> {
  await page.evaluateOnNewDocument(() => {
    const writes: string[] = [];
    (window as unknown as { markupWrites: string[] }).markupWrites = writes;
    const note = (name: string, value: unknown): void => {
      writes.push(`${name}: ${String(value).slice(0, 80)}`);
    };
    const setters: [object, string][] = [
      [Element.prototype, 'innerHTML'],
      [Element.prototype, 'outerHTML'],
      [ShadowRoot.prototype, 'innerHTML'],
    ];
    for (const [proto, property] of setters) {
      const descriptor = Object.getOwnPropertyDescriptor(proto, property);
      // eslint-disable-next-line @typescript-eslint/unbound-method -- the wrapper calls it with its own `this`
      const set = descriptor?.set;
      if (!descriptor || !set) continue;
      Object.defineProperty(proto, property, {
        ...descriptor,
        set(this: Element, value: unknown) {
          note(property, value);
          set.call(this, value);
        },
      });
    }
    const methods: [object, string][] = [
      [Element.prototype, 'insertAdjacentHTML'],
      [Element.prototype, 'setHTMLUnsafe'],
      [ShadowRoot.prototype, 'setHTMLUnsafe'],
      [Document.prototype, 'write'],
      [Document.prototype, 'writeln'],
      [Range.prototype, 'createContextualFragment'],
      [DOMParser.prototype, 'parseFromString'],
      [window, 'alert'],
    ];
    for (const [owner, name] of methods) {
      const table = owner as Record<string, unknown>;
      const original = table[name];
      if (typeof original !== 'function') continue;
      table[name] = function (this: unknown, ...args: unknown[]) {
        note(name, args.map(String).join(', '));
        return name === 'alert' ? undefined : (original as (...a: unknown[]) => unknown).apply(this, args);
      };
    }
  });
}

/** What the recorder saw so far, and where the marker appears in the DOM. */
export function markupReport(page: Page, marker: string): Promise<MarkupReport> {
  return page.evaluate((mark: string) => {
    const marked: string[] = [];
    const has = (t: string | null): boolean => (t ?? '').toLowerCase().includes(mark);
    for (const element of document.querySelectorAll('*')) {
      if (has(element.localName)) marked.push(`element <${element.localName}>`);
      for (const attribute of element.attributes) {
        if (has(attribute.name) || has(attribute.value))
          marked.push(`<${element.localName} ${attribute.name}="${attribute.value.slice(0, 60)}">`);
      }
    }
    const walker = document.createTreeWalker(document, NodeFilter.SHOW_TEXT | NodeFilter.SHOW_COMMENT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      if (has(node.nodeValue))
        marked.push(`text in <${node.parentElement?.localName ?? '?'}>: ${(node.nodeValue ?? '').slice(0, 60)}`);
    }
    const recorded = window as unknown as { markupWrites?: string[]; __hostileRan?: unknown };
    return {
      writes: [...(recorded.markupWrites ?? ['the markup recorder is missing'])],
      marked,
      hostileRan: recorded.__hostileRan,
    };
  }, marker);
}
