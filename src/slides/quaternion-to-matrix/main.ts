/**
 * "Quatérnio para matriz": the rotation matrix of a unit quaternion, written out with
 * its live value, checked against the matrix built another way (the columns are the basis vectors
 * sent through the sandwich q eᵢ q⁻¹). The reader types any q: with |q| ≠ 1 the formula stops
 * giving a rotation (the cube visibly stretches) while the sandwich does not. A switch shows the
 * lecture's transposed form (erratum 3); −q gives the same matrix.
 */
import 'katex/dist/katex.min.css';
import { mat4 } from 'gl-matrix';
import { createGpuMesh } from '../../gl/buffers';
import type { FrameInfo } from '../../gl/frame';
import { createAxes, createAxisLines, createCube } from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { ROTATION_TOLERANCE } from '../../math/matrix';
import { normalizeQuat, quatLength, rotateVec3Sandwich } from '../../math/quat';
import { randomUnitQuat, seededRandom } from '../../math/random';
import { h } from '../../ui/shell/dom';
import { formatNumber, formatSmall } from '../../ui/format/format';
import { actionButton, fieldset, heading, paragraph } from '../../ui/shell/localized';
import { axisLabels, clearStage, createStage } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { boolean, defineState, number } from '../../ui/demo/url-state';
import { mountDemo, type RenderInfo } from '../../ui/demo/runtime';
import { toggleFor } from '../../ui/widgets/controls';
import { MatrixGrid } from '../../ui/widgets/matrix-grid';
import { NumberFields } from '../../ui/widgets/number-fields';
import { MatrixReadout } from '../../ui/widgets/readouts';

const LIMIT = 100;
const component = (value: number) => number({ default: value, min: -LIMIT, max: LIMIT });

/**
 * The default: 100° about (1, 2, 2)/3, written scalar first like the lecture. Not rounded: four
 * decimals would leave |q| a millionth off 1, and the checks would call the default no rotation.
 */
const START = (() => {
  const half = (100 * Math.PI) / 360;
  const s = Math.sin(half) / 3;
  return [Math.cos(half), s, 2 * s, 2 * s];
})();

const STATE = defineState({
  q0: component(START[0] as number),
  q1: component(START[1] as number),
  q2: component(START[2] as number),
  q3: component(START[3] as number),
  lecture: boolean({ default: false }),
});

/** The formula's entries (column-vector form), row by row, in q0…q3. */
const FORMULA = [
  '1 − 2(q₂² + q₃²)',
  '2(q₁q₂ − q₀q₃)',
  '2(q₁q₃ + q₀q₂)',
  '2(q₁q₂ + q₀q₃)',
  '1 − 2(q₁² + q₃²)',
  '2(q₂q₃ − q₀q₁)',
  '2(q₁q₃ − q₀q₂)',
  '2(q₂q₃ + q₀q₁)',
  '1 − 2(q₁² + q₂²)',
] as const;

/** The formula evaluated as written (it assumes |q| = 1), column-major. q is scalar first. */
function formulaMatrix(out: Float64Array, [q0, q1, q2, q3]: readonly number[]): Float64Array {
  const a = q0 ?? 0,
    b = q1 ?? 0,
    c = q2 ?? 0,
    d = q3 ?? 0;
  out.set([
    1 - 2 * (c * c + d * d),
    2 * (b * c + a * d),
    2 * (b * d - a * c),
    2 * (b * c - a * d),
    1 - 2 * (b * b + d * d),
    2 * (c * d + a * b),
    2 * (b * d + a * c),
    2 * (c * d - a * b),
    1 - 2 * (b * b + c * c),
  ]);
  return out;
}

const rowsOf = (m: ArrayLike<number>, transpose: boolean, digits = 3) =>
  [0, 1, 2].flatMap((r) =>
    [0, 1, 2].map((c) => formatNumber((transpose ? m[3 * r + c] : m[3 * c + r]) as number, digits)),
  );

const NOT_UNIT: Bilingual = {
  pt: '|q| = {length} ≠ 1: a fórmula supõe um quatérnio unitário e já não dá uma rotação (o cubo deforma). O sanduíche q v q⁻¹ continua sendo uma rotação.',
  en: '|q| = {length} ≠ 1: the formula assumes a unit quaternion and no longer gives a rotation (the cube deforms). The sandwich q v q⁻¹ is still a rotation.',
};
/** q = (q₀, 0, 0, 0): every term of the formula that holds q₀ also holds a vector component. */
const SCALAR_ONLY: Bilingual = {
  pt: '|q| = {length} ≠ 1: a fórmula supõe um quatérnio unitário. Aqui ela ainda dá a identidade só porque a parte vetorial é nula, e todo termo com q₀ a multiplica; com qualquer parte vetorial o cubo deforma. O sanduíche q v q⁻¹ é sempre uma rotação.',
  en: '|q| = {length} ≠ 1: the formula assumes a unit quaternion. Here it still gives the identity only because the vector part is zero, and every term with q₀ multiplies it; with any vector part the cube deforms. The sandwich q v q⁻¹ is always a rotation.',
};
/** Typed to four decimals, a unit quaternion is only nearly unit. */
const NEARLY_UNIT: Bilingual = {
  pt: 'Quase 1, o que quatro casas decimais permitem: a matriz da fórmula fica a menos de 10⁻³ de uma rotação. “Normalizar q” a torna exata.',
  en: 'Nearly 1, as close as four decimals allow: the formula’s matrix is within 10⁻³ of a rotation. “Normalize q” makes it exact.',
};

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  const scalarFirst = () => [values.q0, values.q1, values.q2, values.q3];
  /** gl-matrix order [x, y, z, w]. */
  const stored = () => [values.q1, values.q2, values.q3, values.q0];
  const formula = new Float64Array(9);
  const sandwich = new Float64Array(9);
  const model = mat4.create();

  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'O cubo transformado pela matriz que a fórmula dá para q, com os eixos do corpo em setas.',
        en: 'The cube transformed by the matrix the formula gives for q, with the body axes as arrows.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          matrixRoute: new MeshRenderer(gl, 'matrix'),
          cube: createGpuMesh(gl, createCube(1)),
          axes: createGpuMesh(gl, createAxes(1.3)),
          worldAxes: createGpuMesh(gl, createAxisLines(2.2)),
        }),
        (gl, gpu, _frame: FrameInfo, viewProjection: mat4) => {
          clearStage(gl);
          for (let c = 0; c < 3; c++)
            for (let r = 0; r < 3; r++) model[4 * c + r] = formula[3 * c + r] as number;
          gpu.matrixRoute.begin(viewProjection);
          gpu.matrixRoute.drawWithMatrix(gpu.cube, model);
          gpu.matrixRoute.drawWithMatrix(gpu.axes, model);
          gpu.renderer.begin(viewProjection, { ambient: 0.6 });
          gpu.renderer.draw(gpu.worldAxes);
        },
      ),
      { azimuth: -0.7, elevation: 0.4, distance: 7, target: [0, 0, 0] },
    ),
  );
  stage?.setLabels(
    axisLabels(2.2 / 1.12).map((l) => ({ ...l, className: `${l.className} faint` })),
  );

  // ——— Controls ———
  /** The last change was typed: the field being typed in keeps its text. */
  let typed = false;
  const fields = new NumberFields(['q0', 'q1', 'q2', 'q3'], 'quaternion-fields', () => {
    const read = fields.read();
    if (!read) return;
    if (read.some((x) => Math.abs(x) > LIMIT)) {
      fields.fail(
        { pt: 'Use valores entre −100 e 100.', en: 'Use values between −100 and 100.' },
        true,
      );
      return;
    }
    if (read.every((x) => x === 0)) {
      fields.fail(
        {
          pt: 'O quatérnio zero não representa rotação nenhuma.',
          en: 'The zero quaternion is no rotation at all.',
        },
        true,
      );
      return;
    }
    fields.fail(null);
    typed = true;
    set(read);
  });
  demo.own(fields);
  const set = (scalarFirstValues: readonly number[]) => {
    const [q0 = 0, q1 = 0, q2 = 0, q3 = 0] = scalarFirstValues.map((x) => x + 0);
    demo.set({ q0, q1, q2, q3 });
  };
  const normalize = actionButton({ pt: 'Normalizar q', en: 'Normalize q' }, () => {
    const unit = normalizeQuat(new Float64Array(4), stored());
    set([unit[3] as number, unit[0] as number, unit[1] as number, unit[2] as number]);
  });
  const negate = actionButton({ pt: 'Trocar q por −q', en: 'Replace q by −q' }, () =>
    set(scalarFirst().map((x) => -x)),
  );
  let seed = Date.now() >>> 0;
  const random = actionButton({ pt: 'Rotação ao acaso', en: 'Random rotation' }, () => {
    seed = (seed + 0x9e3779b9) >>> 0;
    const q = randomUnitQuat(new Float64Array(4), seededRandom(seed));
    set([q[3] as number, q[0] as number, q[1] as number, q[2] as number]);
  });
  const lectureForm = toggleFor(demo, 'lecture', {
    pt: 'Mostrar a forma da aula (transposta)',
    en: 'Show the lecture’s form (transposed)',
  });

  // ——— The formula and the check (full width) ———
  const symbolic = new MatrixGrid({ className: 'symbolic product' });
  const numeric = new MatrixGrid({ className: 'numeric' });
  const viaSandwich = new MatrixGrid({ className: 'numeric' });
  const captions = [h('figcaption', {}), h('figcaption', {}), h('figcaption', {})] as const;
  const figure = (grid: MatrixGrid, caption: HTMLElement) =>
    h('figure', { className: 'formula-matrix' }, grid.element, caption);
  const title = h('p', { className: 'formula-title' });
  const agreement = h('p', { className: 'readout-line formula-agreement' });
  const note = h('p', { className: 'formula-note' });

  // ——— Readouts ———
  const checks = demo.own(new MatrixReadout(3, { rounding: ROTATION_TOLERANCE }));
  const lengthLine = h('p', { className: 'readout-line quaternion-length' });
  const unitWarning = h('p', { className: 'readout-line unit-warning', hidden: true });

  function render(cause: RenderInfo['cause']): void {
    const q = stored();
    fields.write(scalarFirst(), 4, cause === 'start' || (cause === 'state' && !typed));
    typed = false;
    formulaMatrix(formula, scalarFirst());
    for (let i = 0; i < 3; i++) {
      const e = [0, 0, 0];
      e[i] = 1;
      const column = rotateVec3Sandwich(new Float64Array(3), q, e);
      sandwich.set(column, 3 * i);
    }
    const transposed = values.lecture;
    symbolic.set(
      transposed
        ? [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => FORMULA[3 * c + r] as string))
        : FORMULA,
    );
    numeric.set(rowsOf(formula, transposed));
    viaSandwich.set(rowsOf(sandwich, transposed));
    const name = transposed ? 'Rᵀ' : 'R';
    captions[0].textContent = t({ pt: `${name}(q), a fórmula`, en: `${name}(q), the formula` });
    captions[1].textContent = t({ pt: 'o seu valor', en: 'its value' });
    captions[2].textContent = t({
      pt: `${name} pelo sanduíche: colunas q eᵢ q⁻¹`,
      en: `${name} by the sandwich: columns q eᵢ q⁻¹`,
    });
    symbolic.setLabel(captions[0].textContent);
    numeric.setLabel(captions[1].textContent);
    viaSandwich.setLabel(captions[2].textContent);
    title.textContent = transposed
      ? t({
          pt: 'Forma da aula: a transposta, para vetores-linha (v′ = v Rᵀ) ou para girar o referencial',
          en: 'The lecture’s form: the transpose, for row vectors (v′ = v Rᵀ) or for turning the frame',
        })
      : t({
          pt: 'Para vetores-coluna, v′ = R v (a convenção deste site)',
          en: 'For column vectors, v′ = R v (this site’s convention)',
        });
    let gap = 0;
    for (let i = 0; i < 9; i++)
      gap = Math.max(gap, Math.abs((formula[i] as number) - (sandwich[i] as number)));
    const length = quatLength(q);
    const unit = Math.abs(length - 1) < 1e-6;
    // Within what typed, rounded components allow (the paste box's tolerance).
    const nearlyUnit = Math.abs(length - 1) < ROTATION_TOLERANCE;
    const agree = gap <= 1e-9;
    const roundingOnly = !agree && nearlyUnit && gap < ROTATION_TOLERANCE;
    agreement.classList.toggle('bad', !agree && !roundingOnly);
    agreement.textContent = t(
      agree
        ? {
            pt: 'As duas construções concordam: maior diferença entre entradas {gap}.',
            en: 'Both constructions agree: largest difference between entries {gap}.',
          }
        : roundingOnly
          ? {
              pt: 'As duas construções concordam a menos do arredondamento de |q|: maior diferença entre entradas {gap}.',
              en: 'Both constructions agree up to the rounding of |q|: largest difference between entries {gap}.',
            }
          : {
              pt: 'As duas construções discordam: maior diferença entre entradas {gap}.',
              en: 'The two constructions disagree: largest difference between entries {gap}.',
            },
      // A small gap in scientific notation: four decimals would print a real 10⁻⁵ as 0,0000.
      { gap: gap < 1e-12 ? '< 10⁻¹²' : formatSmall(gap) },
    );
    note.textContent = transposed
      ? t({
          pt: 'O slide da aula escreve esta matriz, com 2q₁q₂ + 2q₀q₃ na primeira linha: é Rᵀ (erro 3 da lista de erratas). Para girar vetores-coluna use R.',
          en: 'The lecture’s slide writes this matrix, with 2q₁q₂ + 2q₀q₃ in the first row: it is Rᵀ (item 3 of the errata). To rotate column vectors use R.',
        })
      : t({
          pt: 'q e −q dão a mesma matriz: todos os termos são produtos de duas componentes. Experimente o botão “Trocar q por −q”.',
          en: 'q and −q give the same matrix: every term is a product of two components. Try the “Replace q by −q” button.',
        });

    checks.set(formula);
    lengthLine.textContent = `|q| = ${formatNumber(length, 6)}`;
    lengthLine.classList.toggle('bad', !nearlyUnit);
    unitWarning.hidden = unit;
    unitWarning.classList.toggle('bad', !nearlyUnit);
    const scalarOnly = values.q1 === 0 && values.q2 === 0 && values.q3 === 0;
    unitWarning.textContent = unit
      ? ''
      : nearlyUnit
        ? t(NEARLY_UNIT)
        : t(scalarOnly ? SCALAR_ONLY : NOT_UNIT, { length: formatNumber(length, 4) });
    context.announce(`${lengthLine.textContent}. ${checks.element.textContent ?? ''}`);
  }

  context.controls.append(
    fieldset(
      {
        pt: 'O quatérnio q = q0 + q1 i + q2 j + q3 k',
        en: 'The quaternion q = q0 + q1 i + q2 j + q3 k',
      },
      fields.element,
      h('div', { className: 'button-row' }, normalize, negate, random),
    ),
    h('div', { className: 'button-row' }, lectureForm.element),
  );
  context.readouts.append(
    heading({ pt: 'A matriz da fórmula', en: 'The formula’s matrix' }),
    lengthLine,
    unitWarning,
    checks.element,
    paragraph(
      {
        pt: 'As verificações são da matriz da fórmula; o cubo é desenhado com ela.',
        en: 'The checks are of the formula’s matrix; the cube is drawn with it.',
      },
      'readout-caption',
    ),
  );
  context.wide.append(
    h(
      'figure',
      { className: 'formula-panel' },
      heading({
        pt: 'A fórmula, o valor e a conferência',
        en: 'The formula, its value and a check',
      }),
      title,
      h(
        'div',
        { className: 'formula-strip' },
        figure(symbolic, captions[0]),
        h('span', { className: 'formula-operator' }, '='),
        figure(numeric, captions[1]),
        h('span', { className: 'formula-operator' }, 'vs'),
        figure(viaSandwich, captions[2]),
      ),
      agreement,
      note,
    ),
  );
  return { render: ({ cause }) => render(cause) };
});
