// A one-line readout of named values ("frame 33.3 ms · rate 30.0 fps · GPU 12.1 ms"), each a
// label and a value in a slot of its own, for the frame-time display. A value's slot is as wide as
// its widest text so far, and a new name adds a slot at the end: it floats over the stage's
// corner, so nothing else moves when it changes.

export type Readings = Readonly<Record<string, string>>;

export class Readout {
  private readonly slots = new Map<string, HTMLElement>();

  constructor(private readonly element: HTMLElement) {}

  set hidden(hidden: boolean) {
    this.element.hidden = hidden;
  }

  /** Shows `readings` in the order of their names (the first time each name is seen). */
  show(readings: Readings): void {
    for (const [name, value] of Object.entries(readings)) this.slot(name).textContent = value;
  }

  private slot(name: string): HTMLElement {
    let value = this.slots.get(name);
    if (value) return value;
    const entry = document.createElement('span');
    entry.className = 'reading';
    const label = document.createElement('span');
    label.className = 'label';
    label.textContent = name;
    value = document.createElement('span');
    value.className = 'value';
    value.dataset.name = name;
    if (this.slots.size > 0) this.element.append(' · ');
    entry.append(label, ' ', value);
    this.element.append(entry);
    this.slots.set(name, value);
    return value;
  }
}
