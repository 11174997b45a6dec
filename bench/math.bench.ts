/**
 * The rotation math against gl-matrix, operation by operation, on the same inputs.
 *
 * Each `describe` group holds two benches named exactly 'ours' and 'gl-matrix' (bench/report.mjs
 * pairs them by those names). One bench iteration makes POOL_SIZE (1024) calls, cycling through
 * pre-generated Float64Array pools, so the per-iteration timer overhead of tinybench (tens of ns) is
 * spread over 1024 calls instead of swamping a single few-ns call. Both libraries write into
 * Float64Array outputs. Every loop is written out on its own (no shared helper taking a callback), so
 * each call site stays monomorphic and the JIT may inline the callee, as it would in an app.
 * A result component is accumulated in a local and stored to a typed-array sink once per iteration
 * (a local double stays unboxed; a module-level `let` would not), and a NaN fails the bench.
 */
import { mat3, quat, vec3 } from 'gl-matrix';
import type { ReadonlyMat3, ReadonlyQuat, ReadonlyVec3 } from 'gl-matrix';
import { bench, describe } from 'vitest';
import math from './bundle';
import { makePools, POOL_SIZE } from './pool';

// Both libraries get the same Float64Array inputs and outputs. (gl-matrix's create() would give
// Float32Array; it is never called here, so glMatrix.setMatrixArrayType is not needed.)

// Every function is read into a module constant once. Under Vitest an imported binding is a getter
// on the module runner's namespace object (twice over through src/math/index.ts's `export *`), and
// calling `hamilton(...)` in the loop would pay that lookup on every call: about 20 ns, five times
// the product itself. A bundled app calls the function directly, which is what this measures.
const ourHamilton = math.hamilton,
  ourSlerp = math.slerp,
  ourRotateVec3 = math.rotateVec3,
  ourQuatFromMat3 = math.quatFromMat3,
  ourMat3FromQuat = math.mat3FromQuat,
  ourQuatFromAxisAngle = math.quatFromAxisAngle,
  ourAxisAngleFromQuat = math.axisAngleFromQuat;
const glMultiply = quat.multiply,
  glSlerp = quat.slerp,
  glTransformQuat = vec3.transformQuat,
  glFromMat3 = quat.fromMat3,
  glMat3FromQuat = mat3.fromQuat,
  glSetAxisAngle = quat.setAxisAngle,
  glGetAxisAngle = quat.getAxisAngle;

const { quatsA, quatsB, vecs, mats, angles, ts } = makePools();
const N = POOL_SIZE;
const outQuat = new Float64Array(4);
const outVec = new Float64Array(3);
const outMat = new Float64Array(9);
const sink = new Float64Array(1);

function check(acc: number): void {
  if (acc !== acc) throw new Error('NaN result');
  sink[0] = acc;
}

const options = { time: 1000, warmupTime: 300 };

describe('Hamilton product: hamilton vs quat.multiply', () => {
  bench(
    'ours',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        ourHamilton(outQuat, quatsA[i] as ReadonlyQuat, quatsB[i] as ReadonlyQuat);
        acc += outQuat[0] as number;
      }
      check(acc);
    },
    options,
  );
  bench(
    'gl-matrix',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        glMultiply(outQuat, quatsA[i] as ReadonlyQuat, quatsB[i] as ReadonlyQuat);
        acc += outQuat[0] as number;
      }
      check(acc);
    },
    options,
  );
});

describe('slerp: slerp vs quat.slerp', () => {
  bench(
    'ours',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        ourSlerp(outQuat, quatsA[i] as ReadonlyQuat, quatsB[i] as ReadonlyQuat, ts[i] as number);
        acc += outQuat[0] as number;
      }
      check(acc);
    },
    options,
  );
  bench(
    'gl-matrix',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        glSlerp(outQuat, quatsA[i] as ReadonlyQuat, quatsB[i] as ReadonlyQuat, ts[i] as number);
        acc += outQuat[0] as number;
      }
      check(acc);
    },
    options,
  );
});

describe('rotate a vector: rotateVec3 vs vec3.transformQuat', () => {
  bench(
    'ours',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        ourRotateVec3(outVec, quatsA[i] as ReadonlyQuat, vecs[i] as ReadonlyVec3);
        acc += outVec[0] as number;
      }
      check(acc);
    },
    options,
  );
  bench(
    'gl-matrix',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        glTransformQuat(outVec, vecs[i] as ReadonlyVec3, quatsA[i] as ReadonlyQuat);
        acc += outVec[0] as number;
      }
      check(acc);
    },
    options,
  );
});

describe('matrix to quaternion: quatFromMat3 vs quat.fromMat3', () => {
  bench(
    'ours',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        ourQuatFromMat3(outQuat, mats[i] as ReadonlyMat3);
        acc += outQuat[0] as number;
      }
      check(acc);
    },
    options,
  );
  bench(
    'gl-matrix',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        glFromMat3(outQuat, mats[i] as ReadonlyMat3);
        acc += outQuat[0] as number;
      }
      check(acc);
    },
    options,
  );
});

describe('quaternion to matrix: mat3FromQuat vs mat3.fromQuat', () => {
  bench(
    'ours',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        ourMat3FromQuat(outMat, quatsA[i] as ReadonlyQuat);
        acc += outMat[0] as number;
      }
      check(acc);
    },
    options,
  );
  bench(
    'gl-matrix',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        glMat3FromQuat(outMat, quatsA[i] as ReadonlyQuat);
        acc += outMat[0] as number;
      }
      check(acc);
    },
    options,
  );
});

describe('axis-angle to quaternion: quatFromAxisAngle vs quat.setAxisAngle', () => {
  bench(
    'ours',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        ourQuatFromAxisAngle(outQuat, vecs[i] as ReadonlyVec3, angles[i] as number);
        acc += outQuat[0] as number;
      }
      check(acc);
    },
    options,
  );
  bench(
    'gl-matrix',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        glSetAxisAngle(outQuat, vecs[i] as ReadonlyVec3, angles[i] as number);
        acc += outQuat[0] as number;
      }
      check(acc);
    },
    options,
  );
});

describe('quaternion to axis-angle: axisAngleFromQuat vs quat.getAxisAngle', () => {
  bench(
    'ours',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        acc += ourAxisAngleFromQuat(outVec, quatsA[i] as ReadonlyQuat);
        acc += outVec[0] as number;
      }
      check(acc);
    },
    options,
  );
  bench(
    'gl-matrix',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        acc += glGetAxisAngle(outVec, quatsA[i] as ReadonlyQuat);
        acc += outVec[0] as number;
      }
      check(acc);
    },
    options,
  );
});

// What the loop costs without a call: the reads of two pool entries and the accumulation. Not part
// of the ratios; bench/report.mjs prints it so the net cost of the cheapest operations can be judged.
describe('loop overhead', () => {
  bench(
    'baseline',
    () => {
      let acc = 0;
      for (let i = 0; i < N; i++) {
        acc +=
          ((quatsA[i] as ReadonlyQuat)[0] as number) * ((quatsB[i] as ReadonlyQuat)[1] as number);
      }
      check(acc);
    },
    options,
  );
});
