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
  const x1 = q1[0],
    y1 = q1[1],
    z1 = q1[2],
    s1 = q1[3];
  const x2 = q2[0],
    y2 = q2[1],
    z2 = q2[2],
    s2 = q2[3];
  // Half of q₁q₂ − q₂q₁: the cross product of the vector parts.
  const cross = Math.hypot(y1 * z2 - z1 * y2, z1 * x2 - x1 * z2, x1 * y2 - y1 * x2);
  if (cross <= eps) {
    const nullTurn = Math.hypot(x1, y1, z1) <= eps || Math.hypot(x2, y2, z2) <= eps;
    return { kind: 'equal', reason: nullTurn ? 'null-turn' : 'same-axis' };
  }
  // Half of q₁q₂ + q₂q₁.
  const sum = Math.hypot(
    s1 * s2 - (x1 * x2 + y1 * y2 + z1 * z2),
    s1 * x2 + s2 * x1,
    s1 * y2 + s2 * y1,
    s1 * z2 + s2 * z1,
  );
  if (sum <= eps) return { kind: 'opposite', reason: 'perpendicular-half-turns' };
  return { kind: 'different' };
}
