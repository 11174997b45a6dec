/**
 * A walker on the unit sphere, as pure math (no DOM, no GL). Its pose is one unit quaternion q:
 * the rotation that takes the world's axes to the walker's own, x′ = forward, y′ = left and
 * z′ = up, the outward normal, which is also where it stands (the airplane's convention: nose +X,
 * left wing +Y, fin +Z). Every move is a rotation about one of the walker's own axes, so the new
 * pose is q · r (r about a body axis), the same as R q with R about that axis in the world:
 * - forward by s turns about y′ (left) by +s, back by −s: z′ tips toward x′;
 * - a side step left by s turns about x′ (forward) by −s, right by +s: z′ tips toward y′;
 * - turning left by a turns about z′ (up) by +a, right by −a: x′ swings toward y′.
 * A step is a rotation about an axis perpendicular to where the walker stands, which carries the
 * frame along the great circle without twisting it (parallel transport); a turn is about the
 * normal, which leaves the walker in place.
 */
import type { quat, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import {
  composeRotations,
  conjugate,
  hamilton,
  quatFromAxisAngle,
  quatFromMat3,
  rotateVec3,
} from '../../math/quat';
import { greatCircleRotation } from '../../math/sphere';

export const MOVES = [
  'forward',
  'back',
  'step-left',
  'step-right',
  'turn-left',
  'turn-right',
] as const;
export type MoveKind = (typeof MOVES)[number];

/** The walker's axes by index: 0 = x′ forward, 1 = y′ left, 2 = z′ up. */
export type BodyAxis = 0 | 1 | 2;

const AXIS_OF: Record<MoveKind, BodyAxis> = {
  forward: 1,
  back: 1,
  'step-left': 0,
  'step-right': 0,
  'turn-left': 2,
  'turn-right': 2,
};
const SIGN_OF: Record<MoveKind, 1 | -1> = {
  forward: 1,
  back: -1,
  'step-left': -1,
  'step-right': 1,
  'turn-left': 1,
  'turn-right': -1,
};

/** The body axis a move turns about and the sign of its angle (angle = sign × step size). */
export function moveAxis(kind: MoveKind): { readonly axis: BodyAxis; readonly sign: 1 | -1 } {
  return { axis: AXIS_OF[kind], sign: SIGN_OF[kind] };
}

/** Whether a move turns the walker on the spot (about its normal) rather than stepping. */
export function isTurn(kind: MoveKind): boolean {
  return AXIS_OF[kind] === 2;
}

const UNIT_AXES: readonly ReadonlyVec3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/** out = the move as a rotation in the walker's own frame: about its axis by sign × size. */
export function bodyRotation(out: quat, kind: MoveKind, sizeInRadians: number): quat {
  return quatFromAxisAngle(
    out,
    UNIT_AXES[AXIS_OF[kind]] as ReadonlyVec3,
    SIGN_OF[kind] * sizeInRadians,
  );
}

const scratch: quat = new Float64Array(4);

/** out = pose · r: the pose after the move (kept unit). `out` may be `pose`. */
export function applyMove(
  out: quat,
  pose: ReadonlyQuat,
  kind: MoveKind,
  sizeInRadians: number,
): quat {
  bodyRotation(scratch, kind, sizeInRadians);
  return composeRotations(out, pose, scratch);
}

/** out = one of the walker's axes in world coordinates: a column of its rotation matrix. */
export function frameAxis(out: vec3, pose: ReadonlyQuat, axis: BodyAxis): vec3 {
  return rotateVec3(out, pose, UNIT_AXES[axis] as ReadonlyVec3);
}

/** The angle between two unit vectors, atan2(|a × b|, a · b): exact near 0 and near π. */
export function arcBetween(a: ReadonlyVec3, b: ReadonlyVec3): number {
  const cx = a[1] * b[2] - a[2] * b[1],
    cy = a[2] * b[0] - a[0] * b[2],
    cz = a[0] * b[1] - a[1] * b[0];
  return Math.atan2(Math.hypot(cx, cy, cz), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

/** x wrapped into (−π, π]. */
export function principalAngle(x: number): number {
  const turns = Math.round(x / (2 * Math.PI));
  let y = x - turns * 2 * Math.PI;
  if (y <= -Math.PI) y += 2 * Math.PI;
  if (y > Math.PI) y -= 2 * Math.PI;
  return y;
}

/** Below this |a × b| (with a · b < 0) two positions count as antipodal: no one way back. */
export const ANTIPODAL = 1e-9;

const from: vec3 = new Float64Array(3);
const to: vec3 = new Float64Array(3);
const carried: quat = new Float64Array(4);
const difference: quat = new Float64Array(4);

/**
 * How far the walker's heading has turned from the start's, ψ in (−π, π] (positive = to the left),
 * with the start's frame carried to where the walker stands along the great circle between them
 * (the straight way, which does not twist it). Null at the start's antipode, where every great
 * circle leads back and none is the straight way.
 *
 * Steps carry the frame the same way, so ψ changes only by the turns made, plus the turn the
 * sphere itself adds around a loop: for the walk closed by the straight way back, ψ − Σ turns is
 * the area it encloses (counter-clockwise positive, modulo 2π; Gauss–Bonnet on the unit sphere).
 */
export function headingFromStart(pose: ReadonlyQuat, start: ReadonlyQuat): number | null {
  frameAxis(from, start, 2);
  frameAxis(to, pose, 2);
  const sine = Math.hypot(
    from[1] * to[2] - from[2] * to[1],
    from[2] * to[0] - from[0] * to[2],
    from[0] * to[1] - from[1] * to[0],
  );
  const cosine = from[0] * to[0] + from[1] * to[1] + from[2] * to[2];
  if (sine < ANTIPODAL && cosine < 0) return null;
  greatCircleRotation(carried, from, to);
  hamilton(carried, carried, start);
  // (T start)⁻¹ pose: a turn about the walker's up axis z′ alone (both frames share z′).
  hamilton(difference, conjugate(difference, carried), pose);
  return principalAngle(2 * Math.atan2(difference[2] as number, difference[3] as number));
}

/**
 * Points along the walker's path during a move (unit vectors, excluding where it began, every
 * `spacingInRadians` at most); a turn does not move it and gives none.
 */
export function pathOfMove(
  pose: ReadonlyQuat,
  kind: MoveKind,
  sizeInRadians: number,
  spacingInRadians: number,
): vec3[] {
  if (isTurn(kind) || !(sizeInRadians > 0)) return [];
  const count = Math.max(1, Math.ceil(sizeInRadians / spacingInRadians));
  const points: vec3[] = [];
  const partial: quat = new Float64Array(4);
  for (let k = 1; k <= count; k++) {
    applyMove(partial, pose, kind, (k / count) * sizeInRadians);
    points.push(frameAxis(new Float64Array(3), partial, 2));
  }
  return points;
}

/**
 * The unit quaternion of the frame with these forward and up directions (made orthonormal: up is
 * kept, forward projected onto the plane under it), left = up × forward.
 */
export function poseFromFrame(
  forward: ReadonlyVec3,
  up: ReadonlyVec3,
): [number, number, number, number] {
  const u = normalized([up[0], up[1], up[2]]);
  const along = forward[0] * u[0] + forward[1] * u[1] + forward[2] * u[2];
  const f = normalized([
    forward[0] - along * u[0],
    forward[1] - along * u[1],
    forward[2] - along * u[2],
  ]);
  const l: [number, number, number] = [
    u[1] * f[2] - u[2] * f[1],
    u[2] * f[0] - u[0] * f[2],
    u[0] * f[1] - u[1] * f[0],
  ];
  const q = quatFromMat3(new Float64Array(4), [...f, ...l, ...u]);
  return [q[0] as number, q[1] as number, q[2] as number, q[3] as number];
}

function normalized(v: [number, number, number]): [number, number, number] {
  const length = Math.hypot(v[0], v[1], v[2]);
  return length > 0 ? [v[0] / length, v[1] / length, v[2] / length] : [0, 0, 1];
}
