/**
 * Axis and angle back from a quaternion, two ways, in double or single precision (single emulated
 * by rounding every intermediate result with Math.fround, as a float32 pipeline would store it).
 *
 * - The lecture's: θ = 2 acos q0, a = v / sin(θ/2). Near θ = 0, q0 = cos(θ/2) ≈ 1 − θ²/8 and the
 *   digits of θ live below the rounding of 1: θ comes back wrong, then 0. The vector part still
 *   holds sin(θ/2) ≈ θ/2 ≠ 0, so the axis becomes v/0 (infinite), not 0/0: only the exact identity,
 *   v = 0, gives 0/0. Rounding can also leave q0 a hair above 1, outside acos's domain.
 * - The robust one (erratum 5): θ = 2 atan2(|v|, q0), a = v / |v|, any axis when |v| = 0. Both
 *   arguments keep their relative precision at every angle.
 */
export type Precision = 'float64' | 'float32';

export interface Recovered {
  /** The angle found (radians), or null where the formula has no answer. */
  readonly theta: number | null;
  /** The axis found, or null where the formula divides by 0. */
  readonly axis: readonly [number, number, number] | null;
  /**
   * Why something is missing: q0 outside [−1, 1]; sin(θ/2) = 0 under a vector part that is not zero
   * (v/0, an infinite axis); or the identity itself, v = 0 (0/0).
   */
  readonly reason?: 'acos-domain' | 'vector-over-zero' | 'zero-over-zero';
}

const rounder = (precision: Precision) =>
  precision === 'float32' ? Math.fround : (x: number) => x;

/**
 * q = ⟨cos(θ/2), a sin(θ/2)⟩ for a unit axis, stored [x, y, z, w] in the given precision (computed
 * in double, then each component rounded: a quaternion as a Float32Array would hold it).
 */
export function quatFromAxisAngleIn(
  axis: readonly [number, number, number],
  angleInRadians: number,
  precision: Precision,
): Float64Array {
  const r = rounder(precision);
  const s = Math.sin(angleInRadians / 2);
  return Float64Array.from([
    r(axis[0] * s),
    r(axis[1] * s),
    r(axis[2] * s),
    r(Math.cos(angleInRadians / 2)),
  ]);
}

/** The lecture's formula: θ = 2 acos q0, a = v / sin(θ/2). */
export function axisAngleByAcos(q: ArrayLike<number>, precision: Precision): Recovered {
  const r = rounder(precision);
  const q0 = q[3] as number;
  if (q0 > 1 || q0 < -1) return { theta: null, axis: null, reason: 'acos-domain' };
  const theta = r(2 * r(Math.acos(q0)));
  const s = r(Math.sin(r(theta / 2)));
  if (s === 0) {
    const vectorPart = (q[0] as number) !== 0 || (q[1] as number) !== 0 || (q[2] as number) !== 0;
    return { theta, axis: null, reason: vectorPart ? 'vector-over-zero' : 'zero-over-zero' };
  }
  return {
    theta,
    axis: [r((q[0] as number) / s), r((q[1] as number) / s), r((q[2] as number) / s)],
  };
}

/** The robust formula: θ = 2 atan2(|v|, q0), a = v / |v| (the x axis when |v| = 0: any will do). */
export function axisAngleByAtan2(q: ArrayLike<number>, precision: Precision): Recovered {
  const r = rounder(precision);
  const x = q[0] as number,
    y = q[1] as number,
    z = q[2] as number;
  const length = r(Math.hypot(x, y, z));
  const theta = r(2 * r(Math.atan2(length, q[3] as number)));
  if (length === 0) return { theta, axis: [1, 0, 0] };
  return { theta, axis: [r(x / length), r(y / length), r(z / length)] };
}

/** |found − exact| / |exact|. */
export function relativeError(found: number, exact: number): number {
  return Math.abs(found - exact) / Math.abs(exact);
}
