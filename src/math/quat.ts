/**
 * Quaternions as rotations, on gl-matrix's layout: q = [x, y, z, w] = [q1, q2, q3, q0], the scalar
 * last in memory and first in the lecture (q = q0 + i q1 + j q2 + k q3 = ⟨s, v⟩).
 *
 * Every function writes into `out` (which may be one of the inputs) and returns it; none allocates.
 * Angles are in radians. Functions that take a rotation accept any non-zero quaternion unless their
 * comment says it must be unit.
 */
import type { mat3, quat, ReadonlyMat3, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { direction, length3, length4 } from './internal';

const scratchA: quat = new Float64Array(4);
const scratchB: quat = new Float64Array(4);

/** Sets out to the identity rotation (0, 0, 0, 1). */
export function identityQuat(out: quat): quat {
  out[0] = 0;
  out[1] = 0;
  out[2] = 0;
  out[3] = 1;
  return out;
}

/** Four-dimensional dot product p·q = p0q0 + p1q1 + p2q2 + p3q3 (lecture, "Produto interno"). */
export function dot4(p: ReadonlyQuat, q: ReadonlyQuat): number {
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
}

/** The length |q| = √(q0² + q1² + q2² + q3²), without overflow for huge components. */
export function quatLength(q: ReadonlyQuat): number {
  return length4(q[0], q[1], q[2], q[3]);
}

/**
 * out = q / |q|. The zero quaternion has no direction: it gives the identity (a choice, documented
 * so a demo never shows NaN).
 */
export function normalizeQuat(out: quat, q: ReadonlyQuat): quat {
  const length = quatLength(q);
  if (!(length > 0) || !Number.isFinite(length)) return identityQuat(out);
  // 1/length overflows for subnormal lengths; dividing then is exact.
  const inverseLength = length > 1e-300 ? 1 / length : 0;
  if (inverseLength === 0) {
    out[0] = q[0] / length;
    out[1] = q[1] / length;
    out[2] = q[2] / length;
    out[3] = q[3] / length;
    return out;
  }
  out[0] = q[0] * inverseLength;
  out[1] = q[1] * inverseLength;
  out[2] = q[2] * inverseLength;
  out[3] = q[3] * inverseLength;
  return out;
}

/**
 * The Hamilton product out = p q = ⟨p0q0 − p·q, p0 q + q0 p + p × q⟩ (lecture, "Produto entre
 * quatérnios", with erratum 4's term p1q3 ik). As rotations, p q applies q first, then p.
 */
export function hamilton(out: quat, p: ReadonlyQuat, q: ReadonlyQuat): quat {
  const px = p[0],
    py = p[1],
    pz = p[2],
    pw = p[3];
  const qx = q[0],
    qy = q[1],
    qz = q[2],
    qw = q[3];
  out[0] = pw * qx + qw * px + (py * qz - pz * qy);
  out[1] = pw * qy + qw * py + (pz * qx - px * qz);
  out[2] = pw * qz + qw * pz + (px * qy - py * qx);
  out[3] = pw * qw - (px * qx + py * qy + pz * qz);
  return out;
}

/**
 * The composition of two rotations, out = q2 q1 (q1 applied first, then q2), kept unit. The raw
 * Hamilton product of unit quaternions drifts off S³ by rounding (about 6e-12 after a million
 * products); one Newton step toward |q| = 1, q ← q (3 − |q|²)/2, after each product holds it at
 * rounding level without a square root. Expects unit inputs.
 */
export function composeRotations(out: quat, q2: ReadonlyQuat, q1: ReadonlyQuat): quat {
  hamilton(out, q2, q1);
  const scale = (3 - dot4(out, out)) / 2;
  out[0] *= scale;
  out[1] *= scale;
  out[2] *= scale;
  out[3] *= scale;
  return out;
}

/** The conjugate q* = ⟨q0, −v⟩; for a unit quaternion it is the inverse rotation. */
export function conjugate(out: quat, q: ReadonlyQuat): quat {
  out[0] = -q[0];
  out[1] = -q[1];
  out[2] = -q[2];
  out[3] = q[3];
  return out;
}

/**
 * The inverse q⁻¹ = ⟨q0, −v⟩ / |q|² (lecture, "Propriedades"), for any non-zero quaternion.
 * @throws RangeError for the zero quaternion, which has no inverse.
 */
export function inverse(out: quat, q: ReadonlyQuat): quat {
  const length = quatLength(q);
  if (!(length > 0)) throw new RangeError('The zero quaternion has no inverse.');
  // q⁻¹ = (q*/|q|)/|q|: two divisions by |q| stay in range where one by |q|² would not.
  out[0] = -q[0] / length / length;
  out[1] = -q[1] / length / length;
  out[2] = -q[2] / length / length;
  out[3] = q[3] / length / length;
  return out;
}

/**
 * The quaternion exponential exp⟨s, v⟩ = e^s ⟨cos |v|, (v/|v|) sin |v|⟩. For a pure unit-axis
 * quaternion ⟨0, a θ/2⟩ it is the rotation by θ about a.
 */
export function quatExp(out: quat, q: ReadonlyQuat): quat {
  const x = q[0],
    y = q[1],
    z = q[2];
  const angle = length3(x, y, z);
  const scale = Math.exp(q[3]);
  // sin(θ)/θ → 1 as θ → 0; the series keeps full precision where the division would not.
  const sinc = angle < 1e-4 ? 1 - (angle * angle) / 6 : Math.sin(angle) / angle;
  out[0] = scale * sinc * x;
  out[1] = scale * sinc * y;
  out[2] = scale * sinc * z;
  out[3] = scale * Math.cos(angle);
  return out;
}

/**
 * The quaternion logarithm log q = ⟨ln |q|, (v/|v|) atan2(|v|, q0)⟩, the inverse of `quatExp`
 * (principal branch: the vector part has length in [0, π]). log of a unit quaternion is pure.
 * @throws RangeError for the zero quaternion (its logarithm is −∞).
 */
export function quatLog(out: quat, q: ReadonlyQuat): quat {
  const x = q[0],
    y = q[1],
    z = q[2],
    w = q[3];
  const length = length4(x, y, z, w);
  if (!(length > 0)) throw new RangeError('The zero quaternion has no logarithm.');
  const vectorLength = direction(out, q);
  if (vectorLength === 0) {
    // A real number: log of a positive one is real; of a negative one, π about any axis (x here).
    out[0] = w < 0 ? Math.PI : 0;
    out[1] = 0;
    out[2] = 0;
  } else {
    const angle = Math.atan2(vectorLength, w);
    out[0] *= angle;
    out[1] *= angle;
    out[2] *= angle;
  }
  out[3] = Math.log(length);
  return out;
}

/**
 * The power q^t = exp(t log q). For a unit quaternion it turns by t times q's angle about q's axis,
 * taking q's own (principal) arc, so q^t for q0 < 0 goes the long way round.
 */
export function quatPow(out: quat, q: ReadonlyQuat, t: number): quat {
  quatLog(scratchA, q);
  scratchA[0] *= t;
  scratchA[1] *= t;
  scratchA[2] *= t;
  scratchA[3] *= t;
  return quatExp(out, scratchA);
}

/**
 * Whether a and b are the same rotation: equal components up to eps (relative to 1), or equal
 * after negating one, since q and −q rotate alike (the double cover).
 */
export function sameRotation(a: ReadonlyQuat, b: ReadonlyQuat, eps = 1e-9): boolean {
  let same = true;
  let opposite = true;
  for (let i = 0; i < 4; i++) {
    const ai = a[i] as number;
    const bi = b[i] as number;
    const tolerance = eps * Math.max(1, Math.abs(ai), Math.abs(bi));
    if (Math.abs(ai - bi) > tolerance) same = false;
    if (Math.abs(ai + bi) > tolerance) opposite = false;
  }
  return same || opposite;
}

/**
 * The canonical one of ±q: w > 0, or when w = 0 the first non-zero of x, y, z positive (as
 * scipy's `as_quat(canonical=True)`).
 */
export function canonical(out: quat, q: ReadonlyQuat): quat {
  const x = q[0],
    y = q[1],
    z = q[2],
    w = q[3];
  const negate = w !== 0 ? w < 0 : x !== 0 ? x < 0 : y !== 0 ? y < 0 : z < 0;
  const sign = negate ? -1 : 1;
  out[0] = sign * x;
  out[1] = sign * y;
  out[2] = sign * z;
  out[3] = sign * w;
  return out;
}

/**
 * Rotates v by the unit quaternion q: p′ = q p q⁻¹ with p = ⟨0, v⟩, in the cheaper form
 * t = 2 (u × v), v′ = v + w t + u × t (u the vector part), which is what the GPU runs
 * (`shaders/quat.glsl`, `quatRotate`). Assumes q is unit.
 */
export function rotateVec3(out: vec3, q: ReadonlyQuat, v: ReadonlyVec3): vec3 {
  const ux = q[0],
    uy = q[1],
    uz = q[2],
    w = q[3];
  const vx = v[0],
    vy = v[1],
    vz = v[2];
  const tx = 2 * (uy * vz - uz * vy);
  const ty = 2 * (uz * vx - ux * vz);
  const tz = 2 * (ux * vy - uy * vx);
  out[0] = vx + w * tx + (uy * tz - uz * ty);
  out[1] = vy + w * ty + (uz * tx - ux * tz);
  out[2] = vz + w * tz + (ux * ty - uy * tx);
  return out;
}

/**
 * Rotates v by q with the literal sandwich p′ = q p q⁻¹, p = ⟨0, v⟩: two Hamilton products, as
 * the lecture writes it ("Quatérnios unitários e rotações"). Works for any non-zero q, since
 * (λq) p (λq)⁻¹ = q p q⁻¹. The scalar part of the result is 0; out gets its vector part.
 */
export function rotateVec3Sandwich(out: vec3, q: ReadonlyQuat, v: ReadonlyVec3): vec3 {
  scratchB[0] = v[0];
  scratchB[1] = v[1];
  scratchB[2] = v[2];
  scratchB[3] = 0;
  hamilton(scratchB, q, scratchB);
  inverse(scratchA, q);
  hamilton(scratchB, scratchB, scratchA);
  out[0] = scratchB[0] as number;
  out[1] = scratchB[1] as number;
  out[2] = scratchB[2] as number;
  return out;
}

/**
 * The rotation by angle about axis: q = ⟨cos(θ/2), a sin(θ/2)⟩ with a = axis/|axis| (lecture,
 * "Quatérnios unitários como rotações"). The axis need not be unit; a zero axis gives the identity.
 */
export function quatFromAxisAngle(out: quat, axis: ReadonlyVec3, angleInRadians: number): quat {
  const length = length3(axis[0], axis[1], axis[2]);
  if (!(length > 0) || !Number.isFinite(length)) return identityQuat(out);
  const s = Math.sin(angleInRadians / 2) / length;
  out[0] = s * axis[0];
  out[1] = s * axis[1];
  out[2] = s * axis[2];
  out[3] = Math.cos(angleInRadians / 2);
  return out;
}

/**
 * Axis and angle of the rotation q (any non-zero quaternion): writes the unit axis to outAxis and
 * returns the angle in [0, π]. Uses θ = 2 atan2(|v|, |q0|) and a = ±v/|v|, exact near 0 and near π,
 * instead of the lecture's θ = 2 acos(q0), a = v / sin(θ/2) (erratum 5). With no rotation (v = 0)
 * the axis is (1, 0, 0) and the angle 0.
 */
export function axisAngleFromQuat(outAxis: vec3, q: ReadonlyQuat): number {
  const w = q[3];
  // q and −q are the same rotation; the one with q0 ≥ 0 has its angle in [0, π].
  const vectorLength = direction(outAxis, q);
  if (vectorLength === 0) {
    outAxis[0] = 1;
    outAxis[1] = 0;
    outAxis[2] = 0;
    return 0;
  }
  if (w < 0) {
    outAxis[0] = -outAxis[0];
    outAxis[1] = -outAxis[1];
    outAxis[2] = -outAxis[2];
  }
  return 2 * Math.atan2(vectorLength, Math.abs(w));
}

/**
 * The rotation by the rotation vector r: angle |r| about r/|r| (the identity for r = 0), precise
 * for tiny vectors.
 */
export function quatFromRotationVector(out: quat, rotationVector: ReadonlyVec3): quat {
  const x = rotationVector[0],
    y = rotationVector[1],
    z = rotationVector[2];
  const angle = length3(x, y, z);
  // sin(θ/2)/θ, with its Taylor series near 0 (as scipy does).
  const scale =
    angle < 1e-3
      ? 0.5 - (angle * angle) / 48 + (angle * angle * angle * angle) / 3840
      : Math.sin(angle / 2) / angle;
  out[0] = scale * x;
  out[1] = scale * y;
  out[2] = scale * z;
  out[3] = Math.cos(angle / 2);
  return out;
}

/**
 * The rotation vector of q (any non-zero quaternion): the axis scaled by the angle, angle in [0, π].
 */
export function rotationVectorFromQuat(out: vec3, q: ReadonlyQuat): vec3 {
  const angle = axisAngleFromQuat(out, q);
  out[0] *= angle;
  out[1] *= angle;
  out[2] *= angle;
  return out;
}

/**
 * The rotation matrix of q, column-major, acting on column vectors: v′ = R v equals
 * `rotateVec3(q, v)`. Any non-zero q (it is divided by |q|²); zero gives the identity.
 * Standard formula R = I + 2w[u]× + 2[u]×², written out entry by entry.
 */
export function mat3FromQuat(out: mat3, q: ReadonlyQuat): mat3 {
  let x = q[0],
    y = q[1],
    z = q[2],
    w = q[3];
  let lengthSquared = x * x + y * y + z * z + w * w;
  if (
    !(lengthSquared > 1e-290 && lengthSquared < 1e290) &&
    (x !== 0 || y !== 0 || z !== 0 || w !== 0)
  ) {
    // |q|² would underflow or overflow: normalize first (exact at any scale).
    normalizeQuat(scratchA, q);
    x = scratchA[0];
    y = scratchA[1];
    z = scratchA[2];
    w = scratchA[3];
    lengthSquared = 1;
  }
  // s = 2/|q|². Near |q| = 1, 1/L = 2 − L to within (1 − L)² (below rounding when |1 − L| < 1e-8),
  // which spares the division for the unit quaternions the lesson passes in.
  const near = lengthSquared - 1;
  const s =
    near > -1e-8 && near < 1e-8
      ? 2 * (2 - lengthSquared)
      : lengthSquared > 0
        ? 2 / lengthSquared
        : 0;
  // The products do not wait for s: they run alongside its computation.
  const xx = x * x,
    yy = y * y,
    zz = z * z;
  const xy = x * y,
    xz = x * z,
    yz = y * z;
  const wx = w * x,
    wy = w * y,
    wz = w * z;
  // Column 0
  out[0] = 1 - s * (yy + zz);
  out[1] = s * (xy + wz);
  out[2] = s * (xz - wy);
  // Column 1
  out[3] = s * (xy - wz);
  out[4] = 1 - s * (xx + zz);
  out[5] = s * (yz + wx);
  // Column 2
  out[6] = s * (xz + wy);
  out[7] = s * (yz - wx);
  out[8] = 1 - s * (xx + yy);
  return out;
}

/**
 * The quaternion (w ≥ 0, unit) of a rotation matrix (column-major). Shepperd's method: pivot on the
 * scalar when the trace is positive, else on the largest diagonal entry, so no square root of a small
 * number is ever divided by, and 180° turns (trace = −1) come out exact. A matrix that is not quite a rotation
 * gives a nearby rotation; see `reorthonormalize` for the nearest one.
 */
export function quatFromMat3(out: quat, m: ReadonlyMat3): quat {
  // Entries R_rc = m[3c + r].
  const r00 = m[0],
    r10 = m[1],
    r20 = m[2];
  const r01 = m[3],
    r11 = m[4],
    r21 = m[5];
  const r02 = m[6],
    r12 = m[7],
    r22 = m[8];
  const trace = r00 + r11 + r22;
  let x: number, y: number, z: number, w: number;
  // A positive trace means w > ½: the scalar is a safe pivot (the common case, one comparison).
  if (trace > 0) {
    const s = Math.sqrt(Math.max(0, 1 + trace)); // s = 2w
    const k = 0.5 / s;
    w = s / 2;
    x = (r21 - r12) * k;
    y = (r02 - r20) * k;
    z = (r10 - r01) * k;
  } else if (r00 >= r11 && r00 >= r22) {
    const s = Math.sqrt(Math.max(0, 1 + r00 - r11 - r22)); // s = 2x
    const k = 0.5 / s;
    x = s / 2;
    w = (r21 - r12) * k;
    y = (r01 + r10) * k;
    z = (r02 + r20) * k;
  } else if (r11 >= r22) {
    const s = Math.sqrt(Math.max(0, 1 - r00 + r11 - r22)); // s = 2y
    const k = 0.5 / s;
    y = s / 2;
    w = (r02 - r20) * k;
    x = (r01 + r10) * k;
    z = (r12 + r21) * k;
  } else {
    const s = Math.sqrt(Math.max(0, 1 - r00 - r11 + r22)); // s = 2z
    const k = 0.5 / s;
    z = s / 2;
    w = (r10 - r01) * k;
    x = (r02 + r20) * k;
    y = (r12 + r21) * k;
  }
  // Unit, with w ≥ 0 (w can only come out negative in the last three branches). A matrix with NaN
  // or infinite entries gives the identity, through normalizeQuat.
  // A rotation gives |q| = 1 up to rounding; one Newton step, q(3 − |q|²)/2, takes a deviation d to
  // about 3d²/8 without a square root (below 1e-16 for d < 1e-8). Anything further from unit (a
  // drifted matrix) is normalized in full.
  const deviation = x * x + y * y + z * z + w * w - 1;
  if (deviation > -1e-8 && deviation < 1e-8) {
    const k = w < 0 ? (deviation - 2) * 0.5 : (2 - deviation) * 0.5;
    out[0] = x * k;
    out[1] = y * k;
    out[2] = z * k;
    out[3] = w * k;
    return out;
  }
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  normalizeQuat(out, out);
  if (w < 0) {
    out[0] = -out[0];
    out[1] = -out[1];
    out[2] = -out[2];
    out[3] = -out[3];
  }
  return out;
}
