import { describe, expect, it } from 'vitest';
import {
  diagnose,
  expectedRotation,
  gradeCases,
  KNOWN_POSES,
  MISTAKES,
  RANDOM_CASES,
  SCALED_CASES,
  type Quat4,
  type Vec3,
} from '../../../../src/slides/exercise/diagnosis';
import { hamilton, quatFromAxisAngle } from '../../../../src/math/quat';

const cases = gradeCases();
/** What a shader computing `f` would capture, rounded to float32 as the GPU gives it. */
const run = (f: (q: Quat4, v: Vec3) => Vec3) =>
  cases.map((c) => [...f(c.q, c.v).map(Math.fround), 1]);
const first = (mistake: keyof typeof MISTAKES) => (q: Quat4, v: Vec3) =>
  MISTAKES[mistake](q, v)[0] as Vec3;

describe('the grade cases', () => {
  it('are at least 200 random pairs, the non-unit ones and the known poses, the same every time', () => {
    expect(cases.filter((c) => c.kind === 'random')).toHaveLength(RANDOM_CASES);
    expect(RANDOM_CASES).toBeGreaterThanOrEqual(200);
    expect(cases.filter((c) => c.kind === 'scaled')).toHaveLength(SCALED_CASES);
    expect(cases.filter((c) => c.kind === 'pose')).toHaveLength(KNOWN_POSES.length);
    expect(gradeCases()).toEqual(cases);
    for (const c of cases.filter((c) => c.kind === 'scaled')) {
      const length = Math.hypot(...c.q);
      expect(Math.abs(length - 1)).toBeGreaterThan(0.19);
    }
  });

  it('expect the poses of the WebGL tests where those tests put them', () => {
    for (const pose of KNOWN_POSES)
      expectedRotation(pose.q, pose.v).forEach((c, i) =>
        expect(c).toBeCloseTo(pose.landsAt[i] as number, 6),
      );
  });

  it('take a non-unit q as the rotation by q/|q|', () => {
    const q: Quat4 = [0, 0, 2 * Math.SQRT1_2, 2 * Math.SQRT1_2];
    expectedRotation(q, [1, 0, 0]).forEach((c, i) =>
      expect(c).toBeCloseTo([0, 1, 0][i] as number, 12),
    );
  });
});

describe('the diagnosis', () => {
  it('passes the right rotation', () => {
    const grade = diagnose(cases, run(expectedRotation));
    expect(grade).toMatchObject({ pass: true, mistake: null, passed: cases.length });
  });

  it('names each typical mistake by its outputs', () => {
    for (const mistake of ['inverse', 'scalar-first', 'no-factor-2', 'ignores-uniform'] as const) {
      const grade = diagnose(cases, run(first(mistake)));
      expect(grade.pass, mistake).toBe(false);
      expect(grade.mistake, mistake).toBe(mistake);
    }
  });

  it('names q p q, the conjugate forgotten, computed with two Hamilton products', () => {
    const qpq = (q: Quat4, v: Vec3): Vec3 => {
      const p = new Float64Array([v[0], v[1], v[2], 0]);
      const out = hamilton(new Float64Array(4), hamilton(new Float64Array(4), q, p), q);
      return [out[0] as number, out[1] as number, out[2] as number];
    };
    const grade = diagnose(cases, run(qpq));
    expect(grade).toMatchObject({ pass: false, mistake: 'no-conjugate' });
    // Its model is those products exactly, unit q or not.
    for (const c of cases)
      first('no-conjugate')(c.q, c.v).forEach((x, i) =>
        expect(x).toBeCloseTo(qpq(c.q, c.v)[i] as number, 12),
      );
  });

  it('says right what q p q does for a unit q: v along the axis times cos θ, the rest kept', () => {
    const n: Vec3 = [2 / 3, -1 / 3, 2 / 3];
    const theta = 2.2; // past 90°: the part along n flips sign (a reflection) and shrinks
    const q = Array.from(quatFromAxisAngle(new Float64Array(4), n, theta)) as Quat4;
    const v: Vec3 = [0.3, 1.1, -0.7];
    const along = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
    const got = first('no-conjugate')(q, v);
    got.forEach((x, i) =>
      expect(x).toBeCloseTo(
        (v[i] as number) - (1 - Math.cos(theta)) * along * (n[i] as number),
        12,
      ),
    );
    const gotAlong = n[0] * got[0] + n[1] * got[1] + n[2] * got[2];
    expect(gotAlong).toBeCloseTo(Math.cos(theta) * along, 12);
    // At 180° it is the mirror in the plane perpendicular to n.
    const half = Array.from(quatFromAxisAngle(new Float64Array(4), n, Math.PI)) as Quat4;
    first('no-conjugate')(half, v).forEach((x, i) =>
      expect(x).toBeCloseTo((v[i] as number) - 2 * along * (n[i] as number), 12),
    );
  });

  it('names a shader right for unit q only as not normalizing, in both forms', () => {
    for (const index of [0, 1]) {
      const grade = diagnose(
        cases,
        run((q, v) => MISTAKES['not-normalized'](q, v)[index] as Vec3),
      );
      expect(grade).toMatchObject({ pass: false, mistake: 'not-normalized' });
      expect(grade.groups.random.passed).toBe(RANDOM_CASES);
      expect(grade.groups.scaled.passed).toBe(0);
    }
  });

  it('reports the worst case and NaN outputs', () => {
    const outputs = run(expectedRotation);
    outputs[17] = [1, 2, 3, 1];
    const grade = diagnose(cases, outputs);
    expect(grade).toMatchObject({ pass: false, mistake: 'unknown', passed: cases.length - 1 });
    expect(grade.worst.got).toEqual([1, 2, 3, 1]);
    expect(grade.worst.q).toEqual(cases[17]?.q);
    outputs[3] = [NaN, 0, 0, 1];
    expect(diagnose(cases, outputs).mistake).toBe('not-finite');
  });
});
