/**
 * Great circles of S³ and how to draw them in 3D (lecture, "Hiperesferas" and "Interpolação de
 * quatérnios"). A great circle is written c(s) = cos s · start + sin s · tangent, with start and
 * tangent unit and perpendicular in ℝ⁴; s is the 4D distance (arc length) from start. Walking from
 * q along exp(s u) q, u a unit pure quaternion, is such a circle with tangent u q, and the 3D
 * orientation turns by 2s about u.
 *
 * Drawing uses `stereographicProjection` (from −1). Near −1 the picture runs off to infinity, so
 * arcs are clipped to a ball: the projected distance of a unit q is √((1 − w)/(1 + w)), which only
 * grows as w falls, so "inside the ball of radius R" is "w ≥ (1 − R²)/(1 + R²)" on S³.
 */
import type { quat, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { length4 } from './internal';
import { stereographicProjection } from './sphere';

/** The point c(s) = cos s · start + sin s · tangent of a great circle of S³. */
export function greatCirclePoint(
  out: quat,
  start: ReadonlyQuat,
  tangent: ReadonlyQuat,
  sInRadians: number,
): quat {
  const c = Math.cos(sInRadians),
    s = Math.sin(sInRadians);
  const x = c * start[0] + s * tangent[0],
    y = c * start[1] + s * tangent[1],
    z = c * start[2] + s * tangent[2],
    w = c * start[3] + s * tangent[3];
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

/**
 * The unit tangent at q of the great circle exp(s u) q: the product u q with u = ⟨0, axis⟩.
 * Expects a unit q and a unit axis; (u q)·q = Re(u q q*) = Re(u) = 0, so it is perpendicular to q.
 */
export function tangentAlongAxis(out: quat, q: ReadonlyQuat, axis: ReadonlyVec3): quat {
  const ux = axis[0],
    uy = axis[1],
    uz = axis[2];
  const qx = q[0],
    qy = q[1],
    qz = q[2],
    qw = q[3];
  // ⟨0, u⟩ ⟨qw, v⟩ = ⟨−u·v, qw u + u × v⟩.
  out[0] = qw * ux + (uy * qz - uz * qy);
  out[1] = qw * uy + (uz * qx - ux * qz);
  out[2] = qw * uz + (ux * qy - uy * qx);
  out[3] = -(ux * qx + uy * qy + uz * qz);
  return out;
}

/**
 * The great arc from a to b: writes its unit tangent at a (the direction of b − (a·b) a) into out
 * and returns its length Ω in [0, π], 2 atan2(|a − b|, |a + b|) (exact near 0 and π). Expects unit
 * a and b. When b = ±a every great circle through a joins them: the tangent a·(−k) is taken, the
 * same one `slerp` walks.
 */
export function greatArcBetween(out: quat, a: ReadonlyQuat, b: ReadonlyQuat): number {
  const ax = a[0],
    ay = a[1],
    az = a[2],
    aw = a[3];
  const bx = b[0],
    by = b[1],
    bz = b[2],
    bw = b[3];
  const cosine = ax * bx + ay * by + az * bz + aw * bw;
  let px = bx - cosine * ax,
    py = by - cosine * ay,
    pz = bz - cosine * az,
    pw = bw - cosine * aw;
  // Once more, so the tangent stays perpendicular to a however nearly b = ±a.
  const along = px * ax + py * ay + pz * az + pw * aw;
  px -= along * ax;
  py -= along * ay;
  pz -= along * az;
  pw -= along * aw;
  let length = length4(px, py, pz, pw);
  if (!(length > 1e-12)) {
    px = -ay;
    py = ax;
    pz = -aw;
    pw = az;
    length = 1;
  }
  out[0] = px / length;
  out[1] = py / length;
  out[2] = pz / length;
  out[3] = pw / length;
  const difference = length4(ax - bx, ay - by, az - bz, aw - bw);
  const sum = length4(ax + bx, ay + by, az + bz, aw + bw);
  return 2 * Math.atan2(difference, sum);
}

/** The scalar part w at which a unit quaternion projects to distance `radius` from the origin. */
export function scalarAtProjectedRadius(radius: number): number {
  return (1 - radius * radius) / (1 + radius * radius);
}

/** A great arc drawn in 3D: the pieces inside the ball, and where it leaves or enters the ball. */
export interface ProjectedArc {
  /** Polylines, packed x, y, z, each wholly inside the ball (on its surface at cut ends). */
  readonly pieces: number[][];
  /** Points on the ball's surface where the arc runs out toward −1 (or comes back from it). */
  readonly cuts: [number, number, number][];
}

/**
 * Samples of a drawn arc at most this far apart in 4D (3°). Inside the clipping ball of radius 2
 * the projection stretches a step by at most (1 + 2²)/2 = 2.5, and a projected great circle has a
 * radius of at least 1, so a chord strays from the circle by under 0.003 units: a third of a pixel
 * at the slide's scale. Finer steps only add triangles (1.5° cost the hyperspheres slide 1.5k
 * triangles and about 1 ms a frame on SwiftShader).
 */
export const ARC_STEP = (3 * Math.PI) / 180;

/**
 * The great arc c(s), s from `from` to `to` (radians, either order), projected stereographically
 * and clipped to the ball of `clipRadius` about the origin. Samples are at most `step` apart in 4D;
 * where the arc crosses the ball's surface the crossing is found by bisection on s, so the pieces
 * end on the surface. Every number is finite. Expects unit, perpendicular start and tangent.
 */
export function projectGreatArc(
  start: ReadonlyQuat,
  tangent: ReadonlyQuat,
  from: number,
  to: number,
  clipRadius: number,
  step = ARC_STEP,
): ProjectedArc {
  const minimumW = scalarAtProjectedRadius(clipRadius);
  const count = Math.max(1, Math.ceil(Math.abs(to - from) / step));
  const point = new Float64Array(4);
  const projected = new Float64Array(3);
  const pieces: number[][] = [];
  const cuts: [number, number, number][] = [];
  let piece: number[] | null = null;
  const w = (s: number) => greatCirclePoint(point, start, tangent, s)[3];
  const push = (target: number[], s: number) => {
    greatCirclePoint(point, start, tangent, s);
    stereographicProjection(projected, point);
    target.push(projected[0] as number, projected[1] as number, projected[2] as number);
  };
  const crossing = (inside: number, outside: number) => {
    for (let k = 0; k < 40; k++) {
      const middle = (inside + outside) / 2;
      if (w(middle) >= minimumW) inside = middle;
      else outside = middle;
    }
    return inside;
  };
  const cutAt = (target: number[]) => {
    const n = target.length;
    cuts.push([target[n - 3] as number, target[n - 2] as number, target[n - 1] as number]);
  };
  let previous = from;
  let previousInside = w(from) >= minimumW;
  if (previousInside) {
    piece = [];
    push(piece, from);
  }
  for (let k = 1; k <= count; k++) {
    const s = from + ((to - from) * k) / count;
    const inside = w(s) >= minimumW;
    if (inside && previousInside && piece) {
      push(piece, s);
    } else if (inside && !previousInside) {
      piece = [];
      push(piece, crossing(s, previous));
      cutAt(piece);
      push(piece, s);
    } else if (!inside && previousInside && piece) {
      push(piece, crossing(previous, s));
      cutAt(piece);
      if (piece.length >= 6) pieces.push(piece);
      piece = null;
    } else if (!inside && !previousInside) {
      // Both ends outside: the arc may still dip into the ball between them (a short dip, since
      // the samples are close); look at the middle.
      const middle = (previous + s) / 2;
      if (w(middle) >= minimumW) {
        const dip: number[] = [];
        push(dip, crossing(middle, previous));
        cutAt(dip);
        push(dip, middle);
        push(dip, crossing(middle, s));
        cutAt(dip);
        pieces.push(dip);
      }
    }
    previous = s;
    previousInside = inside;
  }
  if (piece && piece.length >= 6) pieces.push(piece);
  return { pieces, cuts };
}

/**
 * A projected point kept inside the ball of `clipRadius`: out is p itself, or p pulled in along its
 * direction to the ball's surface. Returns p's distance from the origin (finite: the projection
 * never gives more than `STEREOGRAPHIC_INFINITY`).
 */
export function clipToBall(out: vec3, p: ReadonlyVec3, clipRadius: number): number {
  const x = p[0],
    y = p[1],
    z = p[2];
  const distance = Math.sqrt(x * x + y * y + z * z);
  const scale = distance > clipRadius ? clipRadius / distance : 1;
  out[0] = x * scale;
  out[1] = y * scale;
  out[2] = z * scale;
  return distance;
}
