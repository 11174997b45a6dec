/**
 * A gimbal: three nested rings, each turning about one axis inside the ring around it, that
 * realise an intrinsic Euler sequence (lecture, "Ângulos de Euler" and "Gimbal lock"). For the axis
 * order 'ABC' and angles (α, β, γ):
 *
 *   outer ring   q1 = qA(α)          turns about the world's A axis,
 *   middle ring  q2 = q1 qB(β)       turns about the outer ring's B axis,
 *   inner ring   q3 = q2 qC(γ)       turns about the middle ring's C axis, and carries the model,
 *
 * so the model's orientation q3 is intrinsic 'ABC' (α, β, γ) = RA(α) RB(β) RC(γ).
 *
 * Gimbal lock is when the inner ring's axis lines up with the outer ring's: both rings then turn
 * the model about the same line, and only α + γ (or α − γ) matters. That happens at β = ±π/2 for a
 * Tait–Bryan order (three different letters) and at β = 0 or π for a proper Euler one (ABA).
 */
import type { quat, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { quatFromAxisIndex, sequenceAxes, type AxisIndex } from './euler';
import type { AXIS_ORDERS } from './euler';
import { length3 } from './internal';
import { hamilton, rotateVec3 } from './quat';

/** One of the 12 intrinsic axis orders (upper case): a gimbal realises intrinsic sequences. */
export type AxisOrder = (typeof AXIS_ORDERS)[number];

/** The three rings, outer to inner. */
export type RingIndex = 0 | 1 | 2;

const elementary: quat = new Float64Array(4);
const unit: vec3 = new Float64Array(3);

/**
 * The orientation of each ring's frame, outer to inner, for angles (α, β, γ) in radians: the last
 * one is the model's. `out` holds three quaternions.
 */
export function gimbalFrames(
  out: readonly [quat, quat, quat],
  angles: ReadonlyVec3,
  order: AxisOrder,
): readonly [quat, quat, quat] {
  const [a, b, c] = sequenceAxes(order);
  quatFromAxisIndex(out[0], a, angles[0]);
  hamilton(out[1], out[0], quatFromAxisIndex(elementary, b, angles[1]));
  hamilton(out[2], out[1], quatFromAxisIndex(elementary, c, angles[2]));
  return out;
}

/**
 * The world direction of the axis ring `ring` turns about, given the frames of `gimbalFrames`: the
 * outer ring's is the world's first axis, each inner ring's is carried by the ring around it.
 */
export function ringAxis(
  out: vec3,
  frames: readonly [ReadonlyQuat, ReadonlyQuat, ReadonlyQuat],
  order: AxisOrder,
  ring: RingIndex,
): vec3 {
  const axis = sequenceAxes(order)[ring];
  unit[0] = unit[1] = unit[2] = 0;
  unit[axis] = 1;
  if (ring === 0) {
    out[0] = unit[0];
    out[1] = unit[1];
    out[2] = unit[2];
    return out;
  }
  return rotateVec3(out, frames[ring - 1] as ReadonlyQuat, unit);
}

/**
 * Which coordinate axis ring `ring` holds its inner neighbour by (or, for the inner ring, the
 * model): with its own axis it spans the ring's plane. The outer ring holds the middle ring's axis,
 * the middle ring the inner ring's, and the inner ring spans its own axis and the one axis that is
 * neither its nor the middle ring's. So at rest a Tait–Bryan gimbal's rings are at right angles.
 */
export function ringHeldAxis(order: AxisOrder, ring: RingIndex): AxisIndex {
  const [, b, c] = sequenceAxes(order);
  if (ring === 0) return b;
  if (ring === 1) return c;
  return (3 - b - c) as AxisIndex;
}

const first: vec3 = new Float64Array(3);
const last: vec3 = new Float64Array(3);
const frameScratch: readonly [quat, quat, quat] = [
  new Float64Array(4),
  new Float64Array(4),
  new Float64Array(4),
];

/**
 * How far the gimbal is from lock, as the angle between the outer and the inner ring's axes (as
 * lines, so in [0, π/2]): 0 at lock, π/2 when they are perpendicular. It depends on β alone:
 * |π/2 − |β|| for a Tait–Bryan order (|β| ≤ π), min(|β|, π − |β|) for a proper Euler one.
 */
export function lockAngle(angles: ReadonlyVec3, order: AxisOrder): number {
  outerInner(angles, order);
  return Math.atan2(measures[1] as number, Math.abs(measures[0] as number));
}

/**
 * Near the lock, whether the outer and inner axes point the same way (+1: the model depends on
 * α + γ) or opposite ways (−1: on α − γ). Perpendicular axes count as +1.
 */
export function lockSign(angles: ReadonlyVec3, order: AxisOrder): 1 | -1 {
  outerInner(angles, order);
  return (measures[0] as number) < 0 ? -1 : 1;
}

/** The dot product and the length of the cross product of the outer and inner axes. */
const measures = new Float64Array(2);

function outerInner(angles: ReadonlyVec3, order: AxisOrder): void {
  gimbalFrames(frameScratch, angles, order);
  ringAxis(first, frameScratch, order, 0);
  ringAxis(last, frameScratch, order, 2);
  measures[0] = first[0] * last[0] + first[1] * last[1] + first[2] * last[2];
  measures[1] = length3(
    first[1] * last[2] - first[2] * last[1],
    first[2] * last[0] - first[0] * last[2],
    first[0] * last[1] - first[1] * last[0],
  );
}

/**
 * The middle angle β of the lock nearest to `betaInRadians` (in [−π, π]): ±π/2 for a Tait–Bryan
 * order (+π/2 from β = 0), 0 or ±π for a proper Euler one.
 */
export function nearestLockBeta(betaInRadians: number, order: AxisOrder): number {
  const proper = order[0] === order[2];
  if (!proper) return betaInRadians < 0 ? -Math.PI / 2 : Math.PI / 2;
  if (Math.abs(betaInRadians) <= Math.PI / 2) return 0;
  return betaInRadians < 0 ? -Math.PI : Math.PI;
}

/**
 * The circle a point p traces when it turns about the line through the origin along the unit
 * vector `axis`: writes its centre, (p·a) a, to outCentre and returns its radius, |p − (p·a) a|.
 */
export function circleAbout(outCentre: vec3, p: ReadonlyVec3, axis: ReadonlyVec3): number {
  const along = p[0] * axis[0] + p[1] * axis[1] + p[2] * axis[2];
  outCentre[0] = along * axis[0];
  outCentre[1] = along * axis[1];
  outCentre[2] = along * axis[2];
  return length3(p[0] - outCentre[0], p[1] - outCentre[1], p[2] - outCentre[2]);
}
