// A lost GPU device (a GPU reset, a driver update, the browser reclaiming it) is replaced: the
// app's `restore` builds a new device and every resource on it, tried up to ATTEMPTS times with a
// growing pause. Calls made meanwhile wait for `pending`; only when every try fails is the GPU
// gone for good, and `gone` is told why.

/** Tries at rebuilding before the GPU counts as gone. */
const ATTEMPTS = 3;
/** The pause before try k + 1 is k times this: a GPU process that restarts needs a moment. */
const PAUSE_MS = 200;

export class DeviceRecovery {
  /** Pending while a lost device is being replaced. */
  pending: Promise<void> | null = null;

  constructor(
    private readonly restore: () => Promise<void>,
    private readonly gone: (message: string) => void,
  ) {}

  /** Starts replacing the device that `info` says was lost. */
  lost(info: GPUDeviceLostInfo): void {
    console.warn(`The GPU device was lost (${info.reason || 'unknown'}: ${info.message}); rebuilding.`);
    this.pending = this.rebuild().finally(() => {
      this.pending = null;
    });
  }

  private async rebuild(): Promise<void> {
    for (let attempt = 1; attempt <= ATTEMPTS; attempt++) {
      try {
        await this.restore();
        return;
      } catch (error) {
        if (attempt === ATTEMPTS) {
          this.gone(`The GPU was lost and could not be recovered: ${(error as Error).message}`);
          return;
        }
        await new Promise((resolve) => setTimeout(resolve, PAUSE_MS * attempt));
      }
    }
  }
}
