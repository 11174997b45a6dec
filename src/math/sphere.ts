/**
 * Rotations seen on spheres: the great-circle rotation that carries one point of S² to another
 * (lecture, "Rotações na esfera"), and S³, the unit quaternions, drawn in 3D by stereographic
 * projection, with its 4D angles (lecture, "Produto interno" and "Hiperesferas").
 */
import type { quat, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { identityQuat, normalizeQuat } from './quat';

/**
 * The shortest rotation taking the direction of p to the direction of pPrime: about the great
 * circle's normal p × p′ by the angle between them. Built as normalize(⟨|p||p′| + p·p′, p × p′⟩),
 * the half-way quaternion, exact for small angles. Opposite directions (every great circle joins
 * them) turn by π about an axis perpendicular to p; a zero vector gives the identity.
 */
export function greatCircleRotation(out: quat, p: ReadonlyVec3, pPrime: ReadonlyVec3): quat {
  const px = p[0],
    py = p[1],
    pz = p[2];
  const qx = pPrime[0],
    qy = pPrime[1],
    qz = pPrime[2];
  const lengths = Math.hypot(px, py, pz) * Math.hypot(qx, qy, qz);
  if (!(lengths > 0) || !Number.isFinite(lengths)) return identityQuat(out);
  const w = lengths + (px * qx + py * qy + pz * qz);
  if (w <= 1e-12 * lengths) {
    // Opposite: take the axis perpendicular to p through the coordinate axis least aligned with it.
    const ax = Math.abs(px),
      ay = Math.abs(py),
      az = Math.abs(pz);
    if (ax <= ay && ax <= az) {
      out[0] = 0;
      out[1] = -pz;
      out[2] = py;
    } else if (ay <= az) {
      out[0] = pz;
      out[1] = 0;
      out[2] = -px;
    } else {
      out[0] = -py;
      out[1] = px;
      out[2] = 0;
    }
    out[3] = 0;
    return normalizeQuat(out, out);
  }
  out[0] = py * qz - pz * qy;
  out[1] = pz * qx - px * qz;
  out[2] = px * qy - py * qx;
  out[3] = w;
  return normalizeQuat(out, out);
}

/** How far out a point projects when it is the centre of projection, −1, itself (≈ infinity). */
export const STEREOGRAPHIC_INFINITY = 1e12;

/**
 * Stereographic projection of S³ to ℝ³ from the pole −1 = (0, 0, 0, −1): q ↦ v / (1 + w), v the
 * vector part. Expects a unit q. The identity goes to the origin, the great sphere w = 0 (the 180°
 * turns) to the unit sphere, and a point at 4D angle φ from the identity to distance tan(φ/2).
 * Great spheres through 1 project to planes through the origin; −1 itself has no image and goes to
 * distance `STEREOGRAPHIC_INFINITY` (never NaN), along x when it is exactly −1.
 */
export function stereographicProjection(out: vec3, q: ReadonlyQuat): vec3 {
  const x = q[0],
    y = q[1],
    z = q[2];
  const denominator = 1 + q[3];
  if (denominator > 1 / STEREOGRAPHIC_INFINITY) {
    out[0] = x / denominator;
    out[1] = y / denominator;
    out[2] = z / denominator;
    return out;
  }
  const length = Math.hypot(x, y, z);
  if (length > 0) {
    const s = STEREOGRAPHIC_INFINITY / length;
    out[0] = s * x;
    out[1] = s * y;
    out[2] = s * z;
  } else {
    out[0] = STEREOGRAPHIC_INFINITY;
    out[1] = 0;
    out[2] = 0;
  }
  return out;
}

const unitP: quat = new Float64Array(4);
const unitQ: quat = new Float64Array(4);

/**
 * The angle between p and q as points of S³ (4D), in [0, π]: cos φ = p·q / (|p||q|), computed as
 * 2 atan2(|p̂ − q̂|, |p̂ + q̂|) to stay exact near 0 and π. Zero quaternions count as the identity.
 */
export function angle4D(p: ReadonlyQuat, q: ReadonlyQuat): number {
  normalizeQuat(unitP, p);
  normalizeQuat(unitQ, q);
  let difference = 0,
    sum = 0;
  for (let i = 0; i < 4; i++) {
    const a = unitP[i] as number,
      b = unitQ[i] as number;
    difference += (a - b) * (a - b);
    sum += (a + b) * (a + b);
  }
  return 2 * Math.atan2(Math.sqrt(difference), Math.sqrt(sum));
}

/**
 * The 3D angle, in [0, π], of the rotation that takes orientation p to orientation q: twice the 4D
 * angle between them, measured to whichever of ±q is nearer (q and −q are one orientation).
 */
export function rotationAngleBetween(p: ReadonlyQuat, q: ReadonlyQuat): number {
  const phi = angle4D(p, q);
  return 2 * Math.min(phi, Math.PI - phi);
}
