// What the app tells its listeners, as one typed union, and the one way to listen: `on(kind,
// listener)`, which returns the function that stops listening. Listeners are called in the order
// they were added, synchronously, when the app emits.

import type { ParamName, ParamWarning } from '../scene/params';
import type { SceneState } from '../scene/state';

export type AppEvent =
  /** The state changed (or the menus must show a new pattern list). */
  | { readonly kind: 'state'; readonly state: SceneState }
  /** The animation loop drew a frame: milliseconds (GPU time if `gpu`) at render scale `scale`. */
  | { readonly kind: 'frame'; readonly milliseconds: number; readonly gpu: boolean; readonly scale: number }
  /** Non-fatal news; `about` names the parameter it concerns, if one. */
  | { readonly kind: 'notice'; readonly message: string; readonly about?: ParamName }
  /** A value that was not used (after the console has it). */
  | { readonly kind: 'warning'; readonly warning: ParamWarning }
  /** The GPU is gone for good (no adapter or device after a loss). */
  | { readonly kind: 'fatal'; readonly message: string };

export type AppEventKind = AppEvent['kind'];
export type AppEventOf<K extends AppEventKind> = Extract<AppEvent, { readonly kind: K }>;
export type Unsubscribe = () => void;

/** Something that tells listeners of its events: what the controls need to follow the app. */
export interface AppEvents {
  on<K extends AppEventKind>(kind: K, listener: (event: AppEventOf<K>) => void): Unsubscribe;
}

export class EventHub implements AppEvents {
  private readonly listeners = new Map<AppEventKind, Set<(event: AppEvent) => void>>();

  on<K extends AppEventKind>(kind: K, listener: (event: AppEventOf<K>) => void): Unsubscribe {
    const heard = listener as (event: AppEvent) => void;
    const set = this.listeners.get(kind) ?? new Set();
    this.listeners.set(kind, set.add(heard));
    return () => void set.delete(heard);
  }

  emit(event: AppEvent): void {
    for (const listener of [...(this.listeners.get(event.kind) ?? [])]) listener(event);
  }
}
