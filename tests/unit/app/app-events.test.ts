// The app's one way to tell listeners: each hears only its own kind of event, in the order added,
// until it unsubscribes.

import { describe, expect, it } from 'vitest';
import { EventHub } from '../../../src/app/app-events';
import { DEFAULT_STATE } from '../../../src/scene/state';

describe('EventHub', () => {
  it('tells each listener only the events of its kind, in the order the listeners were added', () => {
    const hub = new EventHub();
    const heard: string[] = [];
    hub.on('state', ({ state }) => heard.push(`first state ${state.pattern}`));
    hub.on('notice', ({ message, about }) => heard.push(`notice ${message} ${about ?? '-'}`));
    hub.on('state', () => heard.push('second state'));
    hub.emit({ kind: 'state', state: DEFAULT_STATE });
    hub.emit({ kind: 'notice', message: 'reset', about: 'pattern' });
    hub.emit({ kind: 'fatal', message: 'nobody listens' });
    expect(heard).toEqual(['first state checkered', 'second state', 'notice reset pattern']);
  });

  it('stops telling a listener once it unsubscribes, from inside its own call or after', () => {
    const hub = new EventHub();
    const heard: number[] = [];
    const stopFirst = hub.on('frame', ({ milliseconds }) => {
      heard.push(milliseconds);
      stopFirst();
    });
    const stopSecond = hub.on('frame', ({ milliseconds }) => heard.push(-milliseconds));
    hub.emit({ kind: 'frame', milliseconds: 1, gpu: true, scale: 1 });
    stopSecond();
    hub.emit({ kind: 'frame', milliseconds: 2, gpu: true, scale: 1 });
    expect(heard).toEqual([1, -1]);
  });
});
