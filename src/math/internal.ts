/** Helpers shared by the math modules; not part of the public entry (index.ts). */
import type { quat, vec3 } from 'gl-matrix';

/**
 * Writes the unit vector along (x, y, z) to out[0..2] and returns the vector's length (0, leaving
 * out alone, for the zero vector). Dividing by the largest component first keeps even subnormal
 * components exact, where x / hypot(x, y, z) would not be.
 */
export function direction(out: vec3 | quat, x: number, y: number, z: number): number {
  const largest = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(largest > 0)) return 0;
  const sx = x / largest,
    sy = y / largest,
    sz = z / largest;
  const scaledLength = Math.hypot(sx, sy, sz);
  out[0] = sx / scaledLength;
  out[1] = sy / scaledLength;
  out[2] = sz / scaledLength;
  return largest * scaledLength;
}
