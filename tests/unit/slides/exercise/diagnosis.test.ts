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
