/**
 * Allocation check: does an out-first function of src/math allocate on the JS heap per call?
 *
 * Not a timing bench. It runs when Vitest collects this file (so `npm run bench` runs it), prints a
 * table and writes bench/results/allocations.json for bench/report.mjs. Its single bench at the end
 * only exists so Vitest has something to run in the file.
 *
 * Method, per function: warm the loop up (3 × 100 000 calls, so TurboFan has optimized it: the
 * interpreter boxes every intermediate double and would allocate anyway), force a full GC, then make
 * 1 000 000 calls in 100 chunks of 10 000, reading `process.memoryUsage().heapUsed` around each chunk.
 * A chunk during which a scavenge ran shows a drop and is left out; the mean growth of the others,
 * less that of an empty loop (the measurement's own cost), divided by 10 000 is the bytes per call.
 * Scavenges seen by a PerformanceObserver over the 1 000 000 calls are counted too: a call that
 * allocates nothing triggers none. Two controls check the method: an empty loop (must read 0) and
 * a loop that allocates a Float64Array(4) per call (must read ≈ 230 B).
 *
 * `gc` is `globalThis.gc` when the worker runs with --expose-gc, else obtained at run time with
 * v8.setFlagsFromString('--expose-gc') and vm.runInNewContext('gc') (works on Node 20 and 22).
 *
 * Each loop is written out so the call site is monomorphic and the callee can be inlined, as in the
 * timing benches: whether a call allocates is measured where the JIT sees it as an app would.
 */
import type { mat3, quat, ReadonlyMat3, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { writeFileSync, mkdirSync } from 'node:fs';
import { PerformanceObserver } from 'node:perf_hooks';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { quat as glQuat } from 'gl-matrix';
import { bench } from 'vitest';
import M from './bundle';
import { makePools, MASK } from './pool';

const { quatsA, quatsB, vecs, mats, angles, ts } = makePools(0xa110c);
const outQuat: quat = new Float64Array(4);
const outVec: vec3 = new Float64Array(3);
const outMat: mat3 = new Float64Array(9);
const qa = (i: number): ReadonlyQuat => quatsA[i & MASK] as ReadonlyQuat;
const qb = (i: number): ReadonlyQuat => quatsB[i & MASK] as ReadonlyQuat;
const v = (i: number): ReadonlyVec3 => vecs[i & MASK] as ReadonlyVec3;
const m = (i: number): ReadonlyMat3 => mats[i & MASK] as ReadonlyMat3;
const angle = (i: number): number => angles[i & MASK] as number;
const t = (i: number): number => ts[i & MASK] as number;

// Module constants, not namespace reads in the loops (see math.bench.ts).
const {
  identityQuat,
  normalizeQuat,
  hamilton,
  composeRotations,
  conjugate,
  inverse,
  quatExp,
  quatLog,
  quatPow,
  canonical,
  rotateVec3,
  rotateVec3Sandwich,
  quatFromAxisAngle,
  axisAngleFromQuat,
  quatFromRotationVector,
  rotationVectorFromQuat,
  mat3FromQuat,
  quatFromMat3,
  lerp4,
  nlerp,
  slerp,
  squad,
  squadControlPoint,
  sampleQuatSpline,
  angularVelocity,
  quatFromAxisIndex,
  mat3FromAxisIndex,
  quatFromEuler,
  mat3FromEuler,
  eulerFromQuat,
  eulerFromMat3,
  reorthonormalize,
  complexAdd,
  complexMultiply,
  complexFromPolar,
  complexToPolar,
  complexRotate,
  greatCircleRotation,
  stereographicProjection,
  arcballPoint,
  arcballRotation,
  constrainToAxis,
} = M;

const spline = M.createQuatSpline(quatsA.slice(0, 8), undefined);
const sampler = (out: quat, time: number): quat => sampleQuatSpline(out, spline, time);

/** A loop of n calls returning an accumulated component (one boxed double per loop, not per call). */
type Loop = (n: number) => number;

/** The functions under test, in the order of math.bench.ts first. */
const loops: [string, Loop][] = [
  [
    '(control) empty loop',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += qa(i)[0] as number;
      return acc;
    },
  ],
  [
    '(control) new Float64Array(4) per call',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += new Float64Array(4).length;
      return acc;
    },
  ],
  [
    'hamilton',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += hamilton(outQuat, qa(i), qb(i))[0] as number;
      return acc;
    },
  ],
  [
    'slerp',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += slerp(outQuat, qa(i), qb(i), t(i))[0] as number;
      return acc;
    },
  ],
  [
    '(control) gl-matrix quat.slerp',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += glQuat.slerp(outQuat, qa(i), qb(i), t(i))[0] as number;
      return acc;
    },
  ],
  [
    'rotateVec3',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += rotateVec3(outVec, qa(i), v(i))[0] as number;
      return acc;
    },
  ],
  [
    'quatFromMat3',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += quatFromMat3(outQuat, m(i))[0] as number;
      return acc;
    },
  ],
  [
    'mat3FromQuat',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += mat3FromQuat(outMat, qa(i))[0] as number;
      return acc;
    },
  ],
  [
    'quatFromAxisAngle',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += quatFromAxisAngle(outQuat, v(i), angle(i))[0] as number;
      return acc;
    },
  ],
  [
    'axisAngleFromQuat',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += axisAngleFromQuat(outVec, qa(i));
      return acc;
    },
  ],
  [
    'identityQuat',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += identityQuat(outQuat)[3] as number;
      return acc;
    },
  ],
  [
    'normalizeQuat',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += normalizeQuat(outQuat, qa(i))[0] as number;
      return acc;
    },
  ],
  [
    'composeRotations',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += composeRotations(outQuat, qa(i), qb(i))[0] as number;
      return acc;
    },
  ],
  [
    'conjugate',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += conjugate(outQuat, qa(i))[0] as number;
      return acc;
    },
  ],
  [
    'inverse',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += inverse(outQuat, qa(i))[0] as number;
      return acc;
    },
  ],
  [
    'quatExp',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += quatExp(outQuat, qa(i))[0] as number;
      return acc;
    },
  ],
  [
    'quatLog',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += quatLog(outQuat, qa(i))[0] as number;
      return acc;
    },
  ],
  [
    'quatPow',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += quatPow(outQuat, qa(i), t(i))[0] as number;
      return acc;
    },
  ],
  [
    // The same call with a small-integer exponent (a Smi, never boxed): tells the function's own
    // allocation apart from V8 boxing a double argument for a call it did not inline.
    '(control) quatPow with t = 2',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += quatPow(outQuat, qa(i), 2)[0] as number;
      return acc;
    },
  ],
  [
    'canonical',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += canonical(outQuat, qa(i))[0] as number;
      return acc;
    },
  ],
  [
    'rotateVec3Sandwich',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += rotateVec3Sandwich(outVec, qa(i), v(i))[0] as number;
      return acc;
    },
  ],
  [
    'quatFromRotationVector',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += quatFromRotationVector(outQuat, v(i))[0] as number;
      return acc;
    },
  ],
  [
    'rotationVectorFromQuat',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += rotationVectorFromQuat(outVec, qa(i))[0] as number;
      return acc;
    },
  ],
  [
    'lerp4',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += lerp4(outQuat, qa(i), qb(i), t(i))[0] as number;
      return acc;
    },
  ],
  [
    'nlerp',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += nlerp(outQuat, qa(i), qb(i), t(i))[0] as number;
      return acc;
    },
  ],
  [
    'squad',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++)
        acc += squad(outQuat, qa(i), qb(i), qa(i + 1), qb(i + 1), t(i))[0] as number;
      return acc;
    },
  ],
  [
    'squadControlPoint',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++)
        acc += squadControlPoint(outQuat, qa(i), qb(i), qa(i + 1))[0] as number;
      return acc;
    },
  ],
  [
    'sampleQuatSpline',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += sampleQuatSpline(outQuat, spline, 7 * t(i))[0] as number;
      return acc;
    },
  ],
  [
    'angularVelocity (of a spline)',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++)
        acc += angularVelocity(outVec, sampler, 0.5 + 6 * t(i))[0] as number;
      return acc;
    },
  ],
  [
    'quatFromAxisIndex',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += quatFromAxisIndex(outQuat, 1, angle(i))[1] as number;
      return acc;
    },
  ],
  [
    'mat3FromAxisIndex',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += mat3FromAxisIndex(outMat, 2, angle(i))[0] as number;
      return acc;
    },
  ],
  [
    "quatFromEuler (seq 'ZYX')",
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += quatFromEuler(outQuat, v(i), 'ZYX')[0] as number;
      return acc;
    },
  ],
  [
    "mat3FromEuler (seq 'ZYX')",
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += mat3FromEuler(outMat, v(i), 'ZYX')[0] as number;
      return acc;
    },
  ],
  [
    "eulerFromQuat (seq 'ZYX')",
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += eulerFromQuat(outVec, qa(i), 'ZYX')[0] as number;
      return acc;
    },
  ],
  [
    "eulerFromMat3 (seq 'ZYX')",
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += eulerFromMat3(outVec, m(i), 'ZYX')[0] as number;
      return acc;
    },
  ],
  [
    'reorthonormalize',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += reorthonormalize(outMat, m(i))[0] as number;
      return acc;
    },
  ],
  [
    'complexAdd',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += complexAdd(outVec, v(i), v(i + 1))[0] as number;
      return acc;
    },
  ],
  [
    'complexMultiply',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += complexMultiply(outVec, v(i), v(i + 1))[0] as number;
      return acc;
    },
  ],
  [
    'complexFromPolar',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += complexFromPolar(outVec, t(i), angle(i))[0] as number;
      return acc;
    },
  ],
  [
    'complexToPolar',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += complexToPolar(outVec, v(i))[0] as number;
      return acc;
    },
  ],
  [
    'complexRotate',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += complexRotate(outVec, v(i), angle(i))[0] as number;
      return acc;
    },
  ],
  [
    'greatCircleRotation',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += greatCircleRotation(outQuat, v(i), v(i + 1))[0] as number;
      return acc;
    },
  ],
  [
    'stereographicProjection',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += stereographicProjection(outVec, qa(i))[0] as number;
      return acc;
    },
  ],
  [
    'arcballPoint',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += arcballPoint(outVec, t(i), t(i + 1))[2] as number;
      return acc;
    },
  ],
  [
    'arcballRotation',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += arcballRotation(outQuat, v(i), v(i + 1))[0] as number;
      return acc;
    },
  ],
  [
    'constrainToAxis',
    (n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += constrainToAxis(outVec, v(i), v(i + 1))[0] as number;
      return acc;
    },
  ],
];

function getGc(): () => void {
  const exposed = (globalThis as { gc?: () => void }).gc;
  if (exposed) return exposed;
  setFlagsFromString('--expose-gc');
  return runInNewContext('gc') as () => void;
}

const gc = getGc();
let gcEvents = 0;
const observer = new PerformanceObserver((list) => {
  gcEvents += list.getEntries().length;
});
observer.observe({ entryTypes: ['gc'] });
const tick = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));

const CHUNK = 10_000;
const CHUNKS = 100;
const sink = new Float64Array(1);

interface Row {
  name: string;
  bytesPerCall: number;
  gcDuringCalls: number;
  cleanChunks: number;
}

async function measure(
  name: string,
  loop: Loop,
): Promise<Omit<Row, 'bytesPerCall'> & { raw: number }> {
  for (let k = 0; k < 3; k++) sink[0] = loop(100_000);
  gc();
  gc();
  await tick();
  gcEvents = 0;
  let growth = 0;
  let clean = 0;
  for (let c = 0; c < CHUNKS; c++) {
    const before = process.memoryUsage().heapUsed;
    sink[0] = loop(CHUNK);
    const after = process.memoryUsage().heapUsed;
    if (after >= before) {
      growth += after - before;
      clean++;
    }
  }
  await tick();
  const gcDuringCalls = gcEvents;
  return { name, raw: clean > 0 ? growth / clean / CHUNK : NaN, gcDuringCalls, cleanChunks: clean };
}

const measured = [];
for (const [name, loop] of loops) measured.push(await measure(name, loop));
observer.disconnect();
const overhead = measured[0]?.raw ?? 0;
const rows: Row[] = measured.map(({ raw, ...rest }) => ({
  ...rest,
  bytesPerCall: Math.max(0, raw - overhead),
}));

/**
 * Allocates: 8 bytes or more per call left after the control (the smallest heap object, a boxed
 * double, is 16), or GCs during the calls (1 000 000 calls of 16 B would fill the young generation
 * several times over; one stray GC may come from the worker itself, so it takes two).
 */
const allocates = (row: Row): boolean => !(row.bytesPerCall < 8) || row.gcDuringCalls >= 2;

console.log(
  [
    `Heap allocation per call (${CHUNKS * CHUNK} calls each, Node ${process.version}, ` +
      `gc ${'gc' in globalThis ? 'exposed by --expose-gc' : 'via v8.setFlagsFromString'}):`,
    ...rows.map(
      (row) =>
        `  ${allocates(row) ? 'ALLOCATES' : 'ok       '}  ${row.name.padEnd(40)} ` +
        `${row.bytesPerCall.toFixed(2).padStart(8)} B/call  ${String(row.gcDuringCalls).padStart(5)} GCs`,
    ),
  ].join('\n'),
);

mkdirSync(new URL('./results/', import.meta.url), { recursive: true });
writeFileSync(
  new URL('./results/allocations.json', import.meta.url),
  JSON.stringify(
    {
      node: process.version,
      calls: CHUNKS * CHUNK,
      rows: rows.map((row) => ({ ...row, allocates: allocates(row) })),
    },
    null,
    2,
  ) + '\n',
);

bench(
  'allocation check (see the printed table)',
  () => {
    sink[0] = 0;
  },
  { iterations: 1, time: 0, warmupIterations: 0, warmupTime: 0 },
);
