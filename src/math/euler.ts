/**
 * Euler angles in the 24 conventions of scipy.spatial.transform.Rotation: three axis letters, upper
 * case intrinsic (about the body's moving axes), lower case extrinsic (about the fixed world axes),
 * the angles in letter order, radians.
 *
 *   intrinsic 'XYZ' (a, b, c) = Rx(a) Ry(b) Rz(c)
 *   extrinsic 'xyz' (a, b, c) = Rz(c) Ry(b) Rx(a)
 *
 * so intrinsic 'XYZ' (a, b, c) is extrinsic 'zyx' (c, b, a).
 */
import type { mat3, quat, ReadonlyMat3, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { length2 } from './internal';
import { hamilton, identityQuat, mat3FromQuat, quatFromMat3 } from './quat';

/** The 6 Tait–Bryan and 6 proper Euler axis orders of the lecture (erratum 1: ZYX, not "ZYG"). */
export const AXIS_ORDERS = [
  'XYZ',
  'XZY',
  'YXZ',
  'YZX',
  'ZXY',
  'ZYX',
  'XYX',
  'XZX',
  'YXY',
  'YZY',
  'ZXZ',
  'ZYZ',
] as const;

/** The 24 conventions: each of the 12 orders intrinsic (upper case) and extrinsic (lower case). */
export const EULER_SEQUENCES = [
  ...AXIS_ORDERS,
  'xyz',
  'xzy',
  'yxz',
  'yzx',
  'zxy',
  'zyx',
  'xyx',
  'xzx',
  'yxy',
  'yzy',
  'zxz',
  'zyz',
] as const;

export type EulerSequence = (typeof EULER_SEQUENCES)[number];

/** One of the three coordinate axes, as an index: 0 = x, 1 = y, 2 = z. */
export type AxisIndex = 0 | 1 | 2;

interface SequenceInfo {
  readonly axes: readonly [AxisIndex, AxisIndex, AxisIndex];
  readonly intrinsic: boolean;
  readonly proper: boolean;
}

/** What each convention means, worked out once (the conversions then allocate nothing). */
const INFO = new Map<string, SequenceInfo>(
  EULER_SEQUENCES.map((seq) => {
    const lower = seq.toLowerCase();
    const axis = (i: number) => (lower.charCodeAt(i) - 120) as AxisIndex; // 'x' = 120
    return [
      seq,
      { axes: [axis(0), axis(1), axis(2)], intrinsic: seq !== lower, proper: seq[0] === seq[2] },
    ];
  }),
);

function info(seq: string): SequenceInfo {
  const found = INFO.get(seq);
  if (found) return found;
  throw new RangeError(
    `Unknown Euler sequence ${JSON.stringify(seq)}. Valid sequences: ` +
      `${EULER_SEQUENCES.join(', ')} (upper case intrinsic, lower case extrinsic).`,
  );
}

/** Whether the string is one of the 24 conventions. */
export function isEulerSequence(value: string): value is EulerSequence {
  return INFO.has(value);
}

/**
 * Checks a convention string at run time (for callers outside TypeScript and for URL input).
 * @throws RangeError naming the 24 valid conventions.
 */
export function parseEulerSequence(value: string): EulerSequence {
  info(value);
  return value as EulerSequence;
}

/** Whether the convention is intrinsic (upper case: rotations about the moving body axes). */
export function isIntrinsic(seq: EulerSequence): boolean {
  return info(seq).intrinsic;
}

/** Whether the convention is proper Euler (first and last axis the same) rather than Tait–Bryan. */
export function isProperEuler(seq: EulerSequence): boolean {
  return info(seq).proper;
}

/** The three axes of a convention as indices (0 = x, 1 = y, 2 = z), in letter order. */
export function sequenceAxes(seq: EulerSequence): readonly [AxisIndex, AxisIndex, AxisIndex] {
  return info(seq).axes;
}

/**
 * The elementary rotation about a coordinate axis as a quaternion: ⟨cos(θ/2), e sin(θ/2)⟩.
 */
export function quatFromAxisIndex(out: quat, axis: AxisIndex, angleInRadians: number): quat {
  identityQuat(out);
  out[axis] = Math.sin(angleInRadians / 2);
  out[3] = Math.cos(angleInRadians / 2);
  return out;
}

/**
 * The elementary rotation matrix about a coordinate axis (column-major), as the site's conventions
 * write them: Rx(a) = [[1,0,0],[0,c,−s],[0,s,c]], Ry(a) = [[c,0,s],[0,1,0],[−s,0,c]],
 * Rz(a) = [[c,−s,0],[s,c,0],[0,0,1]].
 */
export function mat3FromAxisIndex(out: mat3, axis: AxisIndex, angleInRadians: number): mat3 {
  const c = Math.cos(angleInRadians);
  const s = Math.sin(angleInRadians);
  const i = ((axis + 1) % 3) as AxisIndex;
  const j = ((axis + 2) % 3) as AxisIndex;
  for (let k = 0; k < 9; k++) out[k] = 0;
  out[axis * 4] = 1;
  // Column-major: entry (row r, column c) is out[3c + r]. The plane (i, j) turns by the angle.
  out[i * 4] = c;
  out[j * 4] = c;
  out[i * 3 + j] = s; // (row j, column i)
  out[j * 3 + i] = -s; // (row i, column j)
  return out;
}

const elementary: quat = new Float64Array(4);

/**
 * The rotation of Euler angles (radians, in letter order) in the given convention.
 * Intrinsic 'ABC' (a, b, c) = qA(a) qB(b) qC(c); extrinsic 'abc' (a, b, c) = qc(c) qb(b) qa(a).
 * @throws RangeError for an unknown convention.
 */
export function quatFromEuler(out: quat, angles: ReadonlyVec3, seq: EulerSequence): quat {
  const { axes, intrinsic } = info(seq);
  const first = axes[0],
    second = axes[1],
    third = axes[2];
  const a0 = angles[0],
    a1 = angles[1],
    a2 = angles[2];
  quatFromAxisIndex(out, first, a0);
  quatFromAxisIndex(elementary, second, a1);
  if (intrinsic) hamilton(out, out, elementary);
  else hamilton(out, elementary, out);
  quatFromAxisIndex(elementary, third, a2);
  if (intrinsic) hamilton(out, out, elementary);
  else hamilton(out, elementary, out);
  return out;
}

/**
 * The pose part-way through an Euler convention's three rotations, applied one after another in
 * letter order: `progress` in [0, 3] counts the rotations done (1.5 = the first done and half of the
 * second). Intrinsic conventions turn about the body's axes (each new factor on the right),
 * extrinsic ones about the world's (each new factor on the left). At 3 it is quatFromEuler.
 */
export function quatFromEulerPartial(
  out: quat,
  angles: ReadonlyVec3,
  seq: EulerSequence,
  progress: number,
): quat {
  const { axes, intrinsic } = info(seq);
  identityQuat(out);
  for (let k = 0; k < 3; k++) {
    const done = Math.min(1, Math.max(0, progress - k));
    if (done === 0) break;
    quatFromAxisIndex(elementary, axes[k] as AxisIndex, (angles[k] as number) * done);
    if (intrinsic) hamilton(out, out, elementary);
    else hamilton(out, elementary, out);
  }
  return out;
}

/**
 * The same rotation read the other way: intrinsic 'ABC' (a, b, c) equals extrinsic 'cba' (c, b, a),
 * and the other way round. The angles go with the letters, so they are reversed too.
 */
export function oppositeReading(seq: EulerSequence): EulerSequence {
  const reversed = seq.split('').reverse().join('');
  return (isIntrinsic(seq) ? reversed.toLowerCase() : reversed.toUpperCase()) as EulerSequence;
}

const viaQuat: quat = new Float64Array(4);

/** The rotation matrix (column-major) of Euler angles in the given convention. */
export function mat3FromEuler(out: mat3, angles: ReadonlyVec3, seq: EulerSequence): mat3 {
  return mat3FromQuat(out, quatFromEuler(viaQuat, angles, seq));
}

/**
 * Middle angles this close to the lock (radians) are treated as at the lock, as SciPy does. The
 * rotation rebuilt from such angles is then off by up to about this much.
 */
const LOCK_EPSILON = 1e-7;

/**
 * Euler angles of the rotation q (any non-zero quaternion) in the given convention, in scipy's
 * ranges: first and third in [−π, π], second in [−π/2, π/2] (Tait–Bryan) or [0, π] (proper Euler).
 * At gimbal lock the third angle is 0 and the first carries the whole sum or difference, as scipy.
 *
 * The direct method of Bernardes and Viollet, "Quaternion to Euler angles conversion: A direct,
 * general and computationally efficient method", PLoS ONE 17(11), 2022 (the one scipy uses):
 * written for extrinsic sequences, so an intrinsic one is read as the reversed extrinsic sequence
 * and its angles reversed at the end.
 * @throws RangeError for an unknown convention.
 */
export function eulerFromQuat(out: vec3, q: ReadonlyQuat, seq: EulerSequence): vec3 {
  const { axes, intrinsic, proper: symmetric } = info(seq);
  const extrinsic = !intrinsic;
  const i = extrinsic ? axes[0] : axes[2];
  const j = axes[1];
  const k = symmetric ? 3 - i - j : extrinsic ? axes[2] : axes[0];
  // +1 when (i, j, k) is an even permutation of (0, 1, 2), −1 when odd.
  const sign = ((i - j) * (j - k) * (k - i)) / 2;

  const qi = q[i] as number,
    qj = q[j] as number,
    qk = (q[k] as number) * sign,
    qw = q[3];
  let a: number, b: number, c: number, d: number;
  if (symmetric) {
    a = qw;
    b = qi;
    c = qj;
    d = qk;
  } else {
    a = qw - qj;
    b = qi + qk;
    c = qj + qw;
    d = qk - qi;
  }

  // The angles of the extrinsic reading: about axes i, j, k in turn.
  let first: number, third: number;
  let middle = 2 * Math.atan2(length2(c, d), length2(a, b));
  const halfSum = Math.atan2(b, a);
  const halfDiff = Math.atan2(d, c);
  const lockedAtZero = Math.abs(middle) <= LOCK_EPSILON;
  const lockedAtPi = Math.abs(middle - Math.PI) <= LOCK_EPSILON;
  if (!lockedAtZero && !lockedAtPi) {
    first = halfSum - halfDiff;
    third = halfSum + halfDiff;
  } else {
    // At the lock only the sum (middle 0) or the difference (middle π) of the outer angles is
    // defined. The output's third angle is set to 0, which is the reading's third angle for an
    // extrinsic sequence and its first for an intrinsic one (reversed below).
    const whole = lockedAtZero ? 2 * halfSum : 2 * halfDiff;
    if (extrinsic) {
      first = lockedAtZero ? whole : -whole;
      third = 0;
    } else {
      first = 0;
      third = whole;
    }
  }
  if (!symmetric) {
    third *= sign;
    middle -= Math.PI / 2;
  }
  // Adding 0 turns a −0 (the lock's zero times a sign) into 0.
  out[0] = wrapAngle(extrinsic ? first : third) + 0;
  out[1] = middle;
  out[2] = wrapAngle(extrinsic ? third : first) + 0;
  return out;
}

/** Euler angles of a rotation matrix (column-major), with `eulerFromQuat`'s ranges and lock rule. */
export function eulerFromMat3(out: vec3, m: ReadonlyMat3, seq: EulerSequence): vec3 {
  return eulerFromQuat(out, quatFromMat3(viaQuat, m), seq);
}

/**
 * How far Euler angles are from gimbal lock: 1 far from it, 0 at it. |cos b| for Tait–Bryan
 * sequences (locked at b = ±π/2), |sin b| for proper Euler ones (locked at b = 0 or π), b the
 * middle angle.
 */
export function gimbalLockDistance(angles: ReadonlyVec3, seq: EulerSequence): number {
  const middle = angles[1];
  return info(seq).proper ? Math.abs(Math.sin(middle)) : Math.abs(Math.cos(middle));
}

/** The angle moved into [−π, π]. */
export function wrapAngle(angleInRadians: number): number {
  if (angleInRadians >= -Math.PI && angleInRadians <= Math.PI) return angleInRadians;
  const turns = Math.round(angleInRadians / (2 * Math.PI));
  const wrapped = angleInRadians - turns * 2 * Math.PI;
  return wrapped < -Math.PI
    ? wrapped + 2 * Math.PI
    : wrapped > Math.PI
      ? wrapped - 2 * Math.PI
      : wrapped;
}
