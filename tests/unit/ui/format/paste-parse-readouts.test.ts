/**
 * Everything the site prints about a rotation pastes back into the representations slide's paste
 * box: each readout format, written by the site's own formatting functions in both languages for
 * random rotations, reads back as the same rotation to the printed precision (q ~ −q).
 *
 * The widgets' text is built here as their innerText reads (QuaternionReadout: "q00,9513\nq1…i",
 * one line per entry; MatrixReadout: one entry per line); tests/e2e/paste.spec.ts copies the real
 * elements off real slides.
 */
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import {
  mat3FromQuat,
  normalizeQuat,
  quatFromMat3,
  quatFromRotationVector,
} from '../../../../src/math';
import {
  EULER_SEQUENCES,
  eulerFromQuat,
  quatFromEuler,
  type EulerSequence,
} from '../../../../src/math/euler';
import { reorthonormalize } from '../../../../src/math/matrix';
import { axisAngleFromQuat, quatFromAxisAngle } from '../../../../src/math/quat';
import {
  formatAngle,
  formatNumber,
  formatQuaternionPair as formatAngleBrackets,
  formatScientific,
  formatTuple,
} from '../../../../src/ui/format/format';
import { parseRotationText, type PasteResult } from '../../../../src/ui/format/paste-parse';
import {
  setLanguage,
  setUnits,
  type AngleUnits,
  type Language,
} from '../../../../src/ui/shell/preferences';
import { formatQuaternion, formatVector } from '../../../../src/ui/format/quaternion-text';
import { compactAngle, quaternionText } from '../../../../src/ui/widgets/sequence-readout';

const RUNS = { numRuns: 150 };
const LANGUAGES: Language[] = ['pt', 'en'];
const separator = (language: Language) => (language === 'pt' ? '; ' : ', ');

afterAll(() => {
  setLanguage('pt');
  setUnits('deg');
});

const component = fc.double({ min: -1, max: 1, noNaN: true });
/** A random unit quaternion [x, y, z, w]. */
const rotations = fc
  .tuple(component, component, component, component)
  .filter((q) => Math.hypot(...q) > 1e-2)
  .map((q) => Array.from(normalizeQuat(new Float64Array(4), q)));

/**
 * The rotation the representations slide makes of a paste, as [x, y, z, w] (its code, in short):
 * an unlabelled quaternion in its default order (scalar first, as the site prints them), a matrix
 * by its nearest rotation, three numbers as Euler angles in the text's units and convention.
 */
function pastedRotation(result: PasteResult, seq: EulerSequence, units: AngleUnits): number[] {
  const out = new Float64Array(4);
  switch (result.kind) {
    case 'quaternion': {
      const [a, b, c, d] = result.values;
      const q = result.order === 'xyzw' ? [a, b, c, d] : [b, c, d, a];
      return Array.from(normalizeQuat(out, q));
    }
    case 'matrix3':
    case 'matrix4': {
      const info = result.kind === 'matrix3' ? result : result.rotation;
      const m = reorthonormalize(new Float64Array(9), Float64Array.from(info.columnMajor));
      return Array.from(quatFromMat3(out, m));
    }
    case 'euler-or-rotation-vector': {
      if (result.rotationVector) return Array.from(quatFromRotationVector(out, result.values));
      const toRadians = (result.units ?? units) === 'deg' ? Math.PI / 180 : 1;
      return Array.from(
        quatFromEuler(
          out,
          result.values.map((v) => v * toRadians),
          result.sequence ?? seq,
        ),
      );
    }
    case 'axis-angle': {
      const toRadians = result.units === 'deg' ? Math.PI / 180 : 1;
      return Array.from(quatFromAxisAngle(out, result.axis, result.angle * toRadians));
    }
    case 'error':
      throw new Error(`refused: ${result.message.en}`);
  }
}

/** `text` pastes back as `q` to within `tolerance` per component, either sign. */
function expectPastesBack(
  text: string,
  q: readonly number[],
  tolerance: number,
  { seq = 'ZYX' as EulerSequence, units = 'deg' as AngleUnits } = {},
): void {
  const result = parseRotationText(text);
  expect(result.kind, `${JSON.stringify(text)} → ${JSON.stringify(result)}`).not.toBe('error');
  const read = pastedRotation(result, seq, units);
  const dot = read.reduce((sum, c, i) => sum + c * (q[i] as number), 0);
  const aligned = read.map((c) => (dot < 0 ? -c : c));
  const worst = Math.max(...aligned.map((c, i) => Math.abs(c - (q[i] as number))));
  expect(
    worst,
    `${JSON.stringify(text)} read as ${aligned.join(', ')}, not ${q.join(', ')}`,
  ).toBeLessThan(tolerance);
}

/** Each component printed with `digits` decimals is off by half a unit in the last place. */
const quaternionTolerance = (digits: number) => 2 * 10 ** -digits;
/** A matrix's rounding moves its nearest rotation by about as much. */
const matrixTolerance = (digits: number) => 3 * 10 ** -digits;

describe.each(LANGUAGES)('in %s', (language) => {
  const inLanguage = () => setLanguage(language);
  const property = (check: (q: number[]) => void) => {
    inLanguage();
    fc.assert(fc.property(rotations, check), RUNS);
  };

  it('the quaternion readout, as its innerText reads: "q00,9513\\nq1−0,0449i…"', () => {
    property((q) => {
      const [x, y, z, w] = q as [number, number, number, number];
      const units = ['', 'i', 'j', 'k'];
      for (const name of ['q', 'p']) {
        const text = [w, x, y, z]
          .map((c, i) => `${name}${i}${formatNumber(c, 4)}${units[i] ?? ''}`)
          .join('\n');
        expectPastesBack(text, q, quaternionTolerance(4));
      }
    });
  });

  it('the quaternion readout\'s summary, "q = 0,951; −0,045; 0,168; 0,255"', () => {
    property((q) => {
      const [x, y, z, w] = q as [number, number, number, number];
      const text = `q = ${[w, x, y, z].map((c) => formatNumber(c, 3)).join('; ')}`;
      expectPastesBack(text, q, quaternionTolerance(3));
    });
  });

  it('q0 + q1 i + q2 j + q3 k, with or without a name (quaternion-text, sequence readouts)', () => {
    property((q) => {
      for (const digits of [3, 4]) {
        expectPastesBack(formatQuaternion(q, digits, language), q, quaternionTolerance(digits));
        expectPastesBack(
          `pq = ${formatQuaternion(q, digits, language)}`,
          q,
          quaternionTolerance(digits),
        );
      }
      expectPastesBack(`qA = ${quaternionText(q)}`, q, quaternionTolerance(3));
      // quaternion-rotation's composite lines: the quaternion, then its angle and axis.
      const axis = new Float64Array(3);
      const angle = axisAngleFromQuat(axis, q);
      const about = language === 'pt' ? 'em torno de' : 'about';
      const composite = `${quaternionText(q, 4)}: ${formatAngle(angle)} ${about} ${formatVector(axis, 3, language)}`;
      expectPastesBack(composite, q, quaternionTolerance(4));
    });
  });

  it('⟨q0; (q1; q2; q3)⟩, alone, named, or with a remark after it', () => {
    property((q) => {
      for (const digits of [3, 4, 6]) {
        const text = formatAngleBrackets(q, digits, language);
        const tolerance = quaternionTolerance(digits);
        expectPastesBack(text, q, tolerance);
        expectPastesBack(`q(s) = ${text}`, q, tolerance);
        expectPastesBack(`slerp(p, q, ${formatNumber(0.5, 3)}) = ${text}`, q, tolerance);
        const theta = `θ = ${formatScientific(1e-4, 2)} rad`;
        expectPastesBack(
          `q = ${text} (${language === 'pt' ? 'para' : 'for'} ${theta})`,
          q,
          tolerance,
        );
      }
    });
  });

  it('(q0; q1; q2; q3) as a tuple, "q = (0,694; −0,329; 0,537; −0,350)"', () => {
    property((q) => {
      const [x, y, z, w] = q as [number, number, number, number];
      expectPastesBack(`q = ${formatTuple([w, x, y, z], 3, language)}`, q, quaternionTolerance(3));
      // euler-interpolation writes "; " in both languages.
      const both = `q = (${[w, x, y, z].map((c) => formatNumber(c, 3)).join('; ')})`;
      expectPastesBack(both, q, quaternionTolerance(3));
    });
  });

  it('the exercise\'s uniform, "u_rotation = vec4(x; y; z; w)", scalar last', () => {
    property((q) => {
      const parts = q.map((c) => formatNumber(c, 4));
      expectPastesBack(
        `u_rotation = vec4(${parts.join(separator(language))})`,
        q,
        quaternionTolerance(4),
      );
    });
  });

  it('a matrix readout: one entry per line, or rows', () => {
    property((q) => {
      const m = mat3FromQuat(new Float64Array(9), q);
      for (const digits of [3, 4]) {
        const rows = [0, 1, 2].map((r) =>
          [0, 1, 2].map((c) => formatNumber(m[3 * c + r] as number, digits)),
        );
        const tolerance = matrixTolerance(digits);
        expectPastesBack(rows.flat().join('\n'), q, tolerance);
        expectPastesBack(rows.map((row) => row.join(' ')).join('\n'), q, tolerance);
        expectPastesBack(rows.map((row) => row.join('\t')).join('\n'), q, tolerance);
      }
    });
  });

  it('Euler angles: "ZYX(90°; −30°; 45°)", "XYZ = 89,8°; 42,6°; 34,4°", "α = 30,0°, β = …"', () => {
    for (const units of ['deg', 'rad'] as const) {
      setUnits(units);
      property((q) => {
        // One of the 24 conventions, picked by the rotation itself so every run differs.
        const seq = EULER_SEQUENCES[Math.floor(Math.abs(q[0] as number) * 23.99)] as EulerSequence;
        const angles = Array.from(eulerFromQuat(new Float64Array(3), q, seq));
        // 1 decimal in degrees, 3 in radians: each angle off by up to 0.05° or 0.0005 rad.
        const tolerance = units === 'deg' ? 2e-3 : 1e-3;
        const compact = angles.map((a) => compactAngle(a)).join('; ');
        const frame = seq === seq.toUpperCase() ? 'intrínseca' : 'extrínseca';
        const line =
          language === 'pt'
            ? `Ângulos de Euler: convenção ${frame} ${seq}(${compact})`
            : `Euler angles: ${frame === 'intrínseca' ? 'intrinsic' : 'extrinsic'} convention ${seq}(${compact})`;
        // The paste box's own convention differs from the text's, which must win.
        const other = seq === 'XYZ' ? 'ZYX' : 'XYZ';
        expectPastesBack(line, q, tolerance, { seq: other, units });
        const list = angles.map((a) => formatAngle(a)).join(separator(language));
        expectPastesBack(`${seq} = ${list}`, q, tolerance, { seq: other, units });
        const greek = `α = ${formatAngle(angles[0] as number)}, β = ${formatAngle(angles[1] as number)}, γ = ${formatAngle(angles[2] as number)}`;
        expectPastesBack(greek, q, tolerance, { seq, units });
        // Written in degrees, read in degrees even where the page is in radians, and back.
        expectPastesBack(greek, q, tolerance, { seq, units: units === 'deg' ? 'rad' : 'deg' });
      });
    }
    setUnits('deg');
  });

  it('an angle and an axis, "Ângulo aplicado: 120,0°, eixo a = (0,300; 0,400; 0,866)"', () => {
    property((q) => {
      const axis = new Float64Array(3);
      const angle = axisAngleFromQuat(axis, q);
      for (const units of ['deg', 'rad'] as const) {
        const shown = `${formatAngle(angle, units)}, ${language === 'pt' ? 'eixo' : 'axis'} a = ${formatVector(axis, 3, language)}`;
        // 0.05° (0.0005 rad) in the angle, 0.0005 in each axis component.
        expectPastesBack(
          `${language === 'pt' ? 'Ângulo aplicado' : 'Angle applied'}: ${shown}`,
          q,
          2e-3,
        );
      }
    });
  });

  it('the rotation vector, "Vetor de rotação θ a = (0,3783; 0,7059; 0,3783) rad"', () => {
    property((q) => {
      const axis = new Float64Array(3);
      const theta = axisAngleFromQuat(axis, q);
      const v = Array.from(axis, (a) => a * theta);
      const name = language === 'pt' ? 'Vetor de rotação' : 'Rotation vector';
      expectPastesBack(
        `${name} θ a = ${formatVector(v, 4, language)} rad`,
        q,
        quaternionTolerance(4),
      );
      expectPastesBack(`θ a = ${formatTuple(v, 4, language)} rad`, q, quaternionTolerance(4));
    });
  });
});

describe('the characters the site prints', () => {
  it('reads thin and no-break spaces, the true minus and scientific notation', () => {
    for (const space of ['\u2009', '\u202f', '\u00a0']) {
      const q = parseRotationText(['0,5', '−0,5', '0,5', '−0,5'].join(space));
      expect(q).toMatchObject({ values: [0.5, -0.5, 0.5, -0.5] });
    }
    expect(parseRotationText('⟨1; (3,5·10⁻⁴; 0; 10⁻¹²)⟩')).toMatchObject({
      kind: 'quaternion',
      values: [1, 3.5e-4, 0, 1e-12],
      order: 'wxyz',
    });
    expect(parseRotationText('1.00·10⁻⁴ 2.5×10⁺³ −10²')).toMatchObject({
      values: [1e-4, 2500, -100],
    });
  });

  it('refuses a quaternion written with i, j, k that lacks one of them', () => {
    const r = parseRotationText('0,5 + 0,5i + 0,5i − 0,5k');
    expect(r.kind).toBe('error');
    expect(r.kind === 'error' && r.message.en).toContain('one each with i, j and k');
    expect(parseRotationText('1 + 2i +').kind).toBe('error');
  });
});
