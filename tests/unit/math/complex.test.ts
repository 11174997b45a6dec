import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  complexAbs,
  complexAdd,
  complexArg,
  complexFromPolar,
  complexMultiply,
  complexPower,
  complexRotate,
  complexToPolar,
  wrapAngle,
} from '../../../src/math';
import { angle, expectClose, finite, RUNS } from './helpers';

const c2 = () => new Float64Array(2);
const complexArb = () => fc.tuple(finite(10), finite(10)).map((z) => Float64Array.from(z));

describe('complex numbers', () => {
  it('add and multiply as the lecture writes: (a + bi)(c + di) = (ac − bd) + (ad + bc)i', () => {
    expectClose(complexAdd(c2(), [1, 2], [3, -5]), [4, -3]);
    expectClose(complexMultiply(c2(), [1, 2], [3, 4]), [-5, 10]);
    expectClose(complexMultiply(c2(), [0, 1], [0, 1]), [-1, 0]); // i² = −1
    expect(complexAbs([3, 4])).toBe(5);
    // The argument is in (−π, π]: −1 − 0i is at +π, not −π.
    expect(complexArg([-1, -0])).toBe(Math.PI);
  });

  it('multiply lengths and add angles', () => {
    fc.assert(
      fc.property(complexArb(), complexArb(), (z, w) => {
        const product = complexMultiply(c2(), z, w);
        expect(complexAbs(product)).toBeCloseTo(complexAbs(z) * complexAbs(w), 9);
        if (complexAbs(z) > 1e-3 && complexAbs(w) > 1e-3) {
          const expected = wrapAngle(complexArg(z) + complexArg(w));
          expect(Math.cos(complexArg(product) - expected)).toBeCloseTo(1, 9);
        }
      }),
      RUNS,
    );
  });

  it('e^{iφ} lies on the unit circle and polar form round-trips', () => {
    fc.assert(
      fc.property(angle(), fc.double({ min: 0.01, max: 100, noNaN: true }), (phi, r) => {
        const unit = complexFromPolar(c2(), 1, phi);
        expect(complexAbs(unit)).toBeCloseTo(1, 15);
        const polar = complexToPolar(c2(), complexFromPolar(c2(), r, phi));
        expect(polar[0]).toBeCloseTo(r, 12);
        expect(Math.cos(polar[1]! - phi)).toBeCloseTo(1, 12);
      }),
      RUNS,
    );
  });

  it('multiplying by e^{iφ} rotates by φ and keeps the length', () => {
    fc.assert(
      fc.property(complexArb(), angle(), (z, phi) => {
        const rotated = complexRotate(c2(), z, phi);
        expectClose(rotated, complexMultiply(c2(), complexFromPolar(c2(), 1, phi), z), 1e-12);
        expect(complexAbs(rotated)).toBeCloseTo(complexAbs(z), 10);
      }),
      RUNS,
    );
    expectClose(complexRotate(c2(), [1, 0], Math.PI / 2), [0, 1], 1e-15);
  });
});

describe('powers and directions', () => {
  it('zⁿ is z multiplied n times: lengths to the power n, angles times n', () => {
    expectClose(complexPower(c2(), [3, 4], 0), [1, 0]);
    expectClose(complexPower(c2(), [3, 4], 1), [3, 4]);
    expectClose(complexPower(c2(), [0, 1], 2), [-1, 0]); // i² = −1
    expectClose(complexPower(c2(), [0, 1], 4), [1, 0], 1e-15);
    fc.assert(
      fc.property(
        fc.double({ min: 0.5, max: 1.5, noNaN: true }),
        angle(),
        fc.integer({ min: 0, max: 36 }),
        (r, phi, n) => {
          const z = complexFromPolar(c2(), r, phi);
          let product: Float64Array = Float64Array.from([1, 0]);
          for (let k = 0; k < n; k++) product = complexMultiply(c2(), product, z) as Float64Array;
          expectClose(complexPower(c2(), z, n), product, 1e-12);
          expectClose(complexPower(c2(), z, n), complexFromPolar(c2(), r ** n, n * phi), 1e-9);
        },
      ),
      RUNS,
    );
  });

  it('zⁿ may write over z, and leaves its input alone otherwise', () => {
    const z = Float64Array.from([0.6, 0.8]);
    const expected = complexPower(c2(), z, 3);
    expectClose(z, [0.6, 0.8]);
    expectClose(complexPower(z, z, 3), expected);
  });
});
