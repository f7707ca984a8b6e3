// The split picture's entry, loaded through src/app/feature-registry.ts when compare mode is
// first turned on: the divider over the canvas and the live count of the pixels where the two
// solvers disagree, with its reason, under the Compare switch. The split itself is the shader's
// (shaders/picture.wgsl); this only shows and moves it.

import { CompareReadout, type CountedApp } from './readout';
import { Divider, type DividerApp } from './divider';

export interface CompareElements {
  readonly canvas: HTMLCanvasElement;
  /** The canvas's positioned parent: the divider is placed over the canvas in it. */
  readonly viewport: HTMLElement;
  /** The count goes right after this element (the Compare switch's row). */
  readonly after: HTMLElement;
}

export type ComparedApp = CountedApp & DividerApp;

/** Shows the divider and the count while compare mode is on, for as long as the page lives. */
export function createCompareView(app: ComparedApp, elements: CompareElements, report: (error: unknown) => void): void {
  const divider = new Divider(app, elements.canvas, elements.viewport, report);
  const readout = new CompareReadout(app, elements.canvas, report);
  elements.after.after(readout.element);
  app.on('state', ({ state }) => divider.place(state));
  divider.place(app.getState());
}
