/**
 * Deterministic random inputs for the benchmarks: pools of unit quaternions, unit vectors, rotation
 * matrices, angles and interpolation parameters, all Float64Array, all from one seeded PRNG, so every
 * run (and both libraries in a run) sees the same numbers. Benches cycle through a pool by index, so
 * no input is a compile-time constant the JIT could fold.
 */
import type { mat3, quat, vec3 } from 'gl-matrix';
import { randomUnitQuat, seededRandom } from '../src/math/random';

/** Pool length; a power of two so `i & MASK` cycles it. Also the calls made per bench iteration. */
export const POOL_SIZE = 1024;
export const MASK = POOL_SIZE - 1;

/** The library's seeded generator (mulberry32), under the name the benches use. */
export const mulberry32 = seededRandom;

const randomQuat = (random: () => number): quat => randomUnitQuat(new Float64Array(4), random);

/** Uniformly random unit vector (z uniform in [−1, 1], longitude uniform). */
function randomUnitVec3(random: () => number): vec3 {
  const z = 2 * random() - 1;
  const phi = 2 * Math.PI * random();
  const r = Math.sqrt(1 - z * z);
  const v = new Float64Array(3);
  v[0] = r * Math.cos(phi);
  v[1] = r * Math.sin(phi);
  v[2] = z;
  return v;
}

/** The rotation matrix (column-major) of a unit quaternion, written out so the pool needs no library. */
function matrixOf(q: quat): mat3 {
  const x = q[0] as number,
    y = q[1] as number,
    z = q[2] as number,
    w = q[3] as number;
  const m = new Float64Array(9);
  m[0] = 1 - 2 * (y * y + z * z);
  m[1] = 2 * (x * y + w * z);
  m[2] = 2 * (x * z - w * y);
  m[3] = 2 * (x * y - w * z);
  m[4] = 1 - 2 * (x * x + z * z);
  m[5] = 2 * (y * z + w * x);
  m[6] = 2 * (x * z + w * y);
  m[7] = 2 * (y * z - w * x);
  m[8] = 1 - 2 * (x * x + y * y);
  return m;
}

export interface Pools {
  /** Unit quaternions, and a second independent pool for the right-hand operand. */
  readonly quatsA: readonly quat[];
  readonly quatsB: readonly quat[];
  /** Unit vectors (points to rotate, and rotation axes). */
  readonly vecs: readonly vec3[];
  /** Rotation matrices of quatsA. */
  readonly mats: readonly mat3[];
  /** Angles uniform in [−2π, 2π). */
  readonly angles: Float64Array;
  /** Interpolation parameters uniform in [0, 1). */
  readonly ts: Float64Array;
}

export function makePools(seed = 0x5eed1234): Pools {
  const random = mulberry32(seed);
  const quatsA: quat[] = [];
  const quatsB: quat[] = [];
  const vecs: vec3[] = [];
  const mats: mat3[] = [];
  const angles = new Float64Array(POOL_SIZE);
  const ts = new Float64Array(POOL_SIZE);
  for (let i = 0; i < POOL_SIZE; i++) {
    const a = randomQuat(random);
    quatsA.push(a);
    quatsB.push(randomQuat(random));
    vecs.push(randomUnitVec3(random));
    mats.push(matrixOf(a));
    angles[i] = 4 * Math.PI * (random() - 0.5);
    ts[i] = random();
  }
  return { quatsA, quatsB, vecs, mats, angles, ts };
}
