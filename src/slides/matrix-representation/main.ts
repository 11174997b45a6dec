/**
 * "Representação matricial": why matrices, which the GPU applies so well, are not how
 * orientations are kept or interpolated. The 3D view: the entry-wise lerp (1 − t)A + tB of two
 * rotation matrices, drawn through the matrix route so the airplane visibly shrinks, beside slerp
 * of the same two rotations. Below: drift, a small rotation composed N times in float32 with and
 * without re-orthonormalization every k steps, its error plotted.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { mat4, type quat } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import { AXIS_COLORS, createAirplane, createArrow, type Vec3 } from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { determinant } from '../../math/matrix';
import { greatCircleRotation, rotationAngleBetween } from '../../math/sphere';
import { mat3FromQuat } from '../../math/quat';
import { quatFromEuler } from '../../math/euler';
import { slerp } from '../../math/interpolate';
import { h, uid } from '../../ui/shell/dom';
import { formatAngle, formatCount, formatNumber, formatScientific } from '../../ui/format/format';
import { actionButton, fieldset, heading, paragraph } from '../../ui/shell/localized';
import { getLanguage } from '../../ui/shell/preferences';
import { mountDemo } from '../../ui/demo/runtime';
import { clearStage, createStage, type StageLabel } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { angle, choice, defineState, number } from '../../ui/demo/url-state';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { choiceFor } from '../../ui/widgets/controls';
import {
  orientationPairFields,
  orientationPairFor,
  type PairPreset,
  yprDegrees,
} from '../../ui/widgets/orientation-sliders';
import { parameterPlayerFor } from '../../ui/widgets/parameter-player';
import { plotFor } from '../../ui/widgets/plot';
import { MatrixReadout } from '../../ui/widgets/readouts';
import { DriftRun, type DriftErrors } from './drift';

/* ------------------------------------------------------------------------------------------ */
/* State                                                                                        */

const STEPS = ['1000', '10000', '100000', '1000000'] as const;
const EVERY = ['1', '10', '100', '1000', '10000'] as const;
const METRICS = ['orthogonality', 'determinant', 'angle'] as const;
type Metric = (typeof METRICS)[number];

const PAIRS: readonly PairPreset[] = [
  {
    label: { pt: 'Quase meia volta', en: 'Almost half a turn' },
    a: yprDegrees(-60, 10, 0),
    b: yprDegrees(90, -20, 50),
  },
  {
    label: { pt: 'Um quarto de volta', en: 'A quarter turn' },
    a: yprDegrees(0, 0, 0),
    b: yprDegrees(90, 0, 0),
  },
  {
    label: { pt: 'Perto', en: 'Close' },
    a: yprDegrees(0, 0, 0),
    b: yprDegrees(20, 10, 15),
  },
];
const START = PAIRS[0] as PairPreset;

const STATE = defineState({
  ...orientationPairFields(START.a, START.b),
  t: number({ min: 0, max: 1, default: 0.5, step: 0.001 }),
  step: angle({ default: degToRad(1), min: degToRad(0.5), max: degToRad(45) }),
  steps: choice(STEPS, '100000'),
  every: choice(EVERY, '100'),
  metric: choice(METRICS, 'orthogonality'),
});

/** The drift's fixed axis: not a coordinate axis, so every entry of S is a rounded number. */
const DRIFT_AXIS: Vec3 = [1, 2, 3];
/** Points per curve. */
const SAMPLES = 400;
/** How long one slice of the drift may run before the page gets the main thread back. */
const SLICE_MS = 8;

/** Where the two airplanes stand: to the left and right of the starting camera's view. */
const CAMERA_AZIMUTH = degToRad(-62);
const RIGHT: Vec3 = [-Math.sin(CAMERA_AZIMUTH), Math.cos(CAMERA_AZIMUTH), 0];
const SPACING = 1.3;
const LERP_AT: Vec3 = [-SPACING * RIGHT[0], -SPACING * RIGHT[1], 0];
const SLERP_AT: Vec3 = [SPACING * RIGHT[0], SPACING * RIGHT[1], 0];
const PLANE_SCALE = 0.95;
const ARROW = 1.6;

const column = (m: ArrayLike<number>, c: number): Vec3 => [
  m[3 * c] as number,
  m[3 * c + 1] as number,
  m[3 * c + 2] as number,
];

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  // (b) The lerp of two matrices against slerp.
  const qa: quat = new Float64Array(4);
  const qb: quat = new Float64Array(4);
  const ma = new Float64Array(9);
  const mb = new Float64Array(9);
  /** (1 − t)A + tB, entry by entry: not a rotation. */
  const lerped = new Float64Array(9);
  const slerped: quat = new Float64Array(4);
  const slerpMatrix = new Float64Array(9);

  function interpolate(): void {
    quatFromEuler(qa, [values.ayaw, values.apitch, values.aroll], 'ZYX');
    quatFromEuler(qb, [values.byaw, values.bpitch, values.broll], 'ZYX');
    mat3FromQuat(ma, qa);
    mat3FromQuat(mb, qb);
    for (let i = 0; i < 9; i++)
      lerped[i] = (1 - values.t) * (ma[i] as number) + values.t * (mb[i] as number);
    slerp(slerped, qa, qb, values.t);
    mat3FromQuat(slerpMatrix, slerped);
  }

  const model = mat4.create();
  const arrowTurn: quat = new Float64Array(4);
  const drawColumns = (
    route: MeshRenderer,
    arrows: readonly GpuMesh[],
    m: Float64Array,
    at: Vec3,
  ) => {
    arrows.forEach((arrow, i) => {
      const c = column(m, i);
      const length = Math.hypot(...c);
      if (length < 1e-6) return;
      route.draw(arrow, greatCircleRotation(arrowTurn, [0, 0, 1], c), at, ARROW * length);
    });
  };
  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'Dois aviões: à esquerda, transformado pela média entrada a entrada das matrizes de A e B, que o encolhe; à direita, pelo slerp de A e B, que o mantém rígido. As setas são as colunas de cada matriz.',
        en: 'Two airplanes: on the left, transformed by the entry-wise average of the matrices of A and B, which shrinks it; on the right, by the slerp of A and B, which keeps it rigid. The arrows are the columns of each matrix.',
      },
      withResources(
        (gl) => ({
          quatRoute: new MeshRenderer(gl, 'quaternion'),
          matrixRoute: new MeshRenderer(gl, 'matrix'),
          plane: createGpuMesh(gl, createAirplane()),
          arrows: AXIS_COLORS.map((color) =>
            createGpuMesh(
              gl,
              createArrow(1, color, { shaftRadius: 0.025, headRadius: 0.07, headLength: 0.18 }),
            ),
          ),
        }),
        (gl, { quatRoute, matrixRoute, plane, arrows }, _frame, viewProjection) => {
          clearStage(gl);
          // The lerped matrix as it is (scaled, translated): the matrix route takes any matrix.
          mat4.identity(model);
          for (let c = 0; c < 3; c++)
            for (let r = 0; r < 3; r++)
              model[4 * c + r] = PLANE_SCALE * (lerped[3 * c + r] as number);
          model[12] = LERP_AT[0];
          model[13] = LERP_AT[1];
          model[14] = LERP_AT[2];
          matrixRoute.begin(viewProjection);
          matrixRoute.drawWithMatrix(plane, model);
          quatRoute.begin(viewProjection);
          quatRoute.draw(plane, slerped, SLERP_AT, PLANE_SCALE);
          drawColumns(quatRoute, arrows, lerped, LERP_AT);
          drawColumns(quatRoute, arrows, slerpMatrix, SLERP_AT);
        },
      ),
      { azimuth: CAMERA_AZIMUTH, elevation: degToRad(22), distance: 7, target: [0, 0, 0] },
    ),
  );
  const above =
    (at: Vec3): (() => Vec3) =>
    () => [at[0], at[1], at[2] + 1.55];
  const labels: StageLabel[] = [
    { text: '(1 − t) A + t B', className: 'pair-label', at: above(LERP_AT) },
    { text: 'slerp(A, B; t)', className: 'pair-label', at: above(SLERP_AT) },
  ];
  stage?.setLabels(labels);

  const pair = orientationPairFor(demo, {
    a: { pt: 'Rotação A (guinada, arfagem, rolagem)', en: 'Rotation A (yaw, pitch, roll)' },
    b: { pt: 'Rotação B (guinada, arfagem, rolagem)', en: 'Rotation B (yaw, pitch, roll)' },
  });
  const pairButtons = PAIRS.map((preset) =>
    actionButton(preset.label, () => pair.set(preset.a, preset.b)),
  );
  const player = parameterPlayerFor(demo, 't', {
    label: { pt: 'Parâmetro t (0 = A, 1 = B)', en: 'Parameter t (0 = A, 1 = B)' },
  });

  const lerpChecks = demo.own(new MatrixReadout(3));
  const columnsLine = h('p', { className: 'readout-line column-checks' });
  const slerpLine = h('p', { className: 'readout-line' });
  const angleLine = h('p', { className: 'readout-line' });

  function renderPair(speak: boolean): void {
    interpolate();
    lerpChecks.set(lerped);
    const det = determinant(lerped);
    lerpChecks.element.dataset.det = det.toFixed(6);
    const lengths = [0, 1, 2].map((i) => Math.hypot(...column(lerped, i)));
    columnsLine.replaceChildren(
      t({ pt: 'Colunas da média: ', en: 'Columns of the average: ' }),
      ...lengths.flatMap((length, i) => [
        i > 0 ? t({ pt: '; ', en: ', ' }) : '',
        h(
          'span',
          { className: Math.abs(length - 1) < 1e-6 ? 'check' : 'check bad' },
          `|c${'₁₂₃'[i]}| = ${formatNumber(length, 3)}`,
        ),
      ]),
    );
    const slerpDet = determinant(slerpMatrix);
    slerpLine.dataset.det = slerpDet.toFixed(6);
    slerpLine.textContent = t(
      {
        pt: 'Slerp: det R = {det}, e as três colunas medem {length}: continua uma rotação.',
        en: 'Slerp: det R = {det}, and all three columns have length {length}: still a rotation.',
      },
      {
        det: formatNumber(slerpDet, 4),
        length: formatNumber(Math.hypot(...column(slerpMatrix, 0)), 3),
      },
    );
    const theta = rotationAngleBetween(qa, qb);
    angleLine.textContent = t(
      {
        pt: 'A e B diferem de θ = {theta}. Em t = ½ a média encolhe o plano perpendicular ao eixo de B Aᵀ para cos(θ/2) = {scale}, e det = cos²(θ/2) = {det}.',
        en: 'A and B differ by θ = {theta}. At t = ½ the average shrinks the plane perpendicular to the axis of B Aᵀ to cos(θ/2) = {scale}, and det = cos²(θ/2) = {det}.',
      },
      {
        theta: formatAngle(theta),
        scale: formatNumber(Math.cos(theta / 2), 3),
        det: formatNumber(Math.cos(theta / 2) ** 2, 4),
      },
    );
    if (speak)
      context.announce(
        t(
          {
            pt: 't = {t}: det da média = {det}; colunas {lengths}.',
            en: 't = {t}: det of the average = {det}; columns {lengths}.',
          },
          {
            t: formatNumber(values.t, 3),
            det: formatNumber(det, 4),
            lengths: lengths.map((l) => formatNumber(l, 3)).join(t({ pt: '; ', en: ', ' })),
          },
        ),
      );
  }

  context.controls.append(
    pair.a.element,
    pair.b.element,
    fieldset(
      { pt: 'Exemplos', en: 'Examples' },
      h('div', { className: 'button-row' }, ...pairButtons),
    ),
    fieldset({ pt: 'De A até B', en: 'From A to B' }, player.element),
  );
  context.readouts.append(
    heading({
      pt: 'A média (1 − t) A + t B, entrada a entrada',
      en: 'The average (1 − t) A + t B, entry by entry',
    }),
    lerpChecks.element,
    columnsLine,
    angleLine,
    slerpLine,
  );

  // (a) Drift, in its own panel under the demo.
  const stepSlider = angleSliderFor(demo, 'step', {
    label: { pt: 'Ângulo da rotação pequena S', en: 'Angle of the small rotation S' },
  });
  /** A whole number grouped in the reader's notation: 100.000 (pt-BR), 100,000 (English). */
  const count = (text: string, language = getLanguage()) => formatCount(Number(text), language);
  const countLabel = (text: string): Bilingual => ({
    pt: count(text, 'pt'),
    en: count(text, 'en'),
  });
  const stepsChoice = choiceFor(
    demo,
    'steps',
    { pt: 'N, quantas vezes S é aplicada', en: 'N, how many times S is applied' },
    STEPS.map((v) => ({ value: v, label: countLabel(v) })),
  );
  const everyChoice = choiceFor(
    demo,
    'every',
    {
      pt: 'k: a cópia corrigida é reortonormalizada a cada k passos',
      en: 'k: the repaired copy is re-orthonormalized every k steps',
    },
    EVERY.map((v) => ({ value: v, label: countLabel(v) })),
  );
  const METRIC_LABELS: Record<Metric, Bilingual> = {
    orthogonality: { pt: '‖R Rᵀ − I‖', en: '‖R Rᵀ − I‖' },
    determinant: { pt: '|det R − 1|', en: '|det R − 1|' },
    angle: {
      pt: 'ângulo até a rotação exata (rad)',
      en: 'angle to the exact rotation (rad)',
    },
  };
  const metricChoice = choiceFor(
    demo,
    'metric',
    { pt: 'Erro medido', en: 'Error measured' },
    METRICS.map((v) => ({ value: v, label: METRIC_LABELS[v] })),
  );
  // Not a live region: it changes at every slice. The end of a run is announced once, below.
  const progress = h('p', { className: 'readout-line drift-progress' });
  const timing = h('p', { className: 'readout-caption' });
  const checkpointBody = h('tbody', {});
  const checkpointHead = [0, 1, 2].map(() => h('th', { scope: 'col' }));
  const checkpoints = h(
    'table',
    { className: 'drift-table' },
    h('thead', {}, h('tr', {}, ...checkpointHead)),
    checkpointBody,
  );
  const plotHost = h('div', { className: 'drift-plot' });
  const driftHeadingId = uid('drift');
  const driftHeading = heading({
    pt: 'Deriva: S aplicada N vezes em float32',
    en: 'Drift: S applied N times in float32',
  });
  driftHeading.id = driftHeadingId;
  const panel = h(
    'section',
    { className: 'drift-panel', 'aria-labelledby': driftHeadingId },
    driftHeading,
    h(
      'div',
      { className: 'drift-columns' },
      h(
        'div',
        { className: 'drift-controls' },
        paragraph(
          {
            pt: 'R começa na identidade e, a cada passo, R ← S R, com cada produto e cada soma arredondados para float32, como na GPU. S gira em torno do eixo (1, 2, 3).',
            en: 'R starts at the identity and, at every step, R ← S R, with every product and every sum rounded to float32, as on the GPU. S turns about the axis (1, 2, 3).',
          },
          'readout-caption',
        ),
        stepSlider.element,
        stepsChoice.element,
        everyChoice.element,
        metricChoice.element,
        progress,
        timing,
      ),
      // The table scrolls inside its block on a phone rather than widening the page.
      h(
        'div',
        { className: 'drift-output' },
        plotHost,
        h('div', { className: 'table-scroll' }, checkpoints),
      ),
    ),
  );
  // After the demo's section, not in it: the sticky 3D view would slide over it on scroll.
  context.stage.closest('.demo')?.after(panel);

  const newRun = () =>
    new DriftRun({
      stepAngle: values.step,
      axis: DRIFT_AXIS,
      steps: Number(values.steps),
      every: Number(values.every),
      samples: SAMPLES,
    });
  let run = newRun();
  let timer = 0;
  let busy = 0;
  demo.own(() => {
    window.clearTimeout(timer);
    panel.remove();
  });

  function startDrift(): void {
    window.clearTimeout(timer);
    run = newRun();
    busy = 0;
    renderDrift();
    timer = window.setTimeout(slice, 0);
  }

  /** Runs the drift for up to SLICE_MS, then gives the page back. */
  function slice(): void {
    const current = run;
    const begin = performance.now();
    while (!current.finished && performance.now() - begin < SLICE_MS) current.advance(2000);
    busy += performance.now() - begin;
    renderDrift();
    if (current.finished) context.announce(`${progress.textContent ?? ''} ${tableSummary()}`);
    if (!current.finished) timer = window.setTimeout(slice, 0);
  }

  const metricOf = (e: DriftErrors) => e[values.metric];
  /** Log scales need positive numbers: an exact 0 is drawn at 10⁻¹². */
  const FLOOR = 1e-12;
  /** The plot, made again when the metric (its y label) changes; uPlot loads on first use. */
  const plot = plotFor(
    demo,
    plotHost,
    () => ({
      title: {
        pt: `Erro de R ao longo dos passos: ${METRIC_LABELS[values.metric].pt} (escala logarítmica)`,
        en: `Error of R over the steps: ${METRIC_LABELS[values.metric].en} (log scale)`,
      },
      x: { pt: 'passo n', en: 'step n' },
      y: METRIC_LABELS[values.metric],
      series: [
        { label: { pt: 'sem correção', en: 'never repaired' }, color: '#c0392b' },
        { label: { pt: 'reortonormalizada', en: 're-orthonormalized' }, color: '#1f7a6d' },
      ],
      height: 240,
      yLog: true,
    }),
    () => ({
      x: run.curves.n,
      ys: [run.curves.raw, run.curves.repaired].map((errors) =>
        errors.map((e) => Math.max(FLOOR, metricOf(e))),
      ),
    }),
  );

  function renderDrift(): void {
    const current = run;
    const steps = current.settings.steps;
    const fraction = current.done / steps;
    progress.textContent = current.finished
      ? t({ pt: 'Pronto: {n} passos.', en: 'Done: {n} steps.' }, { n: count(String(steps)) })
      : t(
          { pt: 'Calculando… {p} %', en: 'Computing… {p}%' },
          { p: formatNumber(100 * fraction, 0) },
        );
    timing.textContent = current.finished
      ? t(
          {
            pt: 'Levou {ms} ms de cálculo, em fatias de até {slice} ms para a página não travar.',
            en: 'Took {ms} ms of computing, in slices of at most {slice} ms so the page never freezes.',
          },
          { ms: formatNumber(busy, 0), slice: SLICE_MS },
        )
      : '';
    // The table: the error at N/100, N/10 and N, once reached.
    const texts: Bilingual[] = [
      { pt: 'Passo n', en: 'Step n' },
      { pt: 'Sem correção', en: 'Never repaired' },
      {
        pt: `Reortonormalizada a cada ${count(values.every, 'pt')}`,
        en: `Re-orthonormalized every ${count(values.every, 'en')}`,
      },
    ];
    checkpointHead.forEach((cell, i) => (cell.textContent = t(texts[i] as Bilingual)));
    const curves = current.curves;
    const rows = [steps / 100, steps / 10, steps].map((n) => {
      const index = curves.n.indexOf(n);
      const raw = curves.raw[index];
      const repaired = curves.repaired[index];
      const cell = (e: DriftErrors | undefined) =>
        h('td', {}, e ? formatScientific(metricOf(e)) : '…');
      const row = h(
        'tr',
        {},
        h('th', { scope: 'row' }, count(String(n))),
        cell(raw),
        cell(repaired),
      );
      row.dataset.step = String(n);
      if (raw) row.dataset.raw = metricOf(raw).toExponential(3);
      if (repaired) row.dataset.repaired = metricOf(repaired).toExponential(3);
      return row;
    });
    checkpointBody.replaceChildren(...rows);
    plot.show();
  }

  /** The error at N, never repaired and repaired, for screen readers. */
  function tableSummary(): string {
    const last = checkpointBody.lastElementChild;
    const cells = last ? Array.from(last.children, (cell) => cell.textContent ?? '') : [];
    return t(
      {
        pt: '{metric} no fim: {raw} sem correção, {repaired} reortonormalizada.',
        en: '{metric} at the end: {raw} never repaired, {repaired} re-orthonormalized.',
      },
      {
        metric: t(METRIC_LABELS[values.metric]),
        raw: cells[1] ?? '',
        repaired: cells[2] ?? '',
      },
    );
  }

  const PAIR_KEYS = ['ayaw', 'apitch', 'aroll', 'byaw', 'bpitch', 'broll', 't'];
  return {
    render({ cause, settled, changed }) {
      const has = (keys: readonly string[]) => keys.some((key) => changed.has(key));
      if (cause === 'preferences' || has(PAIR_KEYS)) renderPair(settled && cause !== 'preferences');
      if (has(['step', 'steps', 'every'])) startDrift();
      else if (cause === 'preferences' || has(['metric'])) renderDrift();
    },
  };
});
