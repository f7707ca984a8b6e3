import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { BuildAhead, QUIET_MS, type BuildAheadHost } from '../../../src/app/build-ahead';
import { neighbourStates } from '../../../src/scene/neighbour-states';
import { DEFAULT_STATE, type SceneState } from '../../../src/scene/state';

/** A host that records what it was asked to build, quiet unless told otherwise. */
class RecordingHost {
  quiet = true;
  readonly calls: string[] = [];
  constructor(public state: SceneState = { ...DEFAULT_STATE, animate: false }) {}

  get parts(): BuildAheadHost {
    return {
      state: () => this.state,
      quiet: () => this.quiet,
      prepareLoop: () => this.record('loop'),
      loadPatterns: () => this.record('patterns'),
      warm: (next) => this.record(`warm ${JSON.stringify(changed(this.state, next))}`),
    };
  }

  private record(call: string): Promise<void> {
    this.calls.push(call);
    return Promise.resolve();
  }
}

const recordingHost = () => new RecordingHost();

const changed = (from: SceneState, to: SceneState) =>
  Object.fromEntries(Object.entries(to).filter(([k, v]) => from[k as keyof SceneState] !== v));

beforeEach(() => vi.useFakeTimers());
afterEach(() => vi.useRealTimers());

describe('BuildAhead', () => {
  it('waits for a quiet moment, then builds the loop, loads the patterns and warms each neighbour once', async () => {
    const host = recordingHost();
    const ahead = new BuildAhead(host.parts);
    ahead.touch();
    await vi.advanceTimersByTimeAsync(QUIET_MS - 1);
    expect(host.calls).toEqual([]);
    await vi.runAllTimersAsync();
    const neighbours = neighbourStates(host.state);
    expect(host.calls).toEqual([
      'loop',
      'patterns',
      ...neighbours.map((next) => `warm ${JSON.stringify(changed(host.state, next))}`),
    ]);
    expect(ahead.pending).toBe(false);
  });

  it('builds nothing while the host is busy or moving, and goes on once it is quiet', async () => {
    const host = recordingHost();
    host.quiet = false;
    const ahead = new BuildAhead(host.parts);
    ahead.touch();
    await vi.advanceTimersByTimeAsync(20 * QUIET_MS);
    expect(host.calls).toEqual([]);
    expect(ahead.pending).toBe(true);
    host.quiet = true;
    await vi.runAllTimersAsync();
    expect(host.calls[0]).toBe('loop');
  });

  it('pauses at each touch, and builds for a new state what it had not built', async () => {
    const host = recordingHost();
    const ahead = new BuildAhead(host.parts);
    ahead.touch();
    await vi.runAllTimersAsync();
    const before = host.calls.length;
    host.state = { ...host.state, view: 'normal' };
    ahead.touch();
    await vi.runAllTimersAsync();
    // The new state's moving frames, and its neighbours not warmed before (debug views without the shaded features).
    expect(host.calls[before]).toBe('loop');
    expect(host.calls.length).toBeGreaterThan(before + 1);
    expect(ahead.pending).toBe(false);
  });

  it('builds everything again after the device is rebuilt', async () => {
    const host = recordingHost();
    const ahead = new BuildAhead(host.parts);
    ahead.touch();
    await vi.runAllTimersAsync();
    const once = [...host.calls];
    ahead.forget();
    await vi.runAllTimersAsync();
    expect(host.calls).toEqual([...once, ...once]);
  });
});
