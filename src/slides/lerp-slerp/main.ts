/**
 * "Lerp e slerp": three airplanes race between the same two keys A and B, driven by
 * the raw lerp of the quaternions, by nlerp (the lerp normalized) and by slerp. Plotted over t:
 * the angle turned from A, the angular speed (constant only for slerp) and |q(t)| (below 1 for
 * lerp, whose airplane is drawn shrunk by |q|², as the sandwich q p q̄ of a non-unit quaternion
 * does).
 *
 * Test hooks: each row of `.race-table` is a `tr` with `data-method` (lerp, nlerp, slerp),
 * `data-norm` (|q| at t), `data-speed` (|ω| at t, rad per unit of t), and `data-speed-min`,
 * `data-speed-max`, `data-norm-min` over the plotted samples of t in [0, 1].
 */
import 'katex/dist/katex.min.css';
import type { quat, ReadonlyQuat } from 'gl-matrix';
import { angularVelocity, lerp4, nlerp, slerp, type QuatSampler } from '../../math/interpolate';
import { quatFromEuler } from '../../math/euler';
import { dot4, normalizeQuat, quatLength } from '../../math/quat';
import { rotationAngleBetween } from '../../math/sphere';
import { h } from '../../ui/shell/dom';
import { formatAngle, formatNumber, formatQuaternionPair } from '../../ui/format/format';
import { actionButton, fieldset, heading, paragraph } from '../../ui/shell/localized';
import { createModelStage } from '../../ui/scene/model-stage';
import { getUnits } from '../../ui/shell/preferences';
import { t, type Bilingual } from '../../ui/shell/strings';
import { defineState, number } from '../../ui/demo/url-state';
import { mountDemo } from '../../ui/demo/runtime';
import {
  orientationPairFields,
  orientationPairFor,
  type PairPreset,
  yprDegrees,
} from '../../ui/widgets/orientation-sliders';
import { parameterPlayerFor } from '../../ui/widgets/parameter-player';
import { plotFor, type PlotOptions } from '../../ui/widgets/plot';

const PRESETS: readonly PairPreset[] = [
  {
    label: { pt: 'Quase meia volta (170°)', en: 'Almost half a turn (170°)' },
    a: yprDegrees(0, 0, 0),
    b: yprDegrees(170, 0, 0),
  },
  {
    label: { pt: 'Um quarto de volta', en: 'A quarter turn' },
    a: yprDegrees(0, 0, 0),
    b: yprDegrees(90, 0, 0),
  },
  {
    label: { pt: 'Inclinado', en: 'Tilted' },
    a: yprDegrees(-40, 20, 10),
    b: yprDegrees(110, -30, 70),
  },
  {
    label: { pt: 'Perto', en: 'Close' },
    a: yprDegrees(0, 0, 0),
    b: yprDegrees(25, 10, 15),
  },
];
const START = PRESETS[0] as PairPreset;

const STATE = defineState({
  ...orientationPairFields(START.a, START.b),
  t: number({ min: 0, max: 1, default: 0.5, step: 0.001 }),
});

const METHODS = ['lerp', 'nlerp', 'slerp'] as const;
type Method = (typeof METHODS)[number];
const COLORS: Record<Method, string> = { lerp: '#b03a2e', nlerp: '#8a5a00', slerp: '#1f7a6d' };
/** Points per curve. */
const SAMPLES = 201;

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  const a: quat = new Float64Array(4);
  const b: quat = new Float64Array(4);
  /** B on A's side of S³ (negated when A·B < 0), so that all three take the short arc. */
  const bAligned: quat = new Float64Array(4);
  const at: Record<Method, quat> = {
    lerp: new Float64Array(4),
    nlerp: new Float64Array(4),
    slerp: new Float64Array(4),
  };
  const samplers: Record<Method, QuatSampler> = {
    lerp: (out, time) => lerp4(out, a, bAligned, time),
    nlerp: (out, time) => nlerp(out, a, bAligned, time, 'direct'),
    slerp: (out, time) => slerp(out, a, bAligned, time, 'direct'),
  };
  const omega = new Float64Array(3);
  const unit: quat = new Float64Array(4);
  const speedOf = (method: Method, time: number) => {
    angularVelocity(omega, samplers[method], time);
    return Math.hypot(omega[0] as number, omega[1] as number, omega[2] as number);
  };
  const angleFromA = (q: ReadonlyQuat) => rotationAngleBetween(a, normalizeQuat(unit, q));

  /** The curves over t, recomputed when a key changes. */
  const curves = {
    t: [] as number[],
    angle: { nlerp: [] as number[], slerp: [] as number[] },
    speed: { lerp: [] as number[], nlerp: [] as number[], slerp: [] as number[] },
    norm: { lerp: [] as number[], nlerp: [] as number[], slerp: [] as number[] },
  };
  const sample: quat = new Float64Array(4);

  function keysChanged(): void {
    quatFromEuler(a, [values.ayaw, values.apitch, values.aroll], 'ZYX');
    quatFromEuler(b, [values.byaw, values.bpitch, values.broll], 'ZYX');
    const sign = dot4(a, b) < 0 ? -1 : 1;
    for (let i = 0; i < 4; i++) bAligned[i] = sign * (b[i] as number);
    curves.t = [];
    for (const m of METHODS) {
      curves.speed[m] = [];
      curves.norm[m] = [];
    }
    curves.angle = { nlerp: [], slerp: [] };
    for (let i = 0; i < SAMPLES; i++) {
      const time = i / (SAMPLES - 1);
      curves.t.push(time);
      for (const m of METHODS) {
        samplers[m](sample, time);
        curves.norm[m].push(quatLength(sample));
        curves.speed[m].push(speedOf(m, time));
        if (m !== 'lerp') curves.angle[m].push(angleFromA(sample));
      }
    }
  }

  const models = demo.own(
    createModelStage(
      context.stage,
      {
        pt: 'Três aviões vão da mesma orientação A até a mesma B: à esquerda pelo lerp dos quatérnios, desenhado encolhido por |q|²; no meio pelo nlerp; à direita pelo slerp.',
        en: 'Three airplanes go from the same orientation A to the same B: on the left by the lerp of the quaternions, drawn shrunk by |q|²; in the middle by nlerp; on the right by slerp.',
      },
      METHODS.map((method) => ({
        mesh: 'airplane' as const,
        rotation: () => at[method],
        label: () => method,
        scale: () => (method === 'lerp' ? quatLength(at.lerp) ** 2 : 1),
      })),
      { spacing: 2.9 },
    ),
  );

  const pair = orientationPairFor(demo, {
    a: { pt: 'Chave A (guinada, arfagem, rolagem)', en: 'Key A (yaw, pitch, roll)' },
    b: { pt: 'Chave B (guinada, arfagem, rolagem)', en: 'Key B (yaw, pitch, roll)' },
  });
  const presetButtons = PRESETS.map((preset) =>
    actionButton(preset.label, () => pair.set(preset.a, preset.b)),
  );
  const player = parameterPlayerFor(demo, 't', {
    label: { pt: 'Parâmetro t (0 = A, 1 = B)', en: 'Parameter t (0 = A, 1 = B)' },
  });

  // ——— Readouts ———
  const headCells = [0, 1, 2, 3, 4].map(() => h('th', { scope: 'col' }));
  const rows = METHODS.map((method) => {
    const cells = [h('td', {}), h('td', {}), h('td', {}), h('td', {})] as const;
    const name = h('th', { scope: 'row' }, method);
    name.style.color = COLORS[method];
    const row = h('tr', {}, name, ...cells);
    row.dataset.method = method;
    return { method, row, cells };
  });
  const table = h(
    'table',
    { className: 'race-table' },
    h('thead', {}, h('tr', {}, ...headCells)),
    h('tbody', {}, ...rows.map((r) => r.row)),
  );
  const keysLine = h('p', { className: 'readout-line' });
  const speedLine = h('p', { className: 'readout-line' });
  const normNote = paragraph(
    {
      pt: 'O avião do lerp é desenhado com p ↦ q p q̄, que para |q| ≠ 1 gira e ainda escala por |q|². Com q⁻¹ no lugar de q̄ ele giraria como o do nlerp: a direção de q é a mesma, só o comprimento muda.',
      en: 'The lerp airplane is drawn with p ↦ q p q̄, which for |q| ≠ 1 turns and also scales by |q|². With q⁻¹ instead of q̄ it would turn like the nlerp one: q points the same way, only its length differs.',
    },
    'readout-caption',
  );

  context.controls.append(
    pair.a.element,
    pair.b.element,
    fieldset(
      { pt: 'Exemplos', en: 'Examples' },
      h('div', { className: 'button-row' }, ...presetButtons),
    ),
    fieldset({ pt: 'De A até B', en: 'From A to B' }, player.element),
  );
  context.readouts.append(
    heading({ pt: 'A corrida em t', en: 'The race at t' }),
    // The table scrolls inside its block on a phone rather than widening the page.
    h('div', { className: 'table-scroll' }, table),
    keysLine,
    speedLine,
    normNote,
  );

  // ——— Plots, in the wide row under the demo ———
  const plotHosts = [0, 1, 2].map(() => h('div', { className: 'race-plot' }));
  context.wide.append(h('div', { className: 'race-plots' }, ...plotHosts));
  const angleUnit = (): string => (getUnits() === 'rad' ? 'rad' : '°');
  const toUnits = (list: readonly number[]) =>
    list.map((r) => (angleUnit() === 'rad' ? r : (r * 180) / Math.PI));
  const both = [
    { label: { pt: 'lerp e nlerp', en: 'lerp and nlerp' }, color: COLORS.nlerp },
    { label: { pt: 'slerp', en: 'slerp' }, color: COLORS.slerp },
  ];
  const racePlot = (index: number, options: () => PlotOptions, ys: () => number[][]) =>
    plotFor(demo, plotHosts[index] as HTMLElement, options, () => ({ x: curves.t, ys: ys() }));
  const plots = [
    racePlot(
      0,
      () => ({
        title: { pt: 'Giro desde A ao longo de t', en: 'Turned from A along t' },
        x: { pt: 't', en: 't' },
        y: { pt: `giro (${angleUnit()})`, en: `turned (${angleUnit()})` },
        series: both,
      }),
      () => [toUnits(curves.angle.nlerp), toUnits(curves.angle.slerp)],
    ),
    racePlot(
      1,
      () => ({
        title: {
          pt: 'Velocidade angular |ω| ao longo de t',
          en: 'Angular speed |ω| along t',
        },
        x: { pt: 't', en: 't' },
        y: { pt: `|ω| (${angleUnit()}/t)`, en: `|ω| (${angleUnit()}/t)` },
        series: both,
      }),
      () => [toUnits(curves.speed.nlerp), toUnits(curves.speed.slerp)],
    ),
    racePlot(
      2,
      () => ({
        title: { pt: 'Comprimento |q(t)|', en: 'Length |q(t)|' },
        x: { pt: 't', en: 't' },
        y: { pt: '|q|', en: '|q|' },
        series: [
          { label: { pt: 'lerp', en: 'lerp' }, color: COLORS.lerp },
          { label: { pt: 'nlerp e slerp', en: 'nlerp and slerp' }, color: COLORS.slerp },
        ],
      }),
      () => [curves.norm.lerp, curves.norm.slerp],
    ),
  ];

  return {
    render({ cause, settled, changed }) {
      const keysMoved = [...changed].some((key) => key !== 't');
      if (keysMoved) keysChanged();
      const time = values.t;
      for (const m of METHODS) samplers[m](at[m], time);
      const texts: Bilingual[] = [
        { pt: 'Método', en: 'Method' },
        { pt: 'q(t) = ⟨q0; (q1; q2; q3)⟩', en: 'q(t) = ⟨q0, (q1, q2, q3)⟩' },
        { pt: '|q(t)|', en: '|q(t)|' },
        { pt: 'Giro desde A', en: 'Turned from A' },
        { pt: '|ω| (por unidade de t)', en: '|ω| (per unit of t)' },
      ];
      headCells.forEach((cell, i) => (cell.textContent = t(texts[i] as Bilingual)));
      for (const { method, row, cells } of rows) {
        const q = at[method];
        const norm = quatLength(q);
        const speed = speedOf(method, time);
        const [quatCell, normCell, angleCell, speedCell] = cells;
        quatCell.textContent = formatQuaternionPair(q, 3);
        normCell.textContent = formatNumber(norm, 4);
        normCell.classList.toggle('bad', Math.abs(norm - 1) > 5e-5);
        angleCell.textContent = formatAngle(angleFromA(q));
        speedCell.textContent = formatAngle(speed);
        row.dataset.norm = norm.toFixed(6);
        row.dataset.speed = speed.toFixed(6);
        const speeds = curves.speed[method];
        row.dataset.speedMin = Math.min(...speeds).toFixed(6);
        row.dataset.speedMax = Math.max(...speeds).toFixed(6);
        row.dataset.normMin = Math.min(...curves.norm[method]).toFixed(6);
      }
      // After the flip the dot product that gives Ω is A · B′, with B′ = −B: A · B itself is −cos Ω.
      // No-break spaces keep each dot product on one line.
      const omegaS3 = Math.acos(Math.min(1, dot4(a, bAligned)));
      keysLine.textContent = t(
        dot4(a, b) < 0
          ? {
              pt: 'A · B < 0, então B é trocado por B′ = −B (o arco curto): A\u00a0·\u00a0B′ = cos Ω, com Ω = {omega} em S³, e de A a B são {turn} em 3D.',
              en: 'A · B < 0, so B is replaced by B′ = −B (the short arc): A\u00a0·\u00a0B′ = cos Ω, with Ω = {omega} on S³, and from A to B is {turn} in 3D.',
            }
          : {
              pt: 'A\u00a0·\u00a0B = cos Ω, com Ω = {omega} em S³: de A a B são {turn} em 3D.',
              en: 'A\u00a0·\u00a0B = cos Ω, with Ω = {omega} on S³: from A to B is {turn} in 3D.',
            },
        { omega: formatAngle(omegaS3), turn: formatAngle(2 * omegaS3) },
      );
      const nlerpSpeeds = curves.speed.nlerp;
      speedLine.textContent = t(
        {
          pt: 'Slerp gira sempre a {slerp} por unidade de t (= 2Ω). O nlerp vai de {min} nas pontas a {max} no meio; o lerp gira igual ao nlerp.',
          en: 'Slerp always turns at {slerp} per unit of t (= 2Ω). Nlerp goes from {min} at the ends to {max} in the middle; lerp turns just like nlerp.',
        },
        {
          slerp: formatAngle(curves.speed.slerp[0] ?? 0),
          min: formatAngle(Math.min(...nlerpSpeeds)),
          max: formatAngle(Math.max(...nlerpSpeeds)),
        },
      );
      models.refresh();
      if (keysMoved || cause === 'preferences') for (const plot of plots) plot.show();
      if (settled && cause === 'state')
        context.announce(
          t(
            {
              pt: 't = {t}: |lerp| = {norm}; giro desde A: nlerp {n}, slerp {s}.',
              en: 't = {t}: |lerp| = {norm}; turned from A: nlerp {n}, slerp {s}.',
            },
            {
              t: formatNumber(time, 3),
              norm: formatNumber(quatLength(at.lerp), 3),
              n: formatAngle(angleFromA(at.nlerp)),
              s: formatAngle(angleFromA(at.slerp)),
            },
          ),
        );
    },
  };
});
