/**
 * Shoemake's arcball ("ARCBALL: A User Interface for Specifying Three-Dimensional Orientation Using
 * a Mouse", Graphics Interface 1992): the pure geometry. A drag from point p0 to p1 on the ball
 * turns the object by q = p1 p0*, twice the arc, about p0 × p1.
 */
import type { quat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { length2, length3 } from './internal';
import { normalizeQuat } from './quat';

/**
 * The point of the unit ball under screen coordinates (x, y) in [−1, 1]² (x right, y up, the ball's
 * centre at 0 and its silhouette at radius 1): (x, y, √(1 − x² − y²)) inside the ball. Outside it,
 * the nearest point of the silhouette (x, y, 0)/r, so a drag that leaves the ball keeps turning about
 * the view axis.
 */
export function arcballPoint(out: vec3, x: number, y: number): vec3 {
  const r2 = x * x + y * y;
  if (r2 <= 1) {
    out[0] = x;
    out[1] = y;
    out[2] = Math.sqrt(1 - r2);
  } else {
    const r = Math.sqrt(r2);
    out[0] = x / r;
    out[1] = y / r;
    out[2] = 0;
  }
  return out;
}

/**
 * The rotation of a drag from `from` to `to` (points on the unit ball): q = to · from* with both as
 * pure quaternions, which is ⟨from·to, from × to⟩, the rotation by twice the angle between them about
 * from × to. Normalized, so points slightly off the ball are fine; a zero point gives the identity.
 */
export function arcballRotation(out: quat, from: ReadonlyVec3, to: ReadonlyVec3): quat {
  const ax = from[0],
    ay = from[1],
    az = from[2];
  const bx = to[0],
    by = to[1],
    bz = to[2];
  out[0] = ay * bz - az * by;
  out[1] = az * bx - ax * bz;
  out[2] = ax * by - ay * bx;
  out[3] = ax * bx + ay * by + az * bz;
  return normalizeQuat(out, out);
}

/**
 * Constrains a ball point to the great circle perpendicular to a unit axis (Shoemake's
 * ConstrainToAxis): p minus its component along the axis, normalized, taken on the front half
 * (z ≥ 0) of the ball. When p lies on the axis, some point of that circle is returned.
 */
export function constrainToAxis(out: vec3, p: ReadonlyVec3, axis: ReadonlyVec3): vec3 {
  const ux = axis[0],
    uy = axis[1],
    uz = axis[2];
  const along = p[0] * ux + p[1] * uy + p[2] * uz;
  const x = p[0] - along * ux,
    y = p[1] - along * uy,
    z = p[2] - along * uz;
  const length = length3(x, y, z);
  if (length > 1e-12) {
    const s = (z < 0 ? -1 : 1) / length;
    out[0] = x * s;
    out[1] = y * s;
    out[2] = z * s;
    return out;
  }
  if (Math.abs(uz) >= 1 - 1e-12) {
    out[0] = 1;
    out[1] = 0;
    out[2] = 0;
    return out;
  }
  const planar = length2(ux, uy);
  out[0] = -uy / planar;
  out[1] = ux / planar;
  out[2] = 0;
  return out;
}

const constrained: vec3 = new Float64Array(3);

/**
 * The index of the axis whose constraint circle passes nearest to p (Shoemake's NearestConstraint):
 * the one whose constrained point has the largest dot product with p.
 */
export function nearestConstraintAxis(p: ReadonlyVec3, axes: readonly ReadonlyVec3[]): number {
  let bestIndex = 0;
  let bestDot = -Infinity;
  axes.forEach((axis, index) => {
    constrainToAxis(constrained, p, axis);
    const dot =
      p[0] * (constrained[0] as number) +
      p[1] * (constrained[1] as number) +
      p[2] * (constrained[2] as number);
    if (dot > bestDot) {
      bestDot = dot;
      bestIndex = index;
    }
  });
  return bestIndex;
}
