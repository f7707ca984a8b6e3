// The diagnostics feature's entry, loaded on first use through src/app/feature-registry.ts: the
// benchmark's passes (the trivial pass, the peer, the solver alone) and the shader check behind
// torusApp.debug.

export { diagnosticsOf, type Diagnostics } from './diagnostics';
export type { SolverBenchResult } from './solver-bench';
