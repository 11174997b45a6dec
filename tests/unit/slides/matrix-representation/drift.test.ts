import { describe, expect, it } from 'vitest';
import { DriftRun, multiplyFloat32 } from '../../../../src/slides/matrix-representation/drift';

const deg = (d: number) => (d * Math.PI) / 180;
const settings = (steps: number, every: number) => ({
  stepAngle: deg(1),
  axis: [1, 2, 3] as const,
  steps,
  every,
  samples: 100,
});

describe('multiplyFloat32', () => {
  const a = Float32Array.of(0.1, 0.2, 0.3, -0.4, 0.5, 0.6, 0.7, -0.8, 0.9);
  const b = Float32Array.of(1.1, -1.2, 1.3, 1.4, 1.5, -1.6, 1.7, 1.8, 1.9);

  it('rounds every product and every sum to float32, as a float pipeline does', () => {
    const out = multiplyFloat32(new Float32Array(9), a, b);
    const f = Math.fround;
    for (let c = 0; c < 3; c++)
      for (let r = 0; r < 3; r++) {
        let sum = f(a[r]! * b[3 * c]!);
        sum = f(sum + f(a[3 + r]! * b[3 * c + 1]!));
        sum = f(sum + f(a[6 + r]! * b[3 * c + 2]!));
        expect(out[3 * c + r]).toBe(sum);
        // And it is the product to float32's precision, not double's.
        const exact = a[r]! * b[3 * c]! + a[3 + r]! * b[3 * c + 1]! + a[6 + r]! * b[3 * c + 2]!;
        expect(Math.abs(out[3 * c + r]! - exact)).toBeLessThan(1e-6);
      }
  });

  it('may write into either input', () => {
    const expected = multiplyFloat32(new Float32Array(9), a, b);
    expect(multiplyFloat32(a.slice(), a.slice(), b)).toEqual(expected);
    const intoB = b.slice();
    expect(multiplyFloat32(intoB, a, intoB)).toEqual(expected);
  });
});

describe('DriftRun', () => {
  it('drifts away from a rotation without repair, and stays at rounding level with it', () => {
    const run = new DriftRun(settings(100_000, 100));
    run.advance(Infinity);
    const at = (n: number) => run.curves.raw[run.curves.n.indexOf(n)]!;
    // Without repair the error grows with N: about tenfold for ten times the steps.
    expect(at(10_000).orthogonality).toBeGreaterThan(5 * at(1_000).orthogonality);
    expect(at(100_000).orthogonality).toBeGreaterThan(5 * at(10_000).orthogonality);
    expect(at(100_000).orthogonality).toBeGreaterThan(1e-3);
    expect(at(100_000).determinant).toBeGreaterThan(1e-3);
    // With it, every sample stays near float32's rounding (about 6·10⁻⁸).
    for (const e of run.curves.repaired) {
      expect(e.orthogonality).toBeLessThan(1e-6);
      expect(e.determinant).toBeLessThan(1e-6);
    }
  });

  it('repairs the matrix but not its angle: the rounded step turns slightly wrong', () => {
    const run = new DriftRun(settings(100_000, 1));
    run.advance(Infinity);
    const last = run.curves.repaired.at(-1)!;
    expect(last.orthogonality).toBeLessThan(1e-6);
    expect(last.angle).toBeGreaterThan(1e-6);
  });

  it('gives the same curves however the work is sliced', () => {
    const whole = new DriftRun(settings(20_000, 37));
    whole.advance(Infinity);
    const sliced = new DriftRun(settings(20_000, 37));
    let slices = 0;
    while (!sliced.advance(1_234)) slices++;
    expect(slices).toBeGreaterThan(10);
    expect(sliced.curves).toEqual(whole.curves);
    expect(sliced.raw).toEqual(whole.raw);
  });

  it('samples evenly up to N, and never more points than steps', () => {
    const run = new DriftRun(settings(1_000, 10));
    run.advance(Infinity);
    expect(run.curves.n).toHaveLength(100);
    expect(run.curves.n[0]).toBe(10);
    expect(run.curves.n.at(-1)).toBe(1_000);
    const few = new DriftRun({ ...settings(40, 10), samples: 100 });
    few.advance(Infinity);
    expect(few.curves.n).toEqual(Array.from({ length: 40 }, (_, i) => i + 1));
    expect(few.finished).toBe(true);
  });

  it('starts from an exact identity, with the step rounded to float32 once', () => {
    const run = new DriftRun(settings(10, 1));
    expect(Array.from(run.raw)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    for (const v of run.step) expect(Math.fround(v)).toBe(v);
    expect(run.errors(run.raw, 0)).toEqual({ orthogonality: 0, determinant: 0, angle: 0 });
  });
});
