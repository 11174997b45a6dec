/**
 * Every out-first function, three promises (gl-matrix and wgpu-matrix test the same): the inputs are
 * left untouched, `out` may be one of the inputs, and finite input never gives NaN.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as math from '../../../src/math';
import { anyQuat, finite, RUNS, unitQuat, vec3Arb } from './helpers';

type Input = Float64Array | number | string;
interface Case {
  readonly name: string;
  readonly outSize: number;
  readonly inputs: fc.Arbitrary<Input[]>;
  readonly call: (out: Float64Array, ...inputs: Input[]) => unknown;
}

const t = () => fc.double({ min: -0.5, max: 1.5, noNaN: true });
const seq = () => fc.constantFrom(...math.EULER_SEQUENCES);
const matrix = () =>
  fc.array(finite(2), { minLength: 9, maxLength: 9 }).map((a) => Float64Array.from(a));
const rotationMatrix = () =>
  unitQuat().map((r) => math.mat3FromQuat(new Float64Array(9), r) as Float64Array);
const complexArb = () => fc.tuple(finite(10), finite(10)).map((z) => Float64Array.from(z));
const unitVector = () =>
  unitQuat().map((r) => r.subarray(0, 3).map((c, _, v) => c / Math.hypot(...v)));
const path = () => fc.constantFrom('shortest', 'direct');

/* eslint-disable @typescript-eslint/no-explicit-any -- the table calls each function generically */
const f = (fn: (...args: any[]) => unknown) => fn as Case['call'];
const cases: Case[] = [
  { name: 'hamilton', outSize: 4, inputs: fc.tuple(anyQuat(), anyQuat()), call: f(math.hamilton) },
  {
    name: 'composeRotations',
    outSize: 4,
    inputs: fc.tuple(unitQuat(), unitQuat()),
    call: f(math.composeRotations),
  },
  { name: 'conjugate', outSize: 4, inputs: fc.tuple(anyQuat()), call: f(math.conjugate) },
  { name: 'inverse', outSize: 4, inputs: fc.tuple(anyQuat()), call: f(math.inverse) },
  { name: 'normalizeQuat', outSize: 4, inputs: fc.tuple(anyQuat()), call: f(math.normalizeQuat) },
  { name: 'canonical', outSize: 4, inputs: fc.tuple(anyQuat()), call: f(math.canonical) },
  { name: 'quatExp', outSize: 4, inputs: fc.tuple(anyQuat()), call: f(math.quatExp) },
  { name: 'quatLog', outSize: 4, inputs: fc.tuple(anyQuat()), call: f(math.quatLog) },
  { name: 'quatPow', outSize: 4, inputs: fc.tuple(unitQuat(), t()), call: f(math.quatPow) },
  {
    name: 'rotateVec3',
    outSize: 3,
    inputs: fc.tuple(unitQuat(), vec3Arb()),
    call: f(math.rotateVec3),
  },
  {
    name: 'rotateVec3Sandwich',
    outSize: 3,
    inputs: fc.tuple(anyQuat(), vec3Arb()),
    call: f(math.rotateVec3Sandwich),
  },
  {
    name: 'quatFromAxisAngle',
    outSize: 4,
    inputs: fc.tuple(vec3Arb(), finite(20)),
    call: f(math.quatFromAxisAngle),
  },
  {
    name: 'quatFromRotationVector',
    outSize: 4,
    inputs: fc.tuple(vec3Arb()),
    call: f(math.quatFromRotationVector),
  },
  {
    name: 'rotationVectorFromQuat',
    outSize: 3,
    inputs: fc.tuple(anyQuat()),
    call: f(math.rotationVectorFromQuat),
  },
  {
    name: 'axisAngleFromQuat',
    outSize: 3,
    inputs: fc.tuple(anyQuat()),
    call: f(math.axisAngleFromQuat),
  },
  { name: 'mat3FromQuat', outSize: 9, inputs: fc.tuple(anyQuat()), call: f(math.mat3FromQuat) },
  { name: 'quatFromMat3', outSize: 4, inputs: fc.tuple(matrix()), call: f(math.quatFromMat3) },
  {
    name: 'quatFromEuler',
    outSize: 4,
    inputs: fc.tuple(vec3Arb(10), seq()),
    call: f(math.quatFromEuler),
  },
  {
    name: 'quatFromEulerPartial',
    outSize: 4,
    inputs: fc.tuple(vec3Arb(10), seq(), fc.double({ min: -1, max: 4, noNaN: true })),
    call: f(math.quatFromEulerPartial),
  },
  {
    name: 'mat3FromEuler',
    outSize: 9,
    inputs: fc.tuple(vec3Arb(10), seq()),
    call: f(math.mat3FromEuler),
  },
  {
    name: 'eulerFromQuat',
    outSize: 3,
    inputs: fc.tuple(anyQuat(), seq()),
    call: f(math.eulerFromQuat),
  },
  {
    name: 'eulerFromMat3',
    outSize: 3,
    inputs: fc.tuple(rotationMatrix(), seq()),
    call: f(math.eulerFromMat3),
  },
  {
    name: 'reorthonormalize',
    outSize: 9,
    inputs: fc.tuple(matrix()),
    call: f(math.reorthonormalize),
  },
  { name: 'lerp4', outSize: 4, inputs: fc.tuple(anyQuat(), anyQuat(), t()), call: f(math.lerp4) },
  {
    name: 'nlerp',
    outSize: 4,
    inputs: fc.tuple(unitQuat(), unitQuat(), t(), path()),
    call: f(math.nlerp),
  },
  {
    name: 'slerp',
    outSize: 4,
    inputs: fc.tuple(unitQuat(), unitQuat(), t(), path()),
    call: f(math.slerp),
  },
  {
    name: 'squadControlPoint',
    outSize: 4,
    inputs: fc.tuple(unitQuat(), unitQuat(), unitQuat()),
    call: f(math.squadControlPoint),
  },
  {
    name: 'squad',
    outSize: 4,
    inputs: fc.tuple(unitQuat(), unitQuat(), unitQuat(), unitQuat(), t()),
    call: f(math.squad),
  },
  {
    name: 'complexAdd',
    outSize: 2,
    inputs: fc.tuple(complexArb(), complexArb()),
    call: f(math.complexAdd),
  },
  {
    name: 'complexMultiply',
    outSize: 2,
    inputs: fc.tuple(complexArb(), complexArb()),
    call: f(math.complexMultiply),
  },
  {
    name: 'complexToPolar',
    outSize: 2,
    inputs: fc.tuple(complexArb()),
    call: f(math.complexToPolar),
  },
  {
    name: 'complexRotate',
    outSize: 2,
    inputs: fc.tuple(complexArb(), finite(10)),
    call: f(math.complexRotate),
  },
  {
    name: 'greatCircleRotation',
    outSize: 4,
    inputs: fc.tuple(vec3Arb(), vec3Arb()),
    call: f(math.greatCircleRotation),
  },
  {
    name: 'stereographicProjection',
    outSize: 3,
    inputs: fc.tuple(unitQuat()),
    call: f(math.stereographicProjection),
  },
  {
    name: 'greatCirclePoint',
    outSize: 4,
    inputs: fc.tuple(unitQuat(), unitQuat(), finite(10)),
    call: f(math.greatCirclePoint),
  },
  {
    name: 'tangentAlongAxis',
    outSize: 4,
    inputs: fc.tuple(unitQuat(), unitVector()),
    call: f(math.tangentAlongAxis),
  },
  {
    name: 'greatArcBetween',
    outSize: 4,
    inputs: fc.tuple(unitQuat(), unitQuat()),
    call: f(math.greatArcBetween),
  },
  {
    name: 'clipToBall',
    outSize: 3,
    inputs: fc.tuple(vec3Arb(100), fc.double({ min: 0.1, max: 10, noNaN: true })),
    call: f(math.clipToBall),
  },
  {
    name: 'arcballRotation',
    outSize: 4,
    inputs: fc.tuple(vec3Arb(1), vec3Arb(1)),
    call: f(math.arcballRotation),
  },
  {
    name: 'constrainToAxis',
    outSize: 3,
    inputs: fc.tuple(
      vec3Arb(1),
      unitQuat().map((r) => r.subarray(0, 3).map((c, _, v) => c / Math.hypot(...v))),
    ),
    call: f(math.constrainToAxis),
  },
  {
    name: 'arcballOrientation',
    outSize: 4,
    inputs: fc.tuple(unitQuat(), unitQuat(), vec3Arb(1), vec3Arb(1)),
    call: f(math.arcballOrientation),
  },
  {
    name: 'arcPoint',
    outSize: 3,
    inputs: fc.tuple(unitVector(), unitVector(), t()),
    call: f(math.arcPoint),
  },
  {
    name: 'constraintArcPoint',
    outSize: 3,
    inputs: fc.tuple(unitVector(), t()),
    call: f(math.constraintArcPoint),
  },
];
/* eslint-enable @typescript-eslint/no-explicit-any */

const copy = (inputs: Input[]) =>
  inputs.map((x) => (x instanceof Float64Array ? Float64Array.from(x) : x));

describe.each(cases)('$name', ({ outSize, inputs, call }) => {
  it('leaves its inputs untouched and gives finite output', () => {
    fc.assert(
      fc.property(inputs, (args) => {
        const before = copy(args);
        const out = new Float64Array(outSize).fill(NaN);
        const returned = call(out, ...args);
        expect(args).toEqual(before);
        if (returned instanceof Float64Array) expect(returned).toBe(out);
        expect(Array.from(out).every(Number.isFinite)).toBe(true);
        if (typeof returned === 'number') expect(Number.isFinite(returned)).toBe(true);
      }),
      RUNS,
    );
  });

  it('gives the same result when out is one of its inputs', () => {
    fc.assert(
      fc.property(inputs, (args) => {
        const expected = new Float64Array(outSize);
        const expectedReturn = call(expected, ...copy(args));
        args.forEach((arg, index) => {
          if (!(arg instanceof Float64Array) || arg.length !== outSize) return;
          const aliased = copy(args);
          const out = aliased[index] as Float64Array;
          const returned = call(out, ...aliased);
          expect(Array.from(out)).toEqual(Array.from(expected));
          if (typeof returned === 'number') expect(returned).toBe(expectedReturn);
        });
      }),
      RUNS,
    );
  });
});
