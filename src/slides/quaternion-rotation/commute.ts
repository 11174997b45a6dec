/**
 * How q₁q₂ compares with q₂q₁, and why. With q₁ = ⟨s₁, v₁⟩ and q₂ = ⟨s₂, v₂⟩ the Hamilton product
 * gives
 *
 *   q₁q₂ − q₂q₁ = ⟨0, 2 v₁ × v₂⟩,
 *   q₁q₂ + q₂q₁ = 2 ⟨s₁s₂ − v₁ · v₂, s₁v₂ + s₂v₁⟩.
 *
 * So the two orders give the same quaternion exactly when v₁ × v₂ = 0: the axes lie on one line, or
 * a vector part is zero (a turn by 0° or 360°, q = ±1). They give opposite quaternions, and so the
 * same rotation, exactly when both parts of the sum vanish. With v₁ × v₂ ≠ 0, v₁ and v₂ are
 * independent, so s₁v₂ + s₂v₁ = 0 forces s₁ = s₂ = 0 (both are half turns), and then v₁ · v₂ = 0
 * (their axes are perpendicular): i j = k = −j i is the example. Every other pair gives two
 * different rotations. For unit quaternions |q₁q₂ − q₂q₁|² + |q₁q₂ + q₂q₁|² = 4, so the first two
 * cases never meet.
 */
import type { ReadonlyQuat } from 'gl-matrix';
import { hamilton } from '../../math/quat';

/** Scratch for the two products, allocated once. */
const ab = new Float64Array(4);
const ba = new Float64Array(4);

export type OrderComparison =
  /** q₁q₂ = q₂q₁, because the axes lie on one line (a₂ = ±a₁) or a turn is null (q = ±1). */
  | { readonly kind: 'equal'; readonly reason: 'same-axis' | 'null-turn' }
  /** q₁q₂ = −q₂q₁: the same rotation; only half turns about perpendicular axes do this. */
  | { readonly kind: 'opposite'; readonly reason: 'perpendicular-half-turns' }
  /** Two different rotations. */
  | { readonly kind: 'different' };

/**
 * Compares q₁q₂ with q₂q₁ for unit quaternions q₁ and q₂ ([x, y, z, w], the scalar last), each
 * test to `eps` (the products are unit, so an absolute tolerance is a relative one).
 */
export function compareOrders(q1: ReadonlyQuat, q2: ReadonlyQuat, eps = 1e-9): OrderComparison {
  hamilton(ab, q1, q2);
  hamilton(ba, q2, q1);
  let difference = 0;
  let sum = 0;
  for (let i = 0; i < 4; i++) {
    const a = ab[i] as number;
    const b = ba[i] as number;
    difference += (a - b) ** 2;
    sum += (a + b) ** 2;
  }
  // Half of |q₁q₂ − q₂q₁| is |v₁ × v₂|; half of |q₁q₂ + q₂q₁| vanishes only for the opposite case.
  if (Math.sqrt(difference) / 2 <= eps) {
    const nullTurn =
      Math.hypot(q1[0], q1[1], q1[2]) <= eps || Math.hypot(q2[0], q2[1], q2[2]) <= eps;
    return { kind: 'equal', reason: nullTurn ? 'null-turn' : 'same-axis' };
  }
  if (Math.sqrt(sum) / 2 <= eps) return { kind: 'opposite', reason: 'perpendicular-half-turns' };
  return { kind: 'different' };
}
