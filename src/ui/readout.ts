// A one-line readout of named values ("frame 33.3 ms · rate 30.0 fps · GPU 12.1 ms"), each a
// label and a value in a slot of its own, for the frame-time display, after an optional word
// ("paused"), in the order given; slots a reading leaves out are taken out until they come back.
// It floats over the stage's corner, so nothing else moves when it changes.

export type Readings = Readonly<Record<string, string>>;

export class Readout {
  private readonly slots = new Map<string, HTMLElement>();
  private readonly word = document.createElement('span');

  /** `element` holds the readings; `frame` is the box shown or hidden with them. */
  constructor(
    private readonly element: HTMLElement,
    private readonly frame: HTMLElement = element,
  ) {
    this.word.className = 'reading word';
  }

  set hidden(hidden: boolean) {
    this.frame.hidden = hidden;
  }

  /** Shows `word` (if any), then `readings` in their order. */
  show(readings: Readings, word: string | null = null): void {
    for (const [name, value] of Object.entries(readings)) {
      const shown = this.slot(name).querySelector('.value');
      if (shown) shown.textContent = value;
    }
    this.word.textContent = word ?? '';
    const entries = [...(word === null ? [] : [this.word])];
    for (const name of Object.keys(readings)) entries.push(this.slot(name));
    this.element.replaceChildren(...entries.flatMap((entry, k) => (k === 0 ? [entry] : [' · ', entry])));
  }

  private slot(name: string): HTMLElement {
    let entry = this.slots.get(name);
    if (entry) return entry;
    entry = document.createElement('span');
    entry.className = 'reading';
    const label = document.createElement('span');
    label.className = 'label';
    label.textContent = name;
    const value = document.createElement('span');
    value.className = 'value';
    value.dataset.name = name;
    entry.append(label, ' ', value);
    this.slots.set(name, entry);
    return entry;
  }
}
