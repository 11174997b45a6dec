/**
 * Shoemake's arcball ("ARCBALL: A User Interface for Specifying Three-Dimensional Orientation Using
 * a Mouse", Graphics Interface 1992): the pure geometry. A drag from point p0 to p1 on the ball
 * turns the object by q = p1 p0*, twice the arc, about p0 × p1.
 */
import type { quat, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { length2, length3 } from './internal';
import { conjugate, hamilton, normalizeQuat, quatFromMat3, rotateVec3 } from './quat';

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

const dragTurn: quat = new Float64Array(4);
const viewToWorldInverse: quat = new Float64Array(4);

/**
 * The orientation after a drag from `from` to `to` (ball points in view coordinates: x right, y up,
 * z toward the viewer), starting from `start` (world coordinates): q = (C r C*) start, with
 * r = to · from* the drag's turn in view coordinates and C the camera's rotation from view to world
 * (both unit). Always composed from the orientation the drag started at, so going back to `from`
 * gives back `start` with no drift, however long the drag. Normalized. `out` may be `start`.
 */
export function arcballOrientation(
  out: quat,
  start: ReadonlyQuat,
  viewToWorld: ReadonlyQuat,
  from: ReadonlyVec3,
  to: ReadonlyVec3,
): quat {
  arcballRotation(dragTurn, from, to);
  conjugate(viewToWorldInverse, viewToWorld);
  // C r C*: the same turn, its axis carried from view into world coordinates.
  hamilton(dragTurn, viewToWorld, dragTurn);
  hamilton(dragTurn, dragTurn, viewToWorldInverse);
  hamilton(out, dragTurn, start);
  return normalizeQuat(out, out);
}

/** Shoemake's axis sets: the camera's (the screen's), the object's own, or the world's. */
export type ConstraintFrame = 'camera' | 'body' | 'world';

const toView: quat = new Float64Array(4);
const unitAxis: vec3 = new Float64Array(3);

/**
 * The three axes of a constraint frame in view coordinates, written into `out[0..2]`: the camera's
 * x, y, z as they are; the world's as C* eᵢ; the body's as C* R eᵢ, R the object's `orientation`
 * (C the unit view-to-world rotation). The axes are unit and right-handed.
 */
export function constraintAxes(
  out: readonly [vec3, vec3, vec3],
  frame: ConstraintFrame,
  viewToWorld: ReadonlyQuat,
  orientation: ReadonlyQuat,
): readonly [vec3, vec3, vec3] {
  conjugate(toView, viewToWorld);
  if (frame === 'body') hamilton(toView, toView, orientation);
  for (let i = 0; i < 3; i++) {
    unitAxis[0] = i === 0 ? 1 : 0;
    unitAxis[1] = i === 1 ? 1 : 0;
    unitAxis[2] = i === 2 ? 1 : 0;
    const axis = out[i] as vec3;
    if (frame === 'camera') {
      axis[0] = unitAxis[0];
      axis[1] = unitAxis[1];
      axis[2] = unitAxis[2];
    } else rotateVec3(axis, toView, unitAxis);
  }
  return out;
}

/**
 * The point a fraction t ∈ [0, 1] of the way along the shorter great-circle arc between the unit
 * vectors a and b (the drag's arc on the ball): slerp of vectors, sin((1−t)Ω)/sin Ω a +
 * sin(tΩ)/sin Ω b. Near Ω = 0 it lerps and normalizes; for opposite points (no shorter arc) it
 * turns about any axis perpendicular to a.
 */
export function arcPoint(out: vec3, a: ReadonlyVec3, b: ReadonlyVec3, t: number): vec3 {
  const cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cx = a[1] * b[2] - a[2] * b[1],
    cy = a[2] * b[0] - a[0] * b[2],
    cz = a[0] * b[1] - a[1] * b[0];
  const sin = length3(cx, cy, cz);
  const omega = Math.atan2(sin, cos);
  if (sin < 1e-9 && cos < 0) {
    // Opposite points: half a turn about a perpendicular axis, here (−a_y, a_x, 0) or e_x.
    let px = -a[1],
      py = a[0],
      pz = 0;
    if (length2(px, py) < 1e-9) {
      px = 0;
      py = -a[2];
      pz = a[1];
    }
    const length = length3(px, py, pz);
    px /= length;
    py /= length;
    pz /= length;
    // p × a, the direction the arc leaves a in.
    const dx = py * a[2] - pz * a[1],
      dy = pz * a[0] - px * a[2],
      dz = px * a[1] - py * a[0];
    const angle = t * Math.PI;
    out[0] = Math.cos(angle) * a[0] + Math.sin(angle) * dx;
    out[1] = Math.cos(angle) * a[1] + Math.sin(angle) * dy;
    out[2] = Math.cos(angle) * a[2] + Math.sin(angle) * dz;
    return out;
  }
  let wa: number, wb: number;
  if (sin < 1e-9) {
    wa = 1 - t;
    wb = t;
  } else {
    wa = Math.sin((1 - t) * omega) / sin;
    wb = Math.sin(t * omega) / sin;
  }
  const x = wa * a[0] + wb * b[0],
    y = wa * a[1] + wb * b[1],
    z = wa * a[2] + wb * b[2];
  const length = length3(x, y, z) || 1;
  out[0] = x / length;
  out[1] = y / length;
  out[2] = z / length;
  return out;
}

/**
 * The point at t ∈ [0, 1] along the front half (z ≥ 0) of the great circle perpendicular to the
 * unit axis: where a constrained drag can go, drawn on the ball as Shoemake did. It runs from one
 * crossing of the silhouette (z = 0) over the front to the other. For an axis along z the circle is
 * the silhouette itself, and t goes once around it.
 */
export function constraintArcPoint(out: vec3, axis: ReadonlyVec3, t: number): vec3 {
  const ax = axis[0],
    ay = axis[1],
    az = axis[2];
  // u = axis × e_z: the circle's point on the silhouette; w = axis × u: its top, on the front.
  let ux = ay,
    uy = -ax;
  const planar = length2(ux, uy);
  if (planar < 1e-12) {
    const angle = 2 * Math.PI * t;
    out[0] = Math.cos(angle);
    out[1] = Math.sin(angle);
    out[2] = 0;
    return out;
  }
  ux /= planar;
  uy /= planar;
  let wx = -az * uy,
    wy = az * ux,
    wz = ax * uy - ay * ux;
  if (wz < 0) {
    wx = -wx;
    wy = -wy;
    wz = -wz;
  }
  const angle = Math.PI * t;
  const c = Math.cos(angle),
    s = Math.sin(angle);
  out[0] = c * ux + s * wx;
  out[1] = c * uy + s * wy;
  out[2] = s * wz;
  return out;
}

/** The camera's rotation from view coordinates (x right, y up, z toward the viewer) to world. */
export function viewToWorldOf(azimuth: number, elevation: number): Float64Array {
  // lookAt with Z up: back = toward the eye, right = up × back, up' = back × right.
  const back = [
    Math.cos(elevation) * Math.cos(azimuth),
    Math.cos(elevation) * Math.sin(azimuth),
    Math.sin(elevation),
  ];
  const right = [-Math.sin(azimuth), Math.cos(azimuth), 0];
  const up = [
    (back[1] as number) * (right[2] as number) - (back[2] as number) * (right[1] as number),
    (back[2] as number) * (right[0] as number) - (back[0] as number) * (right[2] as number),
    (back[0] as number) * (right[1] as number) - (back[1] as number) * (right[0] as number),
  ];
  return quatFromMat3(new Float64Array(4), [...right, ...up, ...back]) as Float64Array;
}
