/**
 * Complex numbers as 2-vectors [re, im]: the lecture's road to quaternions. Multiplying by e^{iφ}
 * keeps the length and turns by φ.
 */
import type { ReadonlyVec2, vec2 } from 'gl-matrix';
import { length2 } from './internal';

/** z + w. */
export function complexAdd(out: vec2, z: ReadonlyVec2, w: ReadonlyVec2): vec2 {
  out[0] = z[0] + w[0];
  out[1] = z[1] + w[1];
  return out;
}

/** (a + bi)(c + di) = (ac − bd) + (ad + bc)i (lecture, "Números complexos"). */
export function complexMultiply(out: vec2, z: ReadonlyVec2, w: ReadonlyVec2): vec2 {
  const a = z[0],
    b = z[1],
    c = w[0],
    d = w[1];
  out[0] = a * c - b * d;
  out[1] = a * d + b * c;
  return out;
}

/** |a + bi| = √(a² + b²). */
export function complexAbs(z: ReadonlyVec2): number {
  return length2(z[0], z[1]);
}

/** The argument (angle) of z in (−π, π]; 0 for z = 0. */
export function complexArg(z: ReadonlyVec2): number {
  // + 0 turns −0 into 0, so the result is in (−π, π] as promised (atan2(−0, −1) is −π).
  return Math.atan2(z[1] + 0, z[0]);
}

/** r e^{iφ} = r cos φ + i r sin φ (Euler's formula). */
export function complexFromPolar(out: vec2, r: number, angleInRadians: number): vec2 {
  out[0] = r * Math.cos(angleInRadians);
  out[1] = r * Math.sin(angleInRadians);
  return out;
}

/** The polar form of z as [r, φ]: length and argument. */
export function complexToPolar(out: vec2, z: ReadonlyVec2): vec2 {
  const r = complexAbs(z);
  const angle = complexArg(z);
  out[0] = r;
  out[1] = angle;
  return out;
}

/** e^{iφ} z: z turned by φ about the origin, its length unchanged. */
export function complexRotate(out: vec2, z: ReadonlyVec2, angleInRadians: number): vec2 {
  const c = Math.cos(angleInRadians),
    s = Math.sin(angleInRadians);
  const a = z[0],
    b = z[1];
  out[0] = c * a - s * b;
  out[1] = s * a + c * b;
  return out;
}

/**
 * zⁿ for a whole n ≥ 0, by repeated multiplication (z⁰ = 1), so that it is exactly the product the
 * lesson's "multiply by c again" button builds; n is meant to be small (a few dozen at most).
 */
export function complexPower(out: vec2, z: ReadonlyVec2, n: number): vec2 {
  const a = z[0],
    b = z[1];
  let re = 1,
    im = 0;
  for (let k = 0; k < n; k++) {
    const next = re * a - im * b;
    im = re * b + im * a;
    re = next;
  }
  out[0] = re;
  out[1] = im;
  return out;
}
