/**
 * Readouts for sequences of elementary rotations: the product written out (R with the axis as a
 * subscript, the factor being applied marked), its matrix and quaternion; and the comparison of two
 * orientations, ‖A − B‖ with its verdict.
 */
import type { ReadonlyMat3, ReadonlyQuat } from 'gl-matrix';
import { dot4 } from '../../math/quat';
import {
  frobeniusDistance,
  mat3FromSequence,
  quatFromSequence,
  sameOrientation,
  sequenceConvention,
  type AxisFrame,
} from '../../math/sequence';
import { rotationAngleBetween } from '../../math/sphere';
import { h } from '../shell/dom';
import { formatAngle, formatNumber, radiansToUnits } from '../format/format';
import { getUnits, onPreferencesChange } from '../shell/preferences';
import type { Sequence } from '../demo/sequence-state';
import { t, type Bilingual } from '../shell/strings';
import { MatrixReadout } from './readouts';

/** An angle as short as it can be: "90°" for whole degrees, else one decimal; "1,571 rad". */
export function compactAngle(radians: number): string {
  if (getUnits() === 'rad') return formatAngle(radians);
  const degrees = radiansToUnits(radians, 'deg');
  const whole = Math.abs(degrees - Math.round(degrees)) < 1e-6;
  return `${formatNumber(degrees, whole ? 0 : 1)}°`;
}

/** "Rx(90°)" as plain text (for labels over the 3D view). */
export function factorText(axis: number, radians: number): string {
  return `R${'xyz'[axis]}(${compactAngle(radians)})`;
}

/**
 * The factors in the order they are written in the product: the world reading writes the last
 * turn leftmost (R = Rₙ ⋯ R₁), the body reading the first (R = R₁ ⋯ Rₙ). Returns the written
 * position of each turn.
 */
export function writtenOrder(count: number, frame: AxisFrame): number[] {
  const order = Array.from({ length: count }, (_, i) => i);
  return frame === 'world' ? order.reverse() : order;
}

/** The product as plain text: "Rx(90°) Ry(90°)", "I" with no turns. */
export function sequenceProductText(steps: Sequence, frame: AxisFrame): string {
  if (steps.length === 0) return 'I';
  return writtenOrder(steps.length, frame)
    .map((i) => {
      const s = steps[i];
      return s ? factorText(s.axis, s.angleInRadians) : '';
    })
    .join(' ');
}

/**
 * The product as HTML: R<sub>x</sub>(90°) · R<sub>y</sub>(90°). With a `progress` strictly between
 * the ends (see `quatFromSequence`), the factor being applied is marked current and those already
 * applied done.
 */
export function productNodes(steps: Sequence, frame: AxisFrame, progress?: number): Node[] {
  if (steps.length === 0) return [h('span', { className: 'factor' }, 'I')];
  const nodes: Node[] = [];
  writtenOrder(steps.length, frame).forEach((i, k) => {
    const s = steps[i];
    if (!s) return;
    if (k > 0) nodes.push(document.createTextNode(' · '));
    let state = '';
    // Marked only while the sequence is under way (at either end every factor reads alike).
    if (progress !== undefined && progress > 1e-9 && progress < steps.length - 1e-9) {
      if (progress >= i + 1 - 1e-9) state = ' done';
      else if (progress > i + 1e-9) state = ' current';
    }
    nodes.push(
      h(
        'span',
        { className: `factor${state}` },
        'R',
        h('sub', {}, 'xyz'[s.axis] as string),
        `(${compactAngle(s.angleInRadians)})`,
      ),
    );
  });
  return nodes;
}

/** A readout's name: plain, or bilingual; "R_body" is written R with "body" as a subscript. */
export type ReadoutName = string | Bilingual;

function nameNodes(name: ReadoutName): (Node | string)[] {
  const text = typeof name === 'string' ? name : t(name);
  const [base = '', sub] = text.split('_');
  return sub === undefined ? [base] : [base, h('sub', {}, sub)];
}

/** The quaternion of a named readout: q_A, or q_R,body for R_body. */
function quatNameNodes(name: ReadoutName): (Node | string)[] {
  const text = typeof name === 'string' ? name : t(name);
  return ['q', h('sub', {}, text.replace('_', ','))];
}

/** q = q0 + q1 i + q2 j + q3 k as text, scalar first (the lecture's order). */
export function quaternionText(q: ReadonlyQuat, digits = 3): string {
  const terms: [number, string][] = [
    [q[3], ''],
    [q[0], 'i'],
    [q[1], 'j'],
    [q[2], 'k'],
  ];
  return terms
    .map(([value, unit], i) => {
      const text = formatNumber(Math.abs(value), digits);
      const negative = formatNumber(value, digits).startsWith('−');
      const sign = i === 0 ? (negative ? '−' : '') : negative ? ' − ' : ' + ';
      return `${sign}${text}${unit}`;
    })
    .join('');
}

export interface SequenceReadoutOptions {
  /** The name in front of the product, e.g. "A". */
  readonly name: ReadoutName;
  readonly frame: AxisFrame;
  readonly quaternion?: boolean;
  /** Name the Euler convention when the sequence is one. */
  readonly convention?: boolean;
}

/** A sequence's product, its matrix, and (optionally) its quaternion and Euler convention. */
export class SequenceReadout {
  readonly element: HTMLElement;
  readonly matrix = new Float64Array(9);
  readonly quat = new Float64Array(4);
  private readonly formula: HTMLElement;
  private readonly matrixReadout = new MatrixReadout(3, { showChecks: false });
  private readonly quatLine: HTMLElement;
  private readonly conventionLine: HTMLElement;
  private steps: Sequence = [];
  private frame: AxisFrame;
  private progress: number | undefined;
  private readonly unsubscribe: () => void;

  constructor(private readonly options: SequenceReadoutOptions) {
    this.frame = options.frame;
    this.formula = h('p', { className: 'readout-line formula-line' });
    this.quatLine = h('p', { className: 'readout-line quaternion-line' });
    this.conventionLine = h('p', { className: 'readout-line convention-line' });
    this.element = h(
      'div',
      { className: 'sequence-readout' },
      this.formula,
      this.matrixReadout.element,
      options.quaternion ? this.quatLine : null,
      options.convention ? this.conventionLine : null,
    );
    this.unsubscribe = onPreferencesChange(() => this.render());
  }

  /** Shows a sequence read one way; `progress` marks the factor being applied. */
  set(steps: Sequence, frame: AxisFrame = this.frame, progress?: number): void {
    this.steps = steps;
    this.frame = frame;
    this.progress = progress;
    mat3FromSequence(this.matrix, steps, frame);
    quatFromSequence(this.quat, steps, frame);
    this.render();
  }

  dispose(): void {
    this.unsubscribe();
    this.matrixReadout.dispose();
  }

  private render(): void {
    this.formula.replaceChildren(
      h('span', { className: 'readout-name' }, ...nameNodes(this.options.name)),
      ' = ',
      ...productNodes(this.steps, this.frame, this.progress),
    );
    this.matrixReadout.set(this.matrix);
    this.quatLine.replaceChildren(
      ...quatNameNodes(this.options.name),
      ` = ${quaternionText(this.quat)}`,
    );
    const convention = sequenceConvention(this.steps, this.frame);
    this.conventionLine.hidden = !convention;
    if (convention) {
      const angles = this.steps.map((s) => compactAngle(s.angleInRadians)).join('; ');
      this.conventionLine.textContent = t(
        this.frame === 'body'
          ? {
              pt: 'Ângulos de Euler: convenção intrínseca {name}({angles})',
              en: 'Euler angles: intrinsic convention {name}({angles})',
            }
          : {
              pt: 'Ângulos de Euler: convenção extrínseca {name}({angles})',
              en: 'Euler angles: extrinsic convention {name}({angles})',
            },
        { name: convention, angles },
      );
    }
  }
}

/** Below this ‖A − B‖ two matrices count as the same orientation (rounding is about 1e-15). */
export const SAME_TOLERANCE = 1e-9;

export interface ComparisonTexts {
  readonly same: Bilingual;
  readonly different: Bilingual;
}

/** ‖A − B‖, the angle between the two orientations, and a verdict. */
export class ComparisonReadout {
  readonly element: HTMLElement;
  private readonly distance: HTMLElement;
  private readonly angle: HTMLElement;
  private readonly verdict: HTMLElement;
  private readonly signs: HTMLElement;
  private a: ReadonlyMat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  private b: ReadonlyMat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  private qa: ReadonlyQuat = [0, 0, 0, 1];
  private qb: ReadonlyQuat = [0, 0, 0, 1];
  private reason: Bilingual | null = null;
  private readonly unsubscribe: () => void;

  constructor(
    private readonly names: readonly [ReadoutName, ReadoutName],
    private readonly texts: ComparisonTexts,
  ) {
    this.distance = h('p', { className: 'readout-line distance-line' });
    this.angle = h('p', { className: 'readout-line angle-line' });
    this.verdict = h('p', { className: 'readout-line verdict-line' });
    this.signs = h('p', { className: 'readout-line sign-line' });
    this.element = h(
      'div',
      { className: 'comparison-readout' },
      this.distance,
      this.angle,
      this.verdict,
      this.signs,
    );
    this.unsubscribe = onPreferencesChange(() => this.render());
  }

  /** The verdict as a sentence, for the demo's spoken summary. */
  summary(): string {
    return this.verdict.textContent ?? '';
  }

  /** Compares two orientations; `reason` (optional) explains the verdict. */
  set(
    a: ReadonlyMat3,
    b: ReadonlyMat3,
    qa: ReadonlyQuat,
    qb: ReadonlyQuat,
    reason: Bilingual | null = null,
  ): void {
    this.a = a;
    this.b = b;
    this.qa = qa;
    this.qb = qb;
    this.reason = reason;
    this.render();
  }

  dispose(): void {
    this.unsubscribe();
  }

  private render(): void {
    const [a, b] = this.names;
    const distance = frobeniusDistance(this.a, this.b);
    const same = sameOrientation(this.a, this.b, SAME_TOLERANCE);
    this.distance.replaceChildren(
      '‖',
      ...nameNodes(a),
      ' − ',
      ...nameNodes(b),
      `‖ = ${same ? '0 (< 10⁻⁹)' : formatNumber(distance, 4)}`,
    );
    const phi = rotationAngleBetween(this.qa, this.qb);
    this.angle.textContent = same
      ? t({
          pt: 'As duas orientações coincidem: nenhuma rotação leva uma à outra.',
          en: 'The two orientations coincide: no rotation takes one to the other.',
        })
      : t(
          {
            pt: 'Uma rotação de {phi} leva uma à outra, e a distância é 2√2 · sin({half}) = {value}.',
            en: 'A rotation of {phi} takes one to the other, and the distance is 2√2 · sin({half}) = {value}.',
          },
          {
            phi: compactAngle(phi),
            half: compactAngle(phi / 2),
            value: formatNumber(2 * Math.SQRT2 * Math.sin(phi / 2), 4),
          },
        );
    const verdict = t(same ? this.texts.same : this.texts.different);
    this.verdict.textContent = `${same ? '✓' : '✗'} ${verdict}${this.reason ? ` ${t(this.reason)}` : ''}`;
    this.verdict.classList.toggle('same', same);
    this.verdict.classList.toggle('different', !same);
    const opposite = same && dot4(this.qa, this.qb) < 0;
    this.signs.hidden = !opposite;
    const q = (name: ReadoutName) => h('span', {}, ...quatNameNodes(name));
    this.signs.replaceChildren(
      ...(opposite
        ? [
            t({ pt: 'Repare: ', en: 'Note: ' }),
            q(a),
            ' = −',
            q(b),
            t({
              pt: '. Os quatérnios têm sinais opostos, mas giram tudo do mesmo jeito.',
              en: '. The quaternions have opposite signs, yet turn everything the same way.',
            }),
          ]
        : []),
    );
  }
}
