/**
 * "Quatérnios unitários e rotações": a point v rotates as p′ = r p r⁻¹ with p = ⟨0, v⟩.
 * The demo computes the sandwich in two steps with their values: r p (whose scalar part is not 0,
 * so not a point), then (r p) r⁻¹ (scalar part back to 0: the rotated point). The point moves on
 * its circle about the axis as the applied fraction of the angle grows; a switch shows the usual
 * mistake, r⁻¹ p r, turning the other way.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { createGpuMesh } from '../../gl/buffers';
import {
  createArrow,
  createAxisLines,
  createSphere,
  MeshBuilder,
  type Color,
  type Vec3,
} from '../../gl/geometry';
import type { FrameInfo } from '../../gl/frame';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import type { mat4 } from 'gl-matrix';
import { conjugate, hamilton, mat3FromQuat, quatFromAxisAngle, rotateVec3 } from '../../math/quat';
import { greatCircleRotation } from '../../math/sphere';
import { mountDemo } from '../../ui/demo/runtime';
import { h } from '../../ui/shell/dom';
import {
  formatAngle,
  formatNumber,
  formatQuaternionPair,
  formatTuple,
} from '../../ui/format/format';
import { fieldset, heading, paragraph } from '../../ui/shell/localized';
import { axisLabels, clearStage, createStage, type StageLabel } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { angle, boolean, defineState, direction, number, vector3 } from '../../ui/demo/url-state';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { progressPlayerFor, progressSliderFor } from '../../ui/widgets/progress-player';
import { toggleFor } from '../../ui/widgets/controls';
import { NumberFields } from '../../ui/widgets/number-fields';

const POINT_LIMIT = 3;
const AXIS_REACH = 2.2;
const POINT: Color = [0.96, 0.52, 0.12];
const MOVED: Color = [0.55, 0.33, 0.75];
const PATH: Color = [0.2, 0.22, 0.26];
const AXIS: Color = [0.15, 0.17, 0.2];
/** Below this a computed scalar part is rounding noise: it is written as 0, and said so. */
const ZERO = 1e-12;
const SECONDS = 2.5;
/** Point labels sit this far above their dots. */
const LABEL_LIFT = 0.22;

const STATE = defineState({
  axis: direction({ default: [0.3, 0.4, 0.866] }),
  angle: angle({ default: degToRad(120), min: -2 * Math.PI, max: 2 * Math.PI }),
  v: vector3({ default: [1.2, 0, 0.3], min: -POINT_LIMIT, max: POINT_LIMIT }),
  t: number({ default: 1, min: 0, max: 1 }),
  wrong: boolean({ default: false }),
});

const MISTAKE: Bilingual = {
  pt: 'r⁻¹ p r gira para o outro lado: é a rotação inversa (o erro mais comum ao escrever o shader).',
  en: 'r⁻¹ p r turns the other way: the inverse rotation (the most common mistake in a shader).',
};

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  const r = new Float64Array(4);
  const rInverse = new Float64Array(4);
  const p = new Float64Array(4);
  const rp = new Float64Array(4);
  const result = new Float64Array(4);
  const moved = new Float64Array(3);

  /** The sandwich for the applied fraction t of the angle (or its mistaken mirror). */
  const compute = () => {
    quatFromAxisAngle(r, values.axis, values.t * values.angle);
    conjugate(rInverse, r);
    p.set([values.v[0], values.v[1], values.v[2], 0]);
    if (values.wrong) {
      hamilton(rp, rInverse, p);
      hamilton(result, rp, r);
    } else {
      hamilton(rp, r, p);
      hamilton(result, rp, rInverse);
    }
    moved.set(result.subarray(0, 3));
  };

  // ——— The scene: the axis, the point's circle about it, the point before and after. ———
  const axisTurn = new Float64Array(4);
  /** The path's lines are made again at the next draw after a change. */
  let linesStale = false;
  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'O eixo da rotação como uma seta, o ponto v em laranja, o ponto girado em roxo e o círculo que ele percorre em torno do eixo.',
        en: 'The rotation axis as an arrow, the point v in orange, the rotated point in purple and the circle it travels about the axis.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          axisArrow: createGpuMesh(
            gl,
            createArrow(2 * AXIS_REACH, AXIS, {
              shaftRadius: 0.02,
              headRadius: 0.07,
              headLength: 0.22,
            }),
          ),
          worldAxes: createGpuMesh(gl, createAxisLines(2)),
          dot: createGpuMesh(gl, createSphere(0.08, POINT, 16, 8)),
          movedDot: createGpuMesh(gl, createSphere(0.085, MOVED, 16, 8)),
          lines: createGpuMesh(gl, pathLines()),
        }),
        (gl, r, _frame: FrameInfo, viewProjection: mat4) => {
          const { renderer } = r;
          clearStage(gl);
          if (linesStale) {
            linesStale = false;
            r.lines.dispose();
            r.lines = createGpuMesh(gl, pathLines());
          }
          const a = values.axis;
          greatCircleRotation(axisTurn, [0, 0, 1], a);
          renderer.begin(viewProjection);
          renderer.draw(r.axisArrow, axisTurn, [
            -AXIS_REACH * a[0],
            -AXIS_REACH * a[1],
            -AXIS_REACH * a[2],
          ]);
          renderer.draw(r.dot, [0, 0, 0, 1], values.v);
          renderer.draw(
            r.movedDot,
            [0, 0, 0, 1],
            [moved[0] as number, moved[1] as number, moved[2] as number],
          );
          renderer.begin(viewProjection, { ambient: 0.7 });
          renderer.draw(r.worldAxes);
          renderer.draw(r.lines);
        },
      ),
      { azimuth: degToRad(-35), elevation: degToRad(22), distance: 7, target: [0, 0, 0] },
    ),
  );

  /** The circle of the point about the axis (faint, dashed), the arc travelled, and the radii. */
  function pathLines() {
    const lines = new MeshBuilder('lines');
    const a = values.axis;
    const v = values.v;
    const along = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
    const centre: Vec3 = [along * a[0], along * a[1], along * a[2]];
    const turn = new Float64Array(4);
    const point = new Float64Array(3);
    const at = (angleInRadians: number): Vec3 => {
      quatFromAxisAngle(turn, a, angleInRadians);
      rotateVec3(point, turn, v);
      return [point[0] as number, point[1] as number, point[2] as number];
    };
    const segments = 96;
    for (let k = 0; k < segments; k += 2) {
      lines.segment(
        at((2 * Math.PI * k) / segments),
        at((2 * Math.PI * (k + 1)) / segments),
        [0.6, 0.62, 0.66],
      );
    }
    const sweep = (values.wrong ? -1 : 1) * values.t * values.angle;
    const steps = Math.max(2, Math.ceil((Math.abs(sweep) / (2 * Math.PI)) * 96));
    for (let k = 0; k < steps; k++) {
      lines.segment(at((sweep * k) / steps), at((sweep * (k + 1)) / steps), PATH);
    }
    lines.segment(centre, at(0), POINT);
    lines.segment(centre, at(sweep), MOVED);
    lines.segment([0, 0, 0], [v[0], v[1], v[2]], POINT);
    lines.segment([0, 0, 0], at(sweep), MOVED);
    return lines.build();
  }

  const pointLabels: StageLabel[] = [
    {
      text: 'v',
      className: 'point-label before',
      at: () => [values.v[0], values.v[1], values.v[2] + LABEL_LIFT],
    },
    {
      text: 'v′',
      className: 'point-label after',
      at: () => [moved[0] as number, moved[1] as number, (moved[2] as number) + LABEL_LIFT],
    },
    {
      text: 'a',
      className: 'point-label axis',
      at: () => [
        AXIS_REACH * 1.08 * values.axis[0],
        AXIS_REACH * 1.08 * values.axis[1],
        AXIS_REACH * 1.08 * values.axis[2],
      ],
    },
  ];
  stage?.setLabels([
    ...axisLabels(2 / 1.12).map((l) => ({ ...l, className: `${l.className} faint` })),
    ...pointLabels,
  ]);

  // ——— Controls ———
  const axisFields = new NumberFields(['ax', 'ay', 'az'], 'axis-fields', () => {
    const typed = axisFields.read();
    if (!typed) return;
    const length = Math.hypot(...typed);
    if (length < 1e-9) {
      axisFields.fail(
        { pt: 'O eixo não pode ser o vetor nulo.', en: 'The axis cannot be the zero vector.' },
        true,
      );
      return;
    }
    if (typed.some((x) => Math.abs(x) > 1e6)) {
      axisFields.fail(
        { pt: 'Use valores entre −10⁶ e 10⁶.', en: 'Use values between −10⁶ and 10⁶.' },
        true,
      );
      return;
    }
    axisFields.fail(null);
    demo.set({
      axis: [typed[0] as number, typed[1] as number, typed[2] as number].map((x) => x / length) as [
        number,
        number,
        number,
      ],
    });
  });
  demo.own(axisFields);
  const pointFields = new NumberFields(['vx', 'vy', 'vz'], 'point-fields', () => {
    const typed = pointFields.read();
    if (!typed) return;
    if (typed.some((x) => Math.abs(x) > POINT_LIMIT)) {
      pointFields.fail(
        { pt: 'Use coordenadas entre −3 e 3.', en: 'Use coordinates between −3 and 3.' },
        true,
      );
      return;
    }
    pointFields.fail(null);
    demo.set({ v: [typed[0] as number, typed[1] as number, typed[2] as number] });
  });
  demo.own(pointFields);
  const angleSlider = angleSliderFor(demo, 'angle', { label: { pt: 'Ângulo θ', en: 'Angle θ' } });
  const play = progressPlayerFor(demo, 't', { seconds: SECONDS });
  const progress = progressSliderFor(demo, 't', play, {
    label: { pt: 'Fração do ângulo aplicada', en: 'Fraction of the angle applied' },
    step: 0.005,
    describe: (value) =>
      t(
        { pt: '{percent} %: {angle}', en: '{percent}%: {angle}' },
        { percent: String(Math.round(value * 100)), angle: formatAngle(value * values.angle) },
      ),
  });
  const wrongOrder = toggleFor(demo, 'wrong', {
    pt: 'Ordem trocada: r⁻¹ p r',
    en: 'Swapped order: r⁻¹ p r',
  });

  // ——— The sandwich, step by step (full width) ———
  const rows = {
    r: h('td', { className: 'quaternion-value' }),
    inverse: h('td', { className: 'quaternion-value' }),
    p: h('td', { className: 'quaternion-value' }),
    rp: h('td', { className: 'quaternion-value' }),
    result: h('td', { className: 'quaternion-value' }),
  };
  const notes = {
    r: h('td', {}),
    inverse: h('td', {}),
    p: h('td', {}),
    rp: h('td', {}),
    result: h('td', {}),
  };
  const names = {
    r: h('th', { scope: 'row' }),
    inverse: h('th', { scope: 'row' }),
    p: h('th', { scope: 'row' }),
    rp: h('th', { scope: 'row' }),
    result: h('th', { scope: 'row' }),
  };
  const keys = ['r', 'inverse', 'p', 'rp', 'result'] as const;
  const table = h(
    'table',
    { className: 'sandwich-table' },
    h(
      'tbody',
      {},
      ...keys.map((key) => h('tr', { className: `row-${key}` }, names[key], rows[key], notes[key])),
    ),
  );
  const checkLine = h('p', { className: 'readout-line sandwich-check' });
  const mistake = h('p', { className: 'readout-line bad', hidden: true });

  // ——— Readouts (side) ———
  const movedLine = h('p', { className: 'readout-line moved-point' });
  const lengthLine = h('p', { className: 'readout-line' });
  const scalarLine = h('p', { className: 'readout-line' });

  /** Writes a scalar part that is rounding noise as 0, and says how small it was. */
  const scalarWords = (value: number) =>
    Math.abs(value) < ZERO
      ? t({ pt: 'parte escalar 0', en: 'scalar part 0' })
      : t(
          { pt: 'parte escalar {value} ≠ 0', en: 'scalar part {value} ≠ 0' },
          { value: formatNumber(value, 4) },
        );

  context.controls.append(
    fieldset(
      { pt: 'A rotação r', en: 'The rotation r' },
      paragraph(
        { pt: 'Eixo (normalizado ao confirmar)', en: 'Axis (normalized when committed)' },
        'field-caption',
      ),
      axisFields.element,
      angleSlider.element,
    ),
    fieldset({ pt: 'O ponto v', en: 'The point v' }, pointFields.element),
    fieldset(
      { pt: 'Girar aos poucos', en: 'Turn it gradually' },
      progress.element,
      h('div', { className: 'button-row' }, play.element, wrongOrder.element),
    ),
  );
  context.readouts.append(
    heading({ pt: 'O ponto girado', en: 'The rotated point' }),
    movedLine,
    lengthLine,
    scalarLine,
  );
  context.wide.append(
    h(
      'figure',
      { className: 'formula-panel' },
      heading({
        pt: 'O sanduíche p′ = r p r⁻¹, passo a passo',
        en: 'The sandwich p′ = r p r⁻¹, step by step',
      }),
      table,
      checkLine,
      mistake,
    ),
  );

  return {
    render({ cause, settled, changed }) {
      compute();
      linesStale = true;
      // A commit in a field leaves the field typed in as it is; any other change rewrites it.
      const forceFields = !changed.has('axis') && !changed.has('v');
      axisFields.write(values.axis, 3, forceFields);
      pointFields.write(values.v, 3, forceFields);
      const applied = values.t * values.angle;
      const half = formatAngle(applied / 2);
      const product = values.wrong ? 'r⁻¹ p' : 'r p';
      names.r.textContent = 'r';
      names.inverse.textContent = 'r⁻¹ = r*';
      names.p.textContent = 'p = ⟨0, v⟩';
      names.rp.textContent = product;
      names.result.textContent = values.wrong ? '(r⁻¹ p) r' : '(r p) r⁻¹';
      rows.r.textContent = formatQuaternionPair(r, 4);
      rows.inverse.textContent = formatQuaternionPair(rInverse, 4);
      rows.p.textContent = formatQuaternionPair(p, 4);
      rows.rp.textContent = formatQuaternionPair(rp, 4);
      const clean = Float64Array.from(result);
      if (Math.abs(clean[3] as number) < ZERO) clean[3] = 0;
      rows.result.textContent = formatQuaternionPair(clean, 4);
      notes.r.textContent = t(
        {
          pt: '⟨cos(θ/2), a sin(θ/2)⟩ com θ/2 = {half}',
          en: '⟨cos(θ/2), a sin(θ/2)⟩ with θ/2 = {half}',
        },
        { half },
      );
      notes.inverse.textContent = t({
        pt: 'unitário: a inversa é o conjugado ⟨r₀, −rᵥ⟩',
        en: 'unit: the inverse is the conjugate ⟨r₀, −rᵥ⟩',
      });
      notes.p.textContent = t({
        pt: 'o ponto como quatérnio puro',
        en: 'the point as a pure quaternion',
      });
      notes.rp.textContent = `${scalarWords(rp[3] as number)}: ${t({ pt: 'ainda não é um ponto', en: 'not a point yet' })}`;
      notes.rp.classList.toggle('nonzero', Math.abs(rp[3] as number) >= ZERO);
      notes.result.textContent = `${scalarWords(result[3] as number)}: ${t({ pt: 'de volta a um ponto, v′', en: 'a point again, v′' })}`;
      // Another route to the same point: the rotation matrix of r.
      const viaMatrix = new Float64Array(3);
      const m = mat3FromQuat(new Float64Array(9), values.wrong ? rInverse : r);
      for (let i = 0; i < 3; i++)
        viaMatrix[i] =
          (m[i] as number) * values.v[0] +
          (m[3 + i] as number) * values.v[1] +
          (m[6 + i] as number) * values.v[2];
      const gap = Math.hypot(
        (viaMatrix[0] as number) - (moved[0] as number),
        (viaMatrix[1] as number) - (moved[1] as number),
        (viaMatrix[2] as number) - (moved[2] as number),
      );
      checkLine.textContent = t(
        {
          pt: 'Conferência pela matriz de r: R v = {value}, a {gap} de v′.',
          en: 'Check with r’s matrix: R v = {value}, {gap} away from v′.',
        },
        { value: formatTuple(viaMatrix, 4), gap: gap < 1e-12 ? '< 10⁻¹²' : formatNumber(gap, 3) },
      );
      mistake.hidden = !values.wrong;
      mistake.textContent = t(MISTAKE);

      movedLine.textContent = `v′ = ${formatTuple(moved, 3)}`;
      const before = Math.hypot(...values.v);
      const after = Math.hypot(moved[0] as number, moved[1] as number, moved[2] as number);
      lengthLine.textContent = t(
        {
          pt: '|v| = {before}, |v′| = {after}: o comprimento não muda.',
          en: '|v| = {before}, |v′| = {after}: the length is kept.',
        },
        { before: formatNumber(before, 4), after: formatNumber(after, 4) },
      );
      scalarLine.textContent = t(
        {
          pt: 'Ângulo aplicado: {angle}, eixo a = {axis}',
          en: 'Angle applied: {angle}, axis a = {axis}',
        },
        { angle: formatAngle(applied), axis: formatTuple(values.axis, 3) },
      );
      progress.refresh();
      if (settled && cause === 'state')
        context.announce(`${movedLine.textContent}. ${notes.result.textContent}`);
    },
  };
});
