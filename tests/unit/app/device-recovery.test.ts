// Device-loss recovery: a rebuild that fails is tried again after a growing pause, calls wait on
// `pending` meanwhile, and only the last failure says the GPU is gone.

import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { DeviceRecovery } from '../../../src/app/device-recovery';

const lostInfo = { reason: 'unknown', message: 'test' } as GPUDeviceLostInfo;

describe('DeviceRecovery', () => {
  beforeEach(() => {
    vi.useFakeTimers();
    vi.spyOn(console, 'warn').mockImplementation(() => undefined);
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.restoreAllMocks();
  });

  it('is pending while it rebuilds and done after the first rebuild that works', async () => {
    let tries = 0;
    const gone = vi.fn();
    const recovery = new DeviceRecovery(() => {
      tries += 1;
      return tries < 2 ? Promise.reject(new Error('no adapter')) : Promise.resolve();
    }, gone);
    expect(recovery.pending).toBeNull();
    recovery.lost(lostInfo);
    const pending = recovery.pending;
    expect(pending).not.toBeNull();
    await vi.advanceTimersByTimeAsync(200);
    await pending;
    expect(tries).toBe(2);
    expect(gone).not.toHaveBeenCalled();
    expect(recovery.pending).toBeNull();
  });

  it('pauses 200 ms, then 400 ms, between three tries, and then says why the GPU is gone', async () => {
    let tries = 0;
    const gone = vi.fn();
    const recovery = new DeviceRecovery(() => {
      tries += 1;
      return Promise.reject(new Error(`try ${tries} failed`));
    }, gone);
    recovery.lost(lostInfo);
    const pending = recovery.pending;
    await vi.advanceTimersByTimeAsync(199);
    expect(tries).toBe(1);
    await vi.advanceTimersByTimeAsync(1);
    expect(tries).toBe(2);
    await vi.advanceTimersByTimeAsync(400);
    await pending;
    expect(tries).toBe(3);
    expect(gone).toHaveBeenCalledWith('The GPU was lost and could not be recovered: try 3 failed');
    expect(recovery.pending).toBeNull();
  });
});
