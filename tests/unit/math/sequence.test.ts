import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  AXIS_ORDERS,
  frobeniusDistance,
  mat3FromEuler,
  mat3FromQuat,
  mat3FromSequence,
  multiplyMat3,
  quatFromEuler,
  quatFromSequence,
  reversedSequence,
  rotateVec3,
  rotationAngleBetween,
  sameOrientation,
  sequenceAxes,
  sequenceConvention,
  turningAxis,
  type AxisIndex,
  type ElementaryRotation,
  type EulerSequence,
} from '../../../src/math';
import { angle, deg, expectClose, expectSameRotation, fromRows, RUNS } from './helpers';

const x = (degrees: number): ElementaryRotation => ({ axis: 0, angleInRadians: deg(degrees) });
const y = (degrees: number): ElementaryRotation => ({ axis: 1, angleInRadians: deg(degrees) });
const z = (degrees: number): ElementaryRotation => ({ axis: 2, angleInRadians: deg(degrees) });
const m9 = () => new Float64Array(9);
const q4 = () => new Float64Array(4);

const step = () =>
  fc
    .record({ axis: fc.constantFrom<AxisIndex>(0, 1, 2), angleInRadians: angle() })
    .map((s) => s as ElementaryRotation);

describe('the lecture’s products (erratum 2)', () => {
  // Rx(90°)Ry(90°): Ry first, then Rx, about the world axes; or Rx first, then Ry about the body's.
  const a = mat3FromSequence(m9(), [y(90), x(90)], 'world');
  const b = mat3FromSequence(m9(), [x(90), y(90)], 'world');

  it('Rx(90°)Ry(90°) = [[0,0,1],[1,0,0],[0,1,0]], not Rx(90°) as printed', () => {
    expectClose(
      a,
      fromRows([
        [0, 0, 1],
        [1, 0, 0],
        [0, 1, 0],
      ]),
      1e-15,
    );
    expectClose(mat3FromSequence(m9(), [x(90), y(90)], 'body'), a, 1e-15);
  });

  it('Ry(90°)Rx(90°) = [[0,1,0],[0,0,−1],[−1,0,0]], not Ry(90°) as printed', () => {
    expectClose(
      b,
      fromRows([
        [0, 1, 0],
        [0, 0, -1],
        [-1, 0, 0],
      ]),
      1e-15,
    );
  });

  it('‖A − B‖ = √6, and the two orientations are 120° apart (2√2 sin 60° = √6)', () => {
    expect(frobeniusDistance(a, b)).toBeCloseTo(Math.sqrt(6), 14);
    const qa = quatFromSequence(q4(), [y(90), x(90)], 'world');
    const qb = quatFromSequence(q4(), [x(90), y(90)], 'world');
    expect(rotationAngleBetween(qa, qb)).toBeCloseTo(deg(120), 12);
  });

  it('Ry(180°)Rx(180°) = Rz(180°) (the "Equivalências" slide)', () => {
    const t = mat3FromSequence(m9(), [x(180), y(180)], 'world');
    expect(frobeniusDistance(t, mat3FromSequence(m9(), [z(180)], 'world'))).toBeLessThan(1e-15);
    expect(sameOrientation(t, mat3FromSequence(m9(), [z(170)], 'world'))).toBe(false);
  });

  it('Rx(90°)Ry(90°)Rx(−90°) = Rz(90°): a turn about y seen through a turn about x', () => {
    const t = mat3FromSequence(m9(), [x(-90), y(90), x(90)], 'world');
    expect(frobeniusDistance(t, mat3FromSequence(m9(), [z(90)], 'world'))).toBeLessThan(1e-15);
  });

  it('three half-turns about x, y and z give no rotation at all', () => {
    const t = mat3FromSequence(m9(), [x(180), y(180), z(180)], 'world');
    expect(frobeniusDistance(t, mat3FromSequence(m9(), [], 'world'))).toBeLessThan(1e-15);
  });
});

describe('quatFromSequence', () => {
  it('is the identity with no turns or no progress', () => {
    expectClose(quatFromSequence(q4(), [], 'world'), [0, 0, 0, 1]);
    expectClose(quatFromSequence(q4(), [x(30), y(40)], 'body', 0), [0, 0, 0, 1]);
    expectClose(quatFromSequence(q4(), [x(30)], 'body', Number.NaN), [0, 0, 0, 1]);
  });

  it('agrees with the matrix product, for either reading', () => {
    fc.assert(
      fc.property(fc.array(step(), { maxLength: 4 }), fc.boolean(), (steps, body) => {
        const frame = body ? 'body' : 'world';
        const fromQuat = mat3FromQuat(m9(), quatFromSequence(q4(), steps, frame));
        expectClose(fromQuat, mat3FromSequence(m9(), steps, frame), 1e-12);
      }),
      RUNS,
    );
  });

  it('a body reading is the world reading of the reversed turns', () => {
    fc.assert(
      fc.property(fc.array(step(), { maxLength: 4 }), (steps) => {
        expectSameRotation(
          quatFromSequence(q4(), steps, 'body'),
          quatFromSequence(q4(), reversedSequence(steps), 'world'),
        );
      }),
      RUNS,
    );
  });

  it('is SciPy’s convention for three turns: world xyz, body XYZ', () => {
    fc.assert(
      fc.property(fc.constantFrom(...AXIS_ORDERS), angle(), angle(), angle(), (order, a, b, c) => {
        const [i, j, k] = sequenceAxes(order);
        const steps = [
          { axis: i, angleInRadians: a },
          { axis: j, angleInRadians: b },
          { axis: k, angleInRadians: c },
        ];
        const lower = order.toLowerCase() as EulerSequence;
        expectSameRotation(
          quatFromSequence(q4(), steps, 'body'),
          quatFromEuler(q4(), [a, b, c], order),
        );
        expectSameRotation(
          quatFromSequence(q4(), steps, 'world'),
          quatFromEuler(q4(), [a, b, c], lower),
        );
        expect(sequenceConvention(steps, 'body')).toBe(order);
        expect(sequenceConvention(steps, 'world')).toBe(lower);
      }),
      RUNS,
    );
  });

  it('progress 1.5 is the first turn and half the second', () => {
    const steps = [x(90), y(60)];
    expectSameRotation(
      quatFromSequence(q4(), steps, 'world', 1.5),
      quatFromSequence(q4(), [x(90), y(30)], 'world'),
    );
    expectSameRotation(
      quatFromSequence(q4(), steps, 'body', 9),
      quatFromSequence(q4(), steps, 'body'),
    );
  });
});

describe('turningAxis', () => {
  it('is the fixed world axis in the world reading', () => {
    expectClose(turningAxis(new Float64Array(3), [x(90), y(90)], 'world', 1), [0, 1, 0]);
  });

  it('is the body axis moved by the earlier turns in the body reading', () => {
    // After Rx(90°) the body's y points along world z.
    expectClose(turningAxis(new Float64Array(3), [x(90), y(90)], 'body', 1), [0, 0, 1], 1e-15);
    expectClose(turningAxis(new Float64Array(3), [x(90), y(90)], 'body', 0), [1, 0, 0]);
  });

  it('is left where it is by its own turn (so the body turn is about a fixed line)', () => {
    fc.assert(
      fc.property(fc.array(step(), { minLength: 1, maxLength: 3 }), (steps) => {
        const last = steps.length - 1;
        const axis = turningAxis(new Float64Array(3), steps, 'body', last);
        const e = [0, 0, 0];
        e[(steps[last] as ElementaryRotation).axis] = 1;
        const after = rotateVec3(new Float64Array(3), quatFromSequence(q4(), steps, 'body'), e);
        expectClose(after, axis, 1e-12);
      }),
      RUNS,
    );
  });
});

describe('sequenceConvention', () => {
  it('is null unless there are three turns with no axis repeated in a row', () => {
    expect(sequenceConvention([x(1), y(1)], 'world')).toBeNull();
    expect(sequenceConvention([x(1), x(1), y(1)], 'body')).toBeNull();
    expect(sequenceConvention([z(1), x(1), z(1)], 'body')).toBe('ZXZ');
  });
});

describe('frobeniusDistance and multiplyMat3', () => {
  it('is 2√2 sin(φ/2) between two rotations φ apart', () => {
    fc.assert(
      fc.property(angle(), angle(), angle(), angle(), (a, b, c, d) => {
        const qa = quatFromEuler(q4(), [a, b, c], 'ZYX');
        const qb = quatFromEuler(q4(), [d, 0, 0], 'ZYX');
        const phi = rotationAngleBetween(qa, qb);
        const distance = frobeniusDistance(mat3FromQuat(m9(), qa), mat3FromQuat(m9(), qb));
        expect(distance).toBeCloseTo(2 * Math.SQRT2 * Math.sin(phi / 2), 9);
      }),
      RUNS,
    );
  });

  it('multiplies in place (out aliasing a or b)', () => {
    const a = mat3FromEuler(m9(), [0.3, 0.2, 0.1], 'XYZ');
    const b = mat3FromEuler(m9(), [-0.5, 0.4, 0.9], 'zyx');
    const ab = multiplyMat3(m9(), a, b);
    expectClose(multiplyMat3(Float64Array.from(a), Float64Array.from(a), b), ab);
    const copyB = Float64Array.from(b);
    expectClose(multiplyMat3(copyB, a, copyB), ab);
    expectClose(
      ab,
      mat3FromQuat(
        m9(),
        quatFromSequence(
          q4(),
          [
            { axis: 0, angleInRadians: 0.3 },
            { axis: 1, angleInRadians: 0.2 },
            { axis: 2, angleInRadians: 0.1 },
            { axis: 0, angleInRadians: 0.9 },
            { axis: 1, angleInRadians: 0.4 },
            { axis: 2, angleInRadians: -0.5 },
          ],
          'body',
        ),
      ),
      1e-12,
    );
  });
});
