/**
 * The paths of the Euler-interpolation slide, as pure math (no DOM, no WebGL): interpolating the
 * three Euler angles of two orientations one by one, in a chosen convention, against slerp; the
 * point of the model (its nose) traced along each path; and how long each path is.
 *
 * Two lengths are measured, because they tell different things:
 * - the rotation turned, Σ angle(q(tᵢ), q(tᵢ₊₁)): the length of the path among orientations. Slerp
 *   is the geodesic, so no path from A to B turns less (it turns exactly the angle between them).
 * - the nose's travel on its sphere, Σ angle(p(tᵢ), p(tᵢ₊₁)) for the unit nose directions. Slerp
 *   turns about one fixed axis n, so its nose draws an arc of a circle about n: a great circle only
 *   when the nose is perpendicular to n. The nose alone can travel less on another path (one that
 *   spends its turning rolling about the nose), so this length is not always shortest for slerp.
 */
import type { quat, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { axisAngleFromQuat, conjugate, dot4, hamilton, rotateVec3 } from '../../math/quat';
import { eulerFromQuat, quatFromEuler, wrapAngle, type EulerSequence } from '../../math/euler';
import { rotationAngleBetween } from '../../math/sphere';
import { slerp } from '../../math/interpolate';

/**
 * How the angles are interpolated: 'short' wraps each difference into [−π, π] first, so an angle
 * going from 170° to −170° turns 20° through ±180°; 'raw' takes the numbers as they are (340° back
 * through 0), as a program that lerps its stored angles would.
 */
export type AngleWrap = 'short' | 'raw';

/** An orientation as a function of t in [0, 1]; writes into out and returns it. */
export type OrientationPath = (out: quat, t: number) => quat;

/** The Euler angles of an interpolation: the start, and how much each angle changes up to t = 1. */
export interface EulerLerp {
  readonly sequence: EulerSequence;
  readonly start: vec3;
  readonly delta: vec3;
}

/**
 * The angles of a and b in the convention (in scipy's ranges, see `eulerFromQuat`), as a start
 * and a change; with 'short' each change is wrapped into [−π, π].
 */
export function eulerLerp(
  a: ReadonlyQuat,
  b: ReadonlyQuat,
  sequence: EulerSequence,
  wrap: AngleWrap,
): EulerLerp {
  const start = eulerFromQuat(new Float64Array(3), a, sequence);
  const end = eulerFromQuat(new Float64Array(3), b, sequence);
  const delta = new Float64Array(3);
  for (let i = 0; i < 3; i++) {
    const change = (end[i] as number) - (start[i] as number);
    delta[i] = wrap === 'short' ? wrapAngle(change) : change;
  }
  return { sequence, start, delta };
}

/** The angles at t: start + t · delta, each on its own. */
export function eulerAnglesAt(out: vec3, lerp: EulerLerp, t: number): vec3 {
  for (let i = 0; i < 3; i++) out[i] = (lerp.start[i] as number) + t * (lerp.delta[i] as number);
  return out;
}

/** The orientation path of an Euler interpolation. */
export function eulerPath(lerp: EulerLerp): OrientationPath {
  const angles = new Float64Array(3);
  return (out, t) => quatFromEuler(out, eulerAnglesAt(angles, lerp, t), lerp.sequence);
}

/** The slerp path from a to b (the shorter arc: the rotation that turns least). */
export function slerpPath(a: ReadonlyQuat, b: ReadonlyQuat): OrientationPath {
  return (out, t) => slerp(out, a, b, t, 'shortest');
}

/**
 * The fixed world axis slerp turns about, going from a to b (unit, into out), and the angle it
 * turns, in [0, π]: the axis–angle of b a⁻¹. For a = b the axis is (1, 0, 0) and the angle 0.
 */
export function slerpAxis(out: vec3, a: ReadonlyQuat, b: ReadonlyQuat): number {
  const relative = hamilton(new Float64Array(4), b, conjugate(new Float64Array(4), a));
  // The shorter way: q and −q are one rotation, and the one with q0 ≥ 0 turns at most π.
  if (dot4(a, b) < 0) for (let i = 0; i < 4; i++) relative[i] = -(relative[i] as number);
  return axisAngleFromQuat(out, relative);
}

/**
 * `count` points (count ≥ 2) of a path at t = 0, 1/(count − 1), …, 1: the point `body` (in the
 * model's coordinates) carried by each orientation, packed x, y, z in a Float64Array.
 */
export function tracePoint(path: OrientationPath, body: ReadonlyVec3, count: number): Float64Array {
  const points = new Float64Array(3 * count);
  const q = new Float64Array(4);
  const p = new Float64Array(3);
  for (let i = 0; i < count; i++) {
    rotateVec3(p, path(q, i / (count - 1)), body);
    points.set(p, 3 * i);
  }
  return points;
}

/**
 * The length of a polyline of points on a sphere about the origin, as the angle the direction
 * sweeps (radians): Σ atan2(|pᵢ × pᵢ₊₁|, pᵢ·pᵢ₊₁). Multiply by the radius for a distance.
 */
export function sphericalLength(points: Float64Array): number {
  let total = 0;
  for (let i = 3; i + 2 < points.length; i += 3) {
    const ax = points[i - 3] as number,
      ay = points[i - 2] as number,
      az = points[i - 1] as number;
    const bx = points[i] as number,
      by = points[i + 1] as number,
      bz = points[i + 2] as number;
    const cx = ay * bz - az * by,
      cy = az * bx - ax * bz,
      cz = ax * by - ay * bx;
    total += Math.atan2(Math.hypot(cx, cy, cz), ax * bx + ay * by + az * bz);
  }
  return total;
}

/**
 * The rotation a path turns in all, Σ angle(q(tᵢ), q(tᵢ₊₁)) over `steps` equal steps of t
 * (radians). Slerp's is exactly the angle between its ends; any other path's is at least that.
 */
export function rotationLength(path: OrientationPath, steps: number): number {
  const previous = new Float64Array(4);
  path(previous, 0);
  const next = new Float64Array(4);
  let total = 0;
  for (let i = 1; i <= steps; i++) {
    path(next, i / steps);
    total += rotationAngleBetween(previous, next);
    previous.set(next);
  }
  return total;
}

/**
 * How far the points stray from the plane {p : n·p = offset} (n unit): the largest |n·p − offset|.
 * With offset 0 the plane passes through the origin, and points on a sphere about the origin that
 * stay in it lie on a great circle.
 */
export function planeDistance(points: Float64Array, normal: ReadonlyVec3, offset: number): number {
  let worst = 0;
  for (let i = 0; i + 2 < points.length; i += 3) {
    const d =
      normal[0] * (points[i] as number) +
      normal[1] * (points[i + 1] as number) +
      normal[2] * (points[i + 2] as number) -
      offset;
    worst = Math.max(worst, Math.abs(d));
  }
  return worst;
}

/**
 * How close an Euler path comes to gimbal lock: the smallest distance to it (`gimbalLockDistance`:
 * |cos β| for Tait–Bryan, |sin β| for proper Euler, β the middle angle) over the path. The middle
 * angle changes linearly with t, so its extremes and the lock's angles inside its range decide.
 */
export function closestToLock(lerp: EulerLerp): number {
  const proper = lerp.sequence[0] === lerp.sequence[2];
  const from = lerp.start[1] as number;
  const to = from + (lerp.delta[1] as number);
  const low = Math.min(from, to),
    high = Math.max(from, to);
  // The lock: β = π/2 + kπ (Tait–Bryan) or β = kπ (proper Euler).
  const shift = proper ? 0 : Math.PI / 2;
  if (
    Math.floor((high - shift) / Math.PI) > Math.floor((low - shift) / Math.PI) ||
    Number.isInteger((low - shift) / Math.PI)
  )
    return 0;
  const distance = (beta: number) => Math.abs(proper ? Math.sin(beta) : Math.cos(beta));
  return Math.min(distance(low), distance(high));
}
