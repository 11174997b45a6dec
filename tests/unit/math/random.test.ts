import { describe, expect, it } from 'vitest';
import { randomUnitQuat, seededRandom } from '../../../src/math';

describe('seeded randomness', () => {
  it('repeats for a seed, differs across seeds, stays in [0, 1)', () => {
    const a = seededRandom(42),
      b = seededRandom(42),
      c = seededRandom(43);
    const first = Array.from({ length: 1000 }, a);
    expect(Array.from({ length: 1000 }, b)).toEqual(first);
    expect(Array.from({ length: 1000 }, c)).not.toEqual(first);
    expect(first.every((x) => x >= 0 && x < 1)).toBe(true);
  });

  it('draws unit quaternions spread over all of S³', () => {
    const next = seededRandom(7);
    const sums = [0, 0, 0, 0];
    const n = 20000;
    for (let i = 0; i < n; i++) {
      const q = randomUnitQuat(new Float64Array(4), next);
      expect(Math.hypot(...q)).toBeCloseTo(1, 14);
      for (let k = 0; k < 4; k++) sums[k]! += q[k]! * q[k]!;
    }
    // Uniform on S³: each component's mean square is 1/4.
    for (const s of sums) expect(s / n).toBeCloseTo(0.25, 2);
  });
});
