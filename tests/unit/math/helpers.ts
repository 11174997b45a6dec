/** Shared arbitraries and comparisons for the math tests. */
import fc from 'fast-check';
import type { mat3, quat, ReadonlyMat3, ReadonlyQuat } from 'gl-matrix';
import { expect } from 'vitest';
import { sameRotation } from '../../../src/math';

export const RUNS = { numRuns: 1000 };

export const finite = (limit = 1e3) => fc.double({ min: -limit, max: limit, noNaN: true });
export const angle = () => fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

/** Any quaternion with components in [−2, 2], not too close to zero. */
export const anyQuat = () =>
  fc
    .tuple(finite(2), finite(2), finite(2), finite(2))
    .filter((q) => Math.hypot(...q) > 1e-3)
    .map((q) => Float64Array.from(q));

/** Unit quaternions, uniform enough over S³ for property tests. */
export const unitQuat = () =>
  anyQuat().map((q) => {
    const n = Math.hypot(...q);
    return Float64Array.from(q, (c) => c / n);
  });

export const vec3Arb = (limit = 10) =>
  fc.tuple(finite(limit), finite(limit), finite(limit)).map((v) => Float64Array.from(v));

export function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, eps = 1e-9) {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    const a = actual[i] as number;
    const e = expected[i] as number;
    if (!(Math.abs(a - e) <= eps * Math.max(1, Math.abs(e)))) {
      throw new Error(
        `component ${i}: got ${a}, expected ${e} (±${eps})\n  got      [${Array.from(actual).join(', ')}]\n  expected [${Array.from(expected).join(', ')}]`,
      );
    }
  }
}

export function expectSameRotation(actual: ReadonlyQuat, expected: ReadonlyQuat, eps = 1e-9) {
  if (!sameRotation(actual, expected, eps)) {
    throw new Error(
      `not the same rotation:\n  got      [${Array.from(actual).join(', ')}]\n  expected [${Array.from(expected).join(', ')}] (up to sign, ±${eps})`,
    );
  }
}

/** A row-major 3×3 (as SciPy and the lecture print matrices) as a column-major mat3. */
export function fromRows(rows: readonly (readonly number[])[]): mat3 {
  const m = new Float64Array(9);
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) m[3 * c + r] = rows[r]?.[c] as number;
  return m;
}

export function allFinite(values: ArrayLike<number>): boolean {
  return Array.from(values).every(Number.isFinite);
}

export const q = (x: number, y: number, z: number, w: number): quat => Float64Array.of(x, y, z, w);
export const deg = (d: number) => (d * Math.PI) / 180;

export function matrixDistance(a: ReadonlyMat3, b: ReadonlyMat3): number {
  let sum = 0;
  for (let i = 0; i < 9; i++) sum += ((a[i] as number) - (b[i] as number)) ** 2;
  return Math.sqrt(sum);
}
