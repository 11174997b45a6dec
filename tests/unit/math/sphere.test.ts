import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  angle4D,
  greatCircleRotation,
  hamilton,
  intersectRaySphere,
  longitudeLatitudeFromPoint,
  pointFromLongitudeLatitude,
  quatFromAxisAngle,
  rotateVec3,
  rotationAngleBetween,
  STEREOGRAPHIC_INFINITY,
  stereographicProjection,
} from '../../../src/math';
import { allFinite, expectClose, RUNS, unitQuat, vec3Arb } from './helpers';

const q4 = () => new Float64Array(4);
const v3 = () => new Float64Array(3);
const unit3 = () =>
  vec3Arb(1)
    .filter((v) => Math.hypot(...v) > 1e-3)
    .map((v) => {
      const n = Math.hypot(...v);
      return v.map((c) => c / n);
    });

describe('greatCircleRotation', () => {
  it('takes P to P′ about P × P′ by the angle between them', () => {
    fc.assert(
      fc.property(unit3(), unit3(), (p, pPrime) => {
        const r = greatCircleRotation(q4(), p, pPrime);
        expectClose(rotateVec3(v3(), r, p), pPrime, 1e-9);
        const cosine = p[0]! * pPrime[0]! + p[1]! * pPrime[1]! + p[2]! * pPrime[2]!;
        const angle = 2 * Math.atan2(Math.hypot(r[0]!, r[1]!, r[2]!), r[3]!);
        expect(Math.cos(angle)).toBeCloseTo(cosine, 9);
      }),
      RUNS,
    );
  });

  it('handles equal, opposite, tiny-angle and unnormalized points', () => {
    const p = [0, 0.6, 0.8];
    expectClose(greatCircleRotation(q4(), p, p), [0, 0, 0, 1], 1e-15);
    const opposite = greatCircleRotation(q4(), p, [0, -0.6, -0.8]);
    expectClose(rotateVec3(v3(), opposite, p), [0, -0.6, -0.8], 1e-14);
    expectClose(
      rotateVec3(v3(), greatCircleRotation(q4(), [1, 0, 0], [-1, 0, 0]), [1, 0, 0]),
      [-1, 0, 0],
      1e-14,
    );
    const near = greatCircleRotation(q4(), [1, 0, 0], [1, 1e-9, 0]);
    expectClose(near, [0, 0, 5e-10, 1], 1e-15);
    expectClose(
      rotateVec3(v3(), greatCircleRotation(q4(), [3, 0, 0], [0, 0, 7]), [1, 0, 0]),
      [0, 0, 1],
      1e-15,
    );
    expectClose(greatCircleRotation(q4(), [0, 0, 0], [1, 0, 0]), [0, 0, 0, 1]);
  });
});

describe('stereographicProjection', () => {
  it('sends 1 to the origin, the w = 0 great sphere to the unit sphere, φ to tan(φ/2)', () => {
    expectClose(stereographicProjection(v3(), [0, 0, 0, 1]), [0, 0, 0]);
    expectClose(stereographicProjection(v3(), [0, 1, 0, 0]), [0, 1, 0]);
    fc.assert(
      fc.property(unitQuat(), (r) => {
        const p = stereographicProjection(v3(), r);
        const phi = angle4D(r, [0, 0, 0, 1]);
        if (phi < 3) expect(Math.hypot(...p)).toBeCloseTo(Math.tan(phi / 2), 8);
        expect(allFinite(p)).toBe(true);
      }),
      RUNS,
    );
  });

  it('puts q and −q at inverse points: |P(q)| · |P(−q)| = 1, on opposite rays', () => {
    fc.assert(
      fc.property(unitQuat(), (r) => {
        const a = stereographicProjection(v3(), r);
        const b = stereographicProjection(
          v3(),
          Float64Array.from(r, (c) => -c),
        );
        const la = Math.hypot(...a),
          lb = Math.hypot(...b);
        if (la > 1e-6 && lb > 1e-6) {
          expect(la * lb).toBeCloseTo(1, 8);
          expect((a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!) / (la * lb)).toBeCloseTo(-1, 8);
        }
      }),
      RUNS,
    );
  });

  it('sends −1, the centre of projection, far away but finite', () => {
    expectClose(stereographicProjection(v3(), [0, 0, 0, -1]), [STEREOGRAPHIC_INFINITY, 0, 0]);
    expect(Math.hypot(...stereographicProjection(v3(), [1e-20, 0, 0, -1]))).toBeCloseTo(
      STEREOGRAPHIC_INFINITY,
      -3,
    );
  });
});

describe('4D and 3D angles', () => {
  it('the 4D angle is half the 3D rotation angle (lecture, “Produto interno”)', () => {
    fc.assert(
      fc.property(
        unitQuat(),
        fc.double({ min: 0, max: Math.PI, noNaN: true }),
        unit3(),
        (p, theta, axis) => {
          const turned = hamilton(q4(), quatFromAxisAngle(q4(), axis, theta), p);
          expect(angle4D(p, turned)).toBeCloseTo(theta / 2, 9);
          expect(rotationAngleBetween(p, turned)).toBeCloseTo(theta, 9);
          const negated = Float64Array.from(turned, (c) => -c);
          expect(rotationAngleBetween(p, negated)).toBeCloseTo(theta, 9);
          expect(angle4D(p, negated)).toBeCloseTo(Math.PI - theta / 2, 9);
        },
      ),
      RUNS,
    );
  });

  it('are exact for tiny angles, where acos of the dot product is not', () => {
    const a = quatFromAxisAngle(q4(), [1, 0, 0], 0);
    const b = quatFromAxisAngle(q4(), [1, 0, 0], 2e-10);
    expect(angle4D(a, b)).toBeCloseTo(1e-10, 22);
    expect(rotationAngleBetween(a, b)).toBeCloseTo(2e-10, 22);
  });
});

describe('longitude and latitude', () => {
  it('go to a point and back', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -Math.PI + 1e-9, max: Math.PI, noNaN: true }),
        fc.double({ min: -Math.PI / 2 + 1e-6, max: Math.PI / 2 - 1e-6, noNaN: true }),
        (longitude, latitude) => {
          const p = pointFromLongitudeLatitude(v3(), longitude, latitude, 2);
          expect(Math.hypot(...p)).toBeCloseTo(2, 12);
          const out: [number, number] = [0, 0];
          longitudeLatitudeFromPoint(out, p);
          expect(out[0]).toBeCloseTo(longitude, 9);
          expect(out[1]).toBeCloseTo(latitude, 9);
        },
      ),
      RUNS,
    );
  });

  it('put the axes where the names say, and give the poles longitude 0', () => {
    expectClose(pointFromLongitudeLatitude(v3(), 0, 0), [1, 0, 0], 1e-15);
    expectClose(pointFromLongitudeLatitude(v3(), Math.PI / 2, 0), [0, 1, 0], 1e-15);
    expectClose(pointFromLongitudeLatitude(v3(), 0, Math.PI / 2), [0, 0, 1], 1e-15);
    const out: [number, number] = [1, 1];
    expect(longitudeLatitudeFromPoint(out, [0, 0, -3])).toEqual([0, -Math.PI / 2]);
    expect(longitudeLatitudeFromPoint(out, [0, 0, 0])).toEqual([0, 0]);
    expect(longitudeLatitudeFromPoint(out, [-1, -0, 0])[0]).toBe(Math.PI);
  });
});

describe('intersectRaySphere', () => {
  it('finds the front and back crossings', () => {
    const out = v3();
    expect(intersectRaySphere(out, [5, 0, 0], [-1, 0, 0], 2)).toBe(true);
    expectClose(out, [2, 0, 0]);
    expect(intersectRaySphere(out, [5, 0, 0], [-3, 0, 0], 2, 'back')).toBe(true);
    expectClose(out, [-2, 0, 0]);
    // From inside, the front crossing is behind: the ray's own crossing is the far one.
    expect(intersectRaySphere(out, [0, 0, 0], [0, 1, 0], 1, 'back')).toBe(true);
    expectClose(out, [0, 1, 0]);
  });

  it('takes the rim point nearest a ray that misses', () => {
    const out = v3();
    expect(intersectRaySphere(out, [5, 3, 0], [-1, 0, 0], 2)).toBe(false);
    expectClose(out, [0, 2, 0]);
    // The sphere behind the ray.
    expect(intersectRaySphere(out, [5, 1, 0], [1, 0, 0], 2)).toBe(false);
    expect(Math.hypot(...out)).toBeCloseTo(2, 12);
    expect(allFinite(out)).toBe(true);
    // A zero direction: still a point on the sphere, never NaN.
    expect(intersectRaySphere(out, [0, 0, 3], [0, 0, 0], 2)).toBe(false);
    expectClose(out, [0, 0, 2]);
  });

  it('always lands on the sphere', () => {
    fc.assert(
      fc.property(vec3Arb(10), vec3Arb(1), (origin, direction) => {
        const out = v3();
        intersectRaySphere(out, origin, direction, 1.5);
        expect(allFinite(out)).toBe(true);
        expect(Math.hypot(...out)).toBeCloseTo(1.5, 9);
      }),
      RUNS,
    );
  });
});
