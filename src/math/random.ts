/**
 * Seeded randomness for reproducible examples: demos that roll random quaternions (and can roll the
 * same ones again from a link), tests and benchmarks.
 */
import type { quat } from 'gl-matrix';

/** mulberry32 (Tommy Ettinger): a small, fast 32-bit generator, uniform in [0, 1). */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * A rotation drawn uniformly (Shoemake, "Uniform random rotations", Graphics Gems III): three
 * uniform numbers to a unit quaternion, uniform on S³.
 */
export function randomUnitQuat(out: quat, random: () => number): quat {
  const u1 = random(),
    u2 = random(),
    u3 = random();
  const a = Math.sqrt(1 - u1),
    b = Math.sqrt(u1);
  out[0] = a * Math.sin(2 * Math.PI * u2);
  out[1] = a * Math.cos(2 * Math.PI * u2);
  out[2] = b * Math.sin(2 * Math.PI * u3);
  out[3] = b * Math.cos(2 * Math.PI * u3);
  return out;
}
