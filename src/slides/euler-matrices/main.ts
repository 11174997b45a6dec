/**
 * "Ângulos de Euler e matrizes": a rotation matrix built from three angles as a product of
 * elementary rotations. The demo writes the product symbolically (in c₁ = cos θ₁, s₁ = sin θ₁ …)
 * for any of the 24 conventions, multiplies it out, and shows its live value beside the airplane it
 * turns. A switch writes the same rotation for row vectors (every factor transposed, in reverse
 * order), which is the form the lecture's slide uses (erratum 3).
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { createGpuMesh } from '../../gl/buffers';
import { createAirplane, createAxes, createAxisLines } from '../../gl/geometry';
import type { mat4 } from 'gl-matrix';
import type { FrameInfo } from '../../gl/frame';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import {
  EULER_SEQUENCES,
  isIntrinsic,
  mat3FromEuler,
  quatFromEuler,
  type EulerSequence,
} from '../../math/euler';
import {
  eulerFactors,
  evaluatePolynomial,
  formatPolynomial,
  symbolicElementary,
  symbolicEuler,
  symbolicTranspose,
  type SymbolicMatrix,
} from '../../math/symbolic';
import { mountDemo } from '../../ui/demo/runtime';
import { h } from '../../ui/shell/dom';
import { formatAngle, formatNumber } from '../../ui/format/format';
import { actionButton, fieldset, heading, paragraph } from '../../ui/shell/localized';
import { axisLabels, clearStage, createStage } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { angle, boolean, choice, defineState } from '../../ui/demo/url-state';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { conventionChoice, toggleFor } from '../../ui/widgets/controls';
import { MatrixGrid } from '../../ui/widgets/matrix-grid';
import { MatrixReadout, QuaternionReadout } from '../../ui/widgets/readouts';

const SUBSCRIPT = ['₁', '₂', '₃'] as const;
const AXIS_NAMES = ['x', 'y', 'z'] as const;
const WORLD_AXIS = 2.2;
const BODY_AXIS = 1.5;

const STATE = defineState({
  seq: choice(EULER_SEQUENCES, 'XYZ'),
  a1: angle({ default: degToRad(30), min: -Math.PI, max: Math.PI }),
  a2: angle({ default: degToRad(40), min: -Math.PI, max: Math.PI }),
  a3: angle({ default: degToRad(-25), min: -Math.PI, max: Math.PI }),
  rows: boolean({ default: false }),
});

/** A symbolic matrix as nine strings, row by row. */
const writeOut = (m: SymbolicMatrix) => m.flatMap((row) => row.map((p) => formatPolynomial(p)));

/** "intrínseca"/"intrinsic" or the extrinsic counterpart, for a sequence. */
const kind = (seq: EulerSequence): Bilingual =>
  isIntrinsic(seq)
    ? { pt: 'intrínseca: eixos do corpo', en: 'intrinsic: body axes' }
    : { pt: 'extrínseca: eixos do mundo', en: 'extrinsic: world axes' };

const COLUMN_LEGEND: Bilingual = {
  pt: 'cₖ = cos θₖ e sₖ = sin θₖ; o fator da direita é o primeiro a agir sobre o vetor.',
  en: 'cₖ = cos θₖ and sₖ = sin θₖ; the rightmost factor is the first to act on the vector.',
};
const ROW_LEGEND: Bilingual = {
  pt: 'cₖ = cos θₖ e sₖ = sin θₖ; com vetores-linha o fator da esquerda é o primeiro a agir.',
  en: 'cₖ = cos θₖ and sₖ = sin θₖ; with row vectors the leftmost factor is the first to act.',
};

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  const angles = () => [values.a1, values.a2, values.a3] as const;
  const orientation = new Float64Array(4);
  const matrix = new Float64Array(9);
  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'O avião girado pela matriz R, com os eixos do mundo em linhas finas e os do corpo em setas.',
        en: 'The airplane turned by the matrix R, with the world’s axes as thin lines and the body’s as arrows.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          airplane: createGpuMesh(gl, createAirplane()),
          worldAxes: createGpuMesh(gl, createAxisLines(WORLD_AXIS)),
          bodyAxes: createGpuMesh(gl, createAxes(BODY_AXIS)),
        }),
        (
          gl,
          { renderer, airplane, worldAxes, bodyAxes },
          _frame: FrameInfo,
          viewProjection: mat4,
        ) => {
          clearStage(gl);
          renderer.begin(viewProjection);
          renderer.draw(airplane, orientation);
          renderer.draw(bodyAxes, orientation);
          renderer.begin(viewProjection, { ambient: 0.6 });
          renderer.draw(worldAxes);
        },
      ),
      { azimuth: degToRad(-50), elevation: degToRad(22), distance: 6.2, target: [0, 0, 0] },
    ),
  );
  // The body's axes are the columns of R: their labels ride on the arrows' tips.
  const bodyLabel = (i: number) => ({
    text: `${AXIS_NAMES[i] as string}′`,
    className: `axis-${AXIS_NAMES[i] as string}`,
    at: () => {
      const reach = BODY_AXIS * 1.14;
      return [0, 1, 2].map((r) => (matrix[3 * i + r] as number) * reach) as [
        number,
        number,
        number,
      ];
    },
  });
  stage?.setLabels([
    ...axisLabels(WORLD_AXIS / 1.12).map((l) => ({ ...l, className: `${l.className} faint` })),
    ...[0, 1, 2].map(bodyLabel),
  ]);

  // ——— Controls ———
  const sequence = demo.control('seq', (seq, input) => conventionChoice(seq, input));
  const sliders = (['a1', 'a2', 'a3'] as const).map((key, i) =>
    angleSliderFor(demo, key, { label: { pt: `θ${SUBSCRIPT[i]}`, en: `θ${SUBSCRIPT[i]}` } }),
  );
  const rows = toggleFor(demo, 'rows', {
    pt: 'Escrever para vetores-linha (a forma da aula)',
    en: 'Write it for row vectors (the lecture’s form)',
  });
  const lectureButton = actionButton(
    { pt: 'Ver a matriz do slide da aula', en: 'Show the lecture’s matrix' },
    () => demo.set({ seq: 'xyz', rows: true }),
  );

  // ——— The product, written out (full width under the demo) ———
  const title = h('p', { className: 'formula-title' });
  const factorGrids = [0, 1, 2].map(() => new MatrixGrid({ className: 'symbolic' }));
  const factorCaptions = [0, 1, 2].map(() => h('figcaption', {}));
  const product = new MatrixGrid({ className: 'symbolic product' });
  const productCaption = h('figcaption', {});
  const numeric = new MatrixGrid({ className: 'numeric' });
  const numericCaption = h('figcaption', {});
  const figure = (grid: MatrixGrid, caption: HTMLElement) =>
    h('figure', { className: 'formula-matrix' }, grid.element, caption);
  const operator = (text: string) => h('span', { className: 'formula-operator' }, text);
  const strip = h(
    'div',
    { className: 'formula-strip' },
    figure(factorGrids[0] as MatrixGrid, factorCaptions[0] as HTMLElement),
    operator('·'),
    figure(factorGrids[1] as MatrixGrid, factorCaptions[1] as HTMLElement),
    operator('·'),
    figure(factorGrids[2] as MatrixGrid, factorCaptions[2] as HTMLElement),
    operator('='),
    figure(product, productCaption),
    operator('='),
    figure(numeric, numericCaption),
  );
  const legendLine = h('p', { className: 'formula-legend' });
  const lectureNote = h('p', { className: 'formula-note' });

  // ——— Readouts ———
  const checks = demo.own(new MatrixReadout(3));
  const quaternion = demo.own(new QuaternionReadout());
  const trig = h('p', { className: 'readout-line trig-values' });
  const convention = h('p', { className: 'readout-line' });

  context.controls.append(
    fieldset(
      { pt: 'Ângulos e convenção', en: 'Angles and convention' },
      sequence.element,
      ...sliders.map((s) => s.element),
    ),
    h('div', { className: 'button-row' }, rows.element, lectureButton),
  );
  context.wide.append(
    h(
      'figure',
      { className: 'formula-panel' },
      heading({ pt: 'O produto, termo a termo', en: 'The product, entry by entry' }),
      title,
      strip,
      legendLine,
      lectureNote,
    ),
  );
  context.readouts.append(
    heading({ pt: 'A matriz R', en: 'The matrix R' }),
    convention,
    checks.element,
    trig,
    heading({ pt: 'O mesmo como quatérnio', en: 'The same as a quaternion' }),
    quaternion.element,
    paragraph(
      {
        pt: 'As colunas de R são os eixos do corpo x′, y′, z′ desenhados no avião.',
        en: 'The columns of R are the body axes x′, y′, z′ drawn on the airplane.',
      },
      'readout-caption',
    ),
  );
  return {
    render() {
      const seq = values.seq;
      const theta = angles();
      mat3FromEuler(matrix, theta, seq);
      quatFromEuler(orientation, theta, seq);
      const factors = eulerFactors(seq);
      const transposed = values.rows;
      // Row vectors: v′ᵀ = vᵀ Rᵀ, and Rᵀ is the product of the transposed factors in reverse order.
      const shown = transposed ? [...factors].reverse() : factors;
      shown.forEach((f, i) => {
        const elementary = symbolicElementary(f.axis, f.angle);
        factorGrids[i]?.set(writeOut(transposed ? symbolicTranspose(elementary) : elementary));
        const name = `R${AXIS_NAMES[f.axis] as string}(θ${SUBSCRIPT[f.angle - 1] as string})`;
        const caption = factorCaptions[i] as HTMLElement;
        caption.replaceChildren(
          h('span', { className: 'matrix-name' }, `${name}${transposed ? 'ᵀ' : ''}`),
        );
        factorGrids[i]?.setLabel(caption.textContent ?? '');
      });
      const symbolic = symbolicEuler(seq);
      const written = transposed ? symbolicTranspose(symbolic) : symbolic;
      product.set(writeOut(written));
      const lhs = transposed ? 'Rᵀ' : 'R';
      productCaption.textContent = lhs;
      product.setLabel(lhs);
      const entries = written.flatMap((row) =>
        row.map((p) => formatNumber(evaluatePolynomial(p, theta), 3)),
      );
      numeric.set(entries);
      numericCaption.textContent = t({ pt: `${lhs}, o valor`, en: `${lhs}, its value` });
      numeric.setLabel(numericCaption.textContent);
      const names = shown
        .map(
          (f) =>
            `R${AXIS_NAMES[f.axis] as string}(θ${SUBSCRIPT[f.angle - 1] as string})${transposed ? 'ᵀ' : ''}`,
        )
        .join(' · ');
      title.textContent = transposed
        ? t(
            {
              pt: 'Para vetores-linha, v′ = v Rᵀ: {lhs} = {names}',
              en: 'For row vectors, v′ = v Rᵀ: {lhs} = {names}',
            },
            { lhs, names },
          )
        : t(
            {
              pt: 'Para vetores-coluna, v′ = R v: {lhs} = {names}',
              en: 'For column vectors, v′ = R v: {lhs} = {names}',
            },
            { lhs, names },
          );
      legendLine.textContent = t(transposed ? ROW_LEGEND : COLUMN_LEGEND);
      lectureNote.textContent =
        transposed && seq === 'xyz'
          ? t({
              pt: 'Esta é a matriz do slide da aula: o produto “Rx · Ry · Rz” com fatores transpostos. Ela é Rᵀ da convenção xyz extrínseca (x primeiro, depois y, depois z, nos eixos do mundo); para vetores-coluna a mesma rotação é R = Rz · Ry · Rx.',
              en: 'This is the matrix on the lecture’s slide: the product “Rx · Ry · Rz” with transposed factors. It is Rᵀ of the extrinsic xyz convention (x first, then y, then z, about the world axes); for column vectors the same rotation is R = Rz · Ry · Rx.',
            })
          : t({
              pt: 'O slide da aula escreve Rx com +s acima da diagonal: é a forma transposta, para vetores-linha (erro 3 da lista de erratas).',
              en: 'The lecture’s slide writes Rx with +s above the diagonal: the transposed form, for row vectors (item 3 of the errata).',
            });

      checks.set(matrix);
      quaternion.set(orientation);
      trig.replaceChildren(
        ...theta.map((a, i) => {
          const k = SUBSCRIPT[i] as string;
          return h(
            'span',
            {},
            `θ${k} = ${formatAngle(a)}: c${k} = ${formatNumber(Math.cos(a), 3)}, s${k} = ${formatNumber(Math.sin(a), 3)}`,
          );
        }),
      );
      convention.textContent = `${seq}: ${t(kind(seq))}`;
      const [a, b, c] = seq.split('');
      sliders.forEach((slider, i) => {
        const letter = [a, b, c][i] as string;
        slider.setLabel(
          {
            pt: `θ${SUBSCRIPT[i] as string}, em torno de ${letter}`,
            en: `θ${SUBSCRIPT[i] as string}, about ${letter}`,
          },
          letter.toLowerCase() as 'x' | 'y' | 'z',
        );
      });
      context.announce(`${convention.textContent}. ${checks.element.textContent ?? ''}`);
    },
  };
});
