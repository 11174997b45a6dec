/**
 * "Quatérnio para eixo-ângulo": the axis and angle back from q, by the lecture's formula
 * θ = 2 acos q0, a = v / sin(θ/2), and by the robust one, θ = 2 atan2(|v|, q0), a = v / |v| (erratum
 * 5). The reader sets the angle down to 10⁻¹² rad, in double or single precision, and sees where
 * acos loses its digits (cos θ/2 is within rounding of 1) and where it gives θ = 0 and so an axis
 * v/0, while v still holds sin(θ/2) ≈ θ/2 and atan2 keeps full precision. A plot shows the relative error of both over twelve decades of θ.
 */
import 'katex/dist/katex.min.css';
import type { mat4 } from 'gl-matrix';
import { createGpuMesh } from '../../gl/buffers';
import type { FrameInfo } from '../../gl/frame';
import { createAirplane, createArrow, createAxisLines } from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { greatCircleRotation } from '../../math/sphere';
import { h } from '../../ui/shell/dom';
import {
  formatAngle,
  formatNumber,
  formatQuaternionPair,
  formatScientific,
  formatTuple,
  radiansToUnits,
} from '../../ui/format/format';
import { fieldset, heading, paragraph } from '../../ui/shell/localized';
import { getUnits } from '../../ui/shell/preferences';
import { axisLabels, clearStage, createStage } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { choice, defineState, direction, number } from '../../ui/demo/url-state';
import { mountDemo } from '../../ui/demo/runtime';
import { AngleSlider } from '../../ui/widgets/angle-slider';
import { choiceFor } from '../../ui/widgets/controls';
import { createPlot, type Plot } from '../../ui/widgets/plot';
import { ProgressSlider } from '../../ui/widgets/progress-slider';
import {
  axisAngleByAcos,
  axisAngleByAtan2,
  quatFromAxisAngleIn,
  relativeError,
  type Recovered,
} from './recover';

const SMALLEST = 1e-12;
const LARGEST = 2 * Math.PI;
const LOG_MIN = Math.log10(SMALLEST);
const LOG_MAX = Math.log10(LARGEST);
/** The angles one button each sets. */
const PRESETS = [1e-2, 1e-4, 1e-8, Math.PI];
const ARROW = 2.1;

const STATE = defineState({
  axis: direction({ default: [0.48, 0.6, 0.64] }),
  theta: number({ default: 1e-4, min: SMALLEST, max: LARGEST }),
  precision: choice(['float64', 'float32'] as const, 'float64'),
});

const METHOD_NAMES = {
  acos: { pt: 'aula: 2 acos q₀', en: 'lecture: 2 acos q₀' },
  atan2: { pt: 'robusta: 2 atan2(|v|, q₀)', en: 'robust: 2 atan2(|v|, q₀)' },
} satisfies Record<string, Bilingual>;

/** "1,00·10⁻⁸" for small (and huge) numbers, plain decimals otherwise. */
function scientific(value: number): string {
  return value >= 1e-3 && value < 1e4 ? formatNumber(value, 4) : formatScientific(value, 2);
}

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  let q = quatFromAxisAngleIn(values.axis, values.theta, values.precision);
  let byAcos: Recovered = axisAngleByAcos(q, values.precision);
  let byAtan2: Recovered = axisAngleByAtan2(q, values.precision);

  const turn = new Float64Array(4);
  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'O avião girado por q; a seta escura é o eixo verdadeiro, a vermelha o eixo recuperado pela fórmula da aula (ausente quando ela divide por zero).',
        en: 'The airplane turned by q; the dark arrow is the true axis, the red one the axis recovered by the lecture’s formula (missing when it divides by zero).',
      },
      withResources(
        (gl) => {
          const shape = { shaftRadius: 0.025, headRadius: 0.08, headLength: 0.25 };
          return {
            renderer: new MeshRenderer(gl),
            airplane: createGpuMesh(gl, createAirplane()),
            worldAxes: createGpuMesh(gl, createAxisLines(2)),
            trueArrow: createGpuMesh(gl, createArrow(ARROW, [0.15, 0.17, 0.2], shape)),
            acosArrow: createGpuMesh(
              gl,
              createArrow(ARROW * 0.85, [0.85, 0.15, 0.15], { ...shape, shaftRadius: 0.04 }),
            ),
          };
        },
        (gl, gpu, _frame: FrameInfo, viewProjection: mat4) => {
          clearStage(gl);
          const { renderer } = gpu;
          renderer.begin(viewProjection);
          renderer.draw(gpu.airplane, q, [0, 0, 0], 0.8);
          renderer.draw(gpu.trueArrow, greatCircleRotation(turn, [0, 0, 1], values.axis));
          if (byAcos.axis)
            renderer.draw(gpu.acosArrow, greatCircleRotation(turn, [0, 0, 1], byAcos.axis));
          renderer.begin(viewProjection, { ambient: 0.6 });
          renderer.draw(gpu.worldAxes);
        },
      ),
      { azimuth: -0.8, elevation: 0.35, distance: 7.2, target: [0, 0, 0.15] },
    ),
  );
  stage?.setLabels(axisLabels(2 / 1.12).map((l) => ({ ...l, className: `${l.className} faint` })));

  // ——— Controls ———
  /** Whether the reader last asked for an angle below the smallest the demo takes (θ = 0). */
  let raised = false;
  /** The angle field gave the last change (its note then stays as the field left it). */
  let fromAngle = false;
  const angleSlider = demo.control(
    'theta',
    (value, input) =>
      new AngleSlider({
        label: { pt: 'Ângulo θ', en: 'Angle θ' },
        minRadians: 0,
        maxRadians: LARGEST,
        valueRadians: value,
        onInput: (v) => {
          raised = v < SMALLEST;
          fromAngle = true;
          input(Math.max(SMALLEST, v));
        },
      }),
  );
  // Under the field: what its one decimal cannot show, or why 0 became 10⁻¹².
  const thetaNote = h('p', { className: 'readout-caption theta-note', role: 'status' });
  const decade = demo.own(
    new ProgressSlider({
      label: { pt: 'Ângulos pequenos: log₁₀ θ', en: 'Small angles: log₁₀ θ' },
      max: LOG_MAX - LOG_MIN,
      step: 0.01,
      value: Math.log10(values.theta) - LOG_MIN,
      describe: (v) => `θ = ${scientific(10 ** (v + LOG_MIN))} rad`,
      onInput: (v) => demo.set({ theta: Math.min(LARGEST, 10 ** (v + LOG_MIN)) }),
    }),
  );
  const precision = choiceFor(
    demo,
    'precision',
    { pt: 'Precisão da aritmética', en: 'Arithmetic precision' },
    [
      {
        value: 'float64',
        label: { pt: 'dupla (float64, JavaScript)', en: 'double (float64, JavaScript)' },
      },
      {
        value: 'float32',
        label: {
          pt: 'simples (float32, como na GPU)',
          en: 'single (float32, as on the GPU)',
        },
      },
    ],
  );
  const presets = h(
    'div',
    { className: 'button-row' },
    ...PRESETS.map((value) => {
      const button = h('button', { type: 'button' });
      demo.listen(button, 'click', () => demo.set({ theta: value }));
      return button;
    }),
  );
  /** The presets' names, in the reader's notation (0,0100 or 0.0100). */
  const namePresets = () =>
    PRESETS.forEach((value, i) => {
      const button = presets.children[i];
      if (button) button.textContent = value === Math.PI ? 'θ = π' : `θ = ${scientific(value)}`;
    });

  // ——— Readouts ———
  const qLine = h('p', { className: 'readout-line recovered-q' });
  const q0Line = h('p', { className: 'readout-line q0-gap' });
  const table = h('table', { className: 'recovery-table' });
  const verdict = h('p', { className: 'readout-line recovery-verdict' });
  const row = (name: Bilingual, recovered: Recovered, className: string) => {
    const thetaText =
      recovered.theta === null ? undefinedText(recovered) : `${scientific(recovered.theta)} rad`;
    const error = recovered.theta === null ? null : relativeError(recovered.theta, values.theta);
    // acos's axis is v / sin(θ/2) with its own θ: when that θ is off, so is the axis's length.
    const length = recovered.axis ? Math.hypot(...recovered.axis) : 1;
    const axisText = recovered.axis
      ? formatTuple(recovered.axis, 4) +
        (Math.abs(length - 1) > 1e-4 ? ` · |a| = ${formatNumber(length, 4)}` : '')
      : undefinedText(recovered);
    const axisError =
      recovered.axis === null
        ? null
        : Math.acos(
            Math.min(
              1,
              Math.abs(
                recovered.axis[0] * values.axis[0] +
                  recovered.axis[1] * values.axis[1] +
                  recovered.axis[2] * values.axis[2],
              ),
            ),
          );
    const bad =
      (error ?? 1) > 1e-3 || axisError === null || axisError > 1e-3 || Math.abs(length - 1) > 1e-3;
    return h(
      'tr',
      { className: `${className}${bad ? ' failing' : ''}` },
      h('th', { scope: 'row' }, t(name)),
      h('td', {}, thetaText),
      h('td', {}, error === null ? '—' : scientific(error)),
      h('td', {}, axisText),
      h('td', {}, axisError === null ? '—' : formatAngle(axisError)),
    );
  };
  const undefinedText = (recovered: Recovered) =>
    t(
      recovered.reason === 'acos-domain'
        ? { pt: 'indefinido (q₀ > 1)', en: 'undefined (q₀ > 1)' }
        : recovered.reason === 'vector-over-zero'
          ? { pt: 'infinito (v/0, com v ≠ 0)', en: 'infinite (v/0, with v ≠ 0)' }
          : { pt: 'indefinido (0/0)', en: 'undefined (0/0)' },
    );

  // ——— The plot: both formulas' error over θ from 10⁻¹² to 2π ———
  let plot: Plot | null = null;
  const plotHost = h('div', { className: 'plot-host' });
  demo.load(
    createPlot({
      title: {
        pt: 'Erro relativo de θ (log₁₀) contra log₁₀ θ, nas duas fórmulas',
        en: 'Relative error of θ (log₁₀) against log₁₀ θ, for both formulas',
      },
      x: { pt: 'log₁₀ de θ (rad)', en: 'log₁₀ of θ (rad)' },
      y: { pt: 'log₁₀ erro relativo', en: 'log₁₀ relative error' },
      series: [
        { label: METHOD_NAMES.acos, color: '#c0392b' },
        { label: METHOD_NAMES.atan2, color: '#1f5fbf' },
      ],
      height: 200,
    }),
    (created) => {
      plot = created;
      plotHost.append(created.element);
      plotErrors();
      return created;
    },
  );
  function plotErrors(): void {
    if (!plot) return;
    const xs: number[] = [];
    const acos: number[] = [];
    const atan: number[] = [];
    // The floor: an exact answer is drawn at 10⁻¹⁷, below double precision's rounding.
    const floor = (error: number) => Math.log10(Math.max(error, 1e-17));
    for (let k = 0; k <= 240; k++) {
      const log = LOG_MIN + ((LOG_MAX - 0.01 - LOG_MIN) * k) / 240;
      const theta = 10 ** log;
      const sample = quatFromAxisAngleIn(values.axis, theta, values.precision);
      const a = axisAngleByAcos(sample, values.precision);
      const b = axisAngleByAtan2(sample, values.precision);
      xs.push(log);
      acos.push(a.theta === null ? 0 : floor(relativeError(a.theta, theta)));
      atan.push(b.theta === null ? 0 : floor(relativeError(b.theta, theta)));
    }
    plot.setData(xs, [acos, atan]);
  }

  context.controls.append(
    fieldset(
      { pt: 'A rotação', en: 'The rotation' },
      angleSlider.element,
      thetaNote,
      decade.element,
      presets,
      precision.element,
    ),
  );
  context.readouts.append(
    heading({ pt: 'De volta ao eixo e ao ângulo', en: 'Back to axis and angle' }),
    paragraph(
      {
        pt: 'No desenho, a seta escura é o eixo verdadeiro; a vermelha, mais grossa, é o eixo que a fórmula da aula recupera (some quando ela divide por zero).',
        en: 'In the picture, the dark arrow is the true axis; the red, thicker one is the axis the lecture’s formula recovers (gone when it divides by zero).',
      },
      'readout-caption',
    ),
    qLine,
    q0Line,
    verdict,
  );
  context.wide.append(
    h(
      'figure',
      { className: 'formula-panel' },
      heading({ pt: 'As duas fórmulas lado a lado', en: 'The two formulas side by side' }),
      h('div', { className: 'table-scroll' }, table),
      paragraph(
        {
          pt: 'O erro do eixo é o ângulo entre o eixo recuperado e o verdadeiro.',
          en: 'The axis error is the angle between the recovered axis and the true one.',
        },
        'readout-caption',
      ),
      plotHost,
    ),
  );
  return {
    render({ cause, changed }) {
      if (cause !== 'state') namePresets();
      q = quatFromAxisAngleIn(values.axis, values.theta, values.precision);
      byAcos = axisAngleByAcos(q, values.precision);
      byAtan2 = axisAngleByAtan2(q, values.precision);
      if (cause === 'state' && !fromAngle) raised = false;
      fromAngle = false;
      decade.set(Math.log10(values.theta) - LOG_MIN);
      const hidden = radiansToUnits(values.theta) < (getUnits() === 'deg' ? 0.05 : 0.0005);
      thetaNote.textContent = raised
        ? t({
            pt: 'θ = 0 não tem eixo: a demonstração usa o menor ângulo que mostra, 10⁻¹² rad.',
            en: 'θ = 0 has no axis: the demo takes the smallest angle it shows, 10⁻¹² rad.',
          })
        : hidden
          ? t(
              {
                pt: 'O campo arredonda para 0: θ = {theta} rad (o controle abaixo dá a escala).',
                en: 'The field rounds it to 0: θ = {theta} rad (the slider below gives the scale).',
              },
              { theta: scientific(values.theta) },
            )
          : '';
      thetaNote.hidden = thetaNote.textContent === '';
      qLine.textContent = t(
        { pt: 'q = {q} (para θ = {theta} rad)', en: 'q = {q} (for θ = {theta} rad)' },
        { q: formatQuaternionPair(q, 6), theta: scientific(values.theta) },
      );
      const gap = 1 - (q[3] as number);
      // acos is ill-conditioned only next to q₀ = ±1 (θ near 0 or 2π): say so only there.
      const toMinusOne = 1 + (q[3] as number);
      q0Line.textContent =
        toMinusOne < 1e-3
          ? t(
              {
                pt: '1 + q₀ = {gap}: é o que separa q₀ de −1 para o acos, e o arredondamento come esses dígitos.',
                en: '1 + q₀ = {gap}: all that keeps q₀ from −1 for acos, and rounding eats those digits.',
              },
              { gap: scientific(Math.abs(toMinusOne)) },
            )
          : t(
              gap < 1e-3
                ? {
                    pt: '1 − q₀ = {gap}: é o que sobra para o acos, e o arredondamento come esses dígitos.',
                    en: '1 − q₀ = {gap}: all that acos has to work with, and rounding eats those digits.',
                  }
                : {
                    pt: '1 − q₀ = {gap}: com q₀ longe de ±1, o acos não perde dígitos.',
                    en: '1 − q₀ = {gap}: with q₀ far from ±1, acos loses no digits.',
                  },
              { gap: scientific(Math.abs(gap)) + (gap < 0 ? ' (q₀ > 1)' : '') },
            );
      table.replaceChildren(
        h(
          'thead',
          {},
          h(
            'tr',
            {},
            ...[
              { pt: 'Fórmula', en: 'Formula' },
              { pt: 'θ recuperado', en: 'θ recovered' },
              { pt: 'erro relativo', en: 'relative error' },
              { pt: 'eixo recuperado', en: 'axis recovered' },
              { pt: 'erro do eixo', en: 'axis error' },
            ].map((label) => h('th', { scope: 'col' }, t(label))),
          ),
        ),
        h(
          'tbody',
          {},
          row(METHOD_NAMES.acos, byAcos, 'by-acos'),
          row(METHOD_NAMES.atan2, byAtan2, 'by-atan2'),
        ),
      );
      const acosError =
        byAcos.theta === null ? Infinity : relativeError(byAcos.theta, values.theta);
      const atanError =
        byAtan2.theta === null ? Infinity : relativeError(byAtan2.theta, values.theta);
      verdict.textContent =
        byAcos.reason === 'vector-over-zero'
          ? t(
              {
                pt: 'A fórmula da aula não dá eixo nenhum aqui: q₀ arredondou para 1, o acos deu θ = 0 e o eixo vira v/0, mas v não é zero: |v| = {v}, quase θ/2. atan2 recupera o ângulo e o eixo.',
                en: 'The lecture’s formula gives no axis at all here: q₀ rounded to 1, acos gave θ = 0 and the axis becomes v/0, yet v is not zero: |v| = {v}, nearly θ/2. atan2 recovers both angle and axis.',
              },
              { v: scientific(Math.hypot(q[0] as number, q[1] as number, q[2] as number)) },
            )
          : byAcos.axis === null
            ? t({
                pt: 'A fórmula da aula não dá eixo nenhum aqui; atan2 recupera o ângulo e o eixo.',
                en: 'The lecture’s formula gives no axis at all here; atan2 recovers both angle and axis.',
              })
            : acosError > 100 * Math.max(atanError, 1e-16)
              ? t(
                  {
                    pt: 'acos perde precisão: erro relativo de {acos}, contra {atan2} com atan2.',
                    en: 'acos is losing precision: a relative error of {acos}, against {atan2} with atan2.',
                  },
                  { acos: scientific(acosError), atan2: scientific(atanError) },
                )
              : t({
                  pt: 'Com este ângulo as duas fórmulas concordam.',
                  en: 'At this angle both formulas agree.',
                });
      if (changed.has('precision')) plotErrors();
      if (cause !== 'preferences') context.announce(verdict.textContent);
    },
  };
});
