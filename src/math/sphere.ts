/**
 * Rotations seen on spheres: the great-circle rotation that carries one point of S² to another
 * (lecture, "Rotações na esfera"), and S³, the unit quaternions, drawn in 3D by stereographic
 * projection, with its 4D angles (lecture, "Produto interno" and "Hiperesferas").
 */
import type { quat, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { direction, length3 } from './internal';
import { identityQuat, normalizeQuat } from './quat';

const unitFrom: vec3 = new Float64Array(3);
const unitTo: vec3 = new Float64Array(3);
const axis: vec3 = new Float64Array(3);

/**
 * The shortest rotation taking the direction of p to the direction of pPrime: about the great
 * circle's normal p × p′ by the angle between them, θ = atan2(|p × p′|, p·p′). The axis is made
 * exactly perpendicular to p, so even nearly opposite points (where the great circle is barely
 * defined) land on p′. Exactly opposite points (every great circle joins them) turn by π about an
 * axis perpendicular to p; a zero vector gives the identity.
 */
export function greatCircleRotation(out: quat, p: ReadonlyVec3, pPrime: ReadonlyVec3): quat {
  if (direction(unitFrom, p) === 0) return identityQuat(out);
  if (direction(unitTo, pPrime) === 0) return identityQuat(out);
  const ax = unitFrom[0],
    ay = unitFrom[1],
    az = unitFrom[2];
  const bx = unitTo[0],
    by = unitTo[1],
    bz = unitTo[2];
  const cosine = ax * bx + ay * by + az * bz;
  let cx = ay * bz - az * by,
    cy = az * bx - ax * bz,
    cz = ax * by - ay * bx;
  const sine = length3(cx, cy, cz);
  // Remove the rounding that tilts the axis toward p (it matters when p × p′ is tiny).
  const along = cx * ax + cy * ay + cz * az;
  cx -= along * ax;
  cy -= along * ay;
  cz -= along * az;
  axis[0] = cx;
  axis[1] = cy;
  axis[2] = cz;
  if (direction(axis, axis) === 0) {
    if (cosine > 0) return identityQuat(out);
    // Opposite: an axis perpendicular to p, through the coordinate axis least aligned with it.
    const absX = Math.abs(ax),
      absY = Math.abs(ay),
      absZ = Math.abs(az);
    if (absX <= absY && absX <= absZ) setVec3(axis, 0, -az, ay);
    else if (absY <= absZ) setVec3(axis, az, 0, -ax);
    else setVec3(axis, -ay, ax, 0);
    direction(axis, axis);
  }
  const half = Math.atan2(sine, cosine) / 2;
  const s = Math.sin(half);
  out[0] = s * axis[0];
  out[1] = s * axis[1];
  out[2] = s * axis[2];
  out[3] = Math.cos(half);
  return out;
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
    z = q[2],
    w = q[3];
  if (w >= 0) {
    out[0] = x / (1 + w);
    out[1] = y / (1 + w);
    out[2] = z / (1 + w);
    return out;
  }
  // Near −1, 1 + w cancels; for unit q it equals |v|² / (1 − w), which does not.
  const vectorLength = direction(out, q);
  if (vectorLength === 0) {
    out[0] = 1;
    out[1] = 0;
    out[2] = 0;
  }
  const distance =
    vectorLength > 0
      ? Math.min((1 - w) / vectorLength, STEREOGRAPHIC_INFINITY)
      : STEREOGRAPHIC_INFINITY;
  out[0] *= distance;
  out[1] *= distance;
  out[2] *= distance;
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

function setVec3(out: vec3, x: number, y: number, z: number): vec3 {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/**
 * The point of the sphere of radius `radius` at a longitude (about +Z, from +X toward +Y) and a
 * latitude (up from the XY plane toward +Z), both in radians.
 */
export function pointFromLongitudeLatitude(
  out: vec3,
  longitudeInRadians: number,
  latitudeInRadians: number,
  radius = 1,
): vec3 {
  const c = Math.cos(latitudeInRadians);
  out[0] = radius * c * Math.cos(longitudeInRadians);
  out[1] = radius * c * Math.sin(longitudeInRadians);
  out[2] = radius * Math.sin(latitudeInRadians);
  return out;
}

/**
 * The longitude in (−π, π] and latitude in [−π/2, π/2] of the direction of p (the inverse of
 * `pointFromLongitudeLatitude`). At the poles the longitude is 0; the zero vector gives (0, 0).
 * Writes [longitude, latitude] into out.
 */
export function longitudeLatitudeFromPoint(
  out: [number, number],
  p: ReadonlyVec3,
): [number, number] {
  const x = p[0],
    y = p[1],
    z = p[2];
  const horizontal = Math.sqrt(x * x + y * y);
  out[0] = horizontal > 0 ? Math.atan2(y, x) : 0;
  out[1] = horizontal > 0 || z !== 0 ? Math.atan2(z, horizontal) : 0;
  if (out[0] === -Math.PI) out[0] = Math.PI;
  return out;
}

/**
 * Where the ray origin + t·direction (t ≥ 0) meets the sphere of radius `radius` about the origin:
 * its first crossing (`side` 'front') or its second ('back'), written into out. When the ray
 * misses the sphere (or the sphere is behind it), out is the sphere's point nearest the ray's line,
 * on its silhouette as seen along the ray, and the result is false; so a drag that leaves the
 * sphere slides along its rim. `direction` need not be unit; a zero direction misses.
 */
export function intersectRaySphere(
  out: vec3,
  origin: ReadonlyVec3,
  rayDirection: ReadonlyVec3,
  radius: number,
  side: 'front' | 'back' = 'front',
): boolean {
  const dx = rayDirection[0],
    dy = rayDirection[1],
    dz = rayDirection[2];
  const dd = dx * dx + dy * dy + dz * dz;
  const ox = origin[0],
    oy = origin[1],
    oz = origin[2];
  if (!(dd > 0)) {
    if (direction(out, origin) === 0) setVec3(out, radius, 0, 0);
    else setVec3(out, out[0] * radius, out[1] * radius, out[2] * radius);
    return false;
  }
  // |o + t d|² = r²: t² dd + 2 t (o·d) + |o|² − r² = 0.
  const b = ox * dx + oy * dy + oz * dz;
  const c = ox * ox + oy * oy + oz * oz - radius * radius;
  const discriminant = b * b - dd * c;
  if (discriminant >= 0) {
    const root = Math.sqrt(discriminant);
    const t = side === 'front' ? (-b - root) / dd : (-b + root) / dd;
    if (t >= 0) {
      setVec3(out, ox + t * dx, oy + t * dy, oz + t * dz);
      return true;
    }
  }
  // The line's point nearest the centre, pushed out to the sphere.
  const t = -b / dd;
  setVec3(out, ox + t * dx, oy + t * dy, oz + t * dz);
  if (direction(out, out) === 0) {
    // The line runs through the centre (only possible with the sphere behind): any rim point.
    const helper: ReadonlyVec3 = Math.abs(dx) < 0.9 * Math.sqrt(dd) ? [1, 0, 0] : [0, 1, 0];
    setVec3(
      out,
      dy * helper[2] - dz * helper[1],
      dz * helper[0] - dx * helper[2],
      dx * helper[1] - dy * helper[0],
    );
    direction(out, out);
  }
  setVec3(out, out[0] * radius, out[1] * radius, out[2] * radius);
  return false;
}
