// Arithmetic with a chosen rounding, so one CPU twin of a shader routine runs both in double
// precision and in float32 emulation (every operation rounded with Math.fround, as on the GPU
// without fused multiply-adds).

export interface Arithmetic {
  readonly bits: 32 | 64;
  readonly round: (x: number) => number;
  readonly add: (a: number, b: number) => number;
  readonly sub: (a: number, b: number) => number;
  readonly mul: (a: number, b: number) => number;
  readonly div: (a: number, b: number) => number;
  readonly sqrt: (a: number) => number;
}

function arithmetic(bits: 32 | 64, round: (x: number) => number): Arithmetic {
  return {
    bits,
    round,
    add: (a, b) => round(a + b),
    sub: (a, b) => round(a - b),
    mul: (a, b) => round(a * b),
    div: (a, b) => round(a / b),
    sqrt: (a) => round(Math.sqrt(a)),
  };
}

export const FLOAT64 = arithmetic(64, (x) => x);
export const FLOAT32 = arithmetic(32, Math.fround);
