/** Helpers shared by the math modules; not part of the public entry (index.ts). */
import type { quat, vec3 } from 'gl-matrix';

/*
 * Lengths. Math.hypot is exact at the extremes but slow on V8 (it boxes its arguments: ~60 ns and
 * ~100 bytes a call on Node 20); √(sum of squares) is ~2 ns. The sum is used when it can neither
 * overflow nor lose digits to underflow, and hypot otherwise (huge or subnormal components).
 */
const SAFE_LOW = 1e-290;
const SAFE_HIGH = 1e290;

export function length2(x: number, y: number): number {
  const sum = x * x + y * y;
  if (sum > SAFE_LOW && sum < SAFE_HIGH) return Math.sqrt(sum);
  return x === 0 && y === 0 ? 0 : Math.hypot(x, y);
}

export function length3(x: number, y: number, z: number): number {
  const sum = x * x + y * y + z * z;
  if (sum > SAFE_LOW && sum < SAFE_HIGH) return Math.sqrt(sum);
  return x === 0 && y === 0 && z === 0 ? 0 : Math.hypot(x, y, z);
}

export function length4(x: number, y: number, z: number, w: number): number {
  const sum = x * x + y * y + z * z + w * w;
  if (sum > SAFE_LOW && sum < SAFE_HIGH) return Math.sqrt(sum);
  return x === 0 && y === 0 && z === 0 && w === 0 ? 0 : Math.hypot(x, y, z, w);
}

/**
 * Writes the unit vector along (v[0], v[1], v[2]) to out[0..2] (out may be v) and returns the
 * vector's length (0, leaving out alone, for the zero vector). Small so that V8 inlines it: a double
 * passed to or returned from a call that is not inlined costs a heap allocation.
 */
export function direction(out: vec3 | quat, v: ArrayLike<number>): number {
  const x = v[0] as number,
    y = v[1] as number,
    z = v[2] as number;
  const sum = x * x + y * y + z * z;
  if (!(sum > SAFE_LOW && sum < SAFE_HIGH)) return directionAtExtremes(out, x, y, z);
  const length = Math.sqrt(sum);
  const inverse = 1 / length;
  out[0] = x * inverse;
  out[1] = y * inverse;
  out[2] = z * inverse;
  return length;
}

/**
 * `direction` for subnormal or huge components: dividing by the largest one first keeps them
 * exact, where x / hypot(x, y, z) would not be.
 */
function directionAtExtremes(out: vec3 | quat, x: number, y: number, z: number): number {
  const largest = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(largest > 0)) return 0;
  const sx = x / largest,
    sy = y / largest,
    sz = z / largest;
  const scaledLength = Math.sqrt(sx * sx + sy * sy + sz * sz);
  out[0] = sx / scaledLength;
  out[1] = sy / scaledLength;
  out[2] = sz / scaledLength;
  return largest * scaledLength;
}
