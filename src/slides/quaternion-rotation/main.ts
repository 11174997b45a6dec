/**
 * "Quatérnios unitários como rotações": a rotation by θ about a unit axis a is
 * q = ⟨cos θ/2, a sin θ/2⟩, unit because a is. Two rotations compose by the product, q = q2 q1
 * applying q1 first. The reader picks two axes on a glass sphere (drag, or longitude and latitude)
 * and two angles, watches the airplane make the two turns in order, and swaps the order: q1 q2 is
 * the same quaternion when the axes lie on one line or a turn is null, the opposite quaternion (the
 * same rotation) for half turns about perpendicular axes, and another rotation otherwise.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import { createAirplane, createArrow, createAxisLines } from '../../gl/geometry';
import type { FrameInfo } from '../../gl/frame';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import type { mat4 } from 'gl-matrix';
import { axisAngleFromQuat, hamilton, quatFromAxisAngle, quatLength } from '../../math/quat';
import { greatCircleRotation, rotationAngleBetween } from '../../math/sphere';
import { mountDemo } from '../../ui/demo/runtime';
import { h } from '../../ui/shell/dom';
import { formatAngle, formatNumber } from '../../ui/format/format';
import { actionButton, fieldset, heading, paragraph } from '../../ui/shell/localized';
import { progressPlayerFor, progressSliderFor } from '../../ui/widgets/progress-player';
import { formatQuaternion, formatVector } from '../../ui/format/quaternion-text';
import { directionAt, spherePickerFor, spherePointFor } from '../../ui/pointer/sphere-picker';
import {
  drawTranslucent,
  GlassSphere,
  HANDLE_COLORS,
  Marker,
  scaled,
} from '../../ui/scene/sphere-scene';
import { axisLabels, clearStage, createStage, type StageLabel } from '../../ui/scene/stage';
import { t } from '../../ui/shell/strings';
import { angle, boolean, choice, defineState, number } from '../../ui/demo/url-state';
import { angleSliderFor, type AngleSlider } from '../../ui/widgets/angle-slider';
import { toggleFor } from '../../ui/widgets/controls';
import { QuaternionReadout } from '../../ui/widgets/readouts';
import { compareOrders } from './commute';

const RADIUS = 1.5;
const TURN = 2 * Math.PI;
/** Seconds for both turns. */
const SECONDS = 3;
const ORDERS = ['21', '12'] as const;
type Order = (typeof ORDERS)[number];

const STATE = defineState({
  lon1: angle({ default: 0, min: -Math.PI, max: Math.PI }),
  lat1: angle({ default: 0, min: -Math.PI / 2, max: Math.PI / 2 }),
  th1: angle({ default: degToRad(90), min: -TURN, max: TURN }),
  lon2: angle({ default: degToRad(90), min: -Math.PI, max: Math.PI }),
  lat2: angle({ default: 0, min: -Math.PI / 2, max: Math.PI / 2 }),
  th2: angle({ default: degToRad(90), min: -TURN, max: TURN }),
  // '21': q = q2 q1 (q1 first); '12': q = q1 q2 (q2 first).
  order: choice(ORDERS, '21'),
  t: number({ default: 2, min: 0, max: 2, step: 0.001 }),
  ghost: boolean({ default: true }),
});

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  // ——— The rotations, from the state ———
  const axes = [new Float64Array(3), new Float64Array(3)] as const;
  const q1 = new Float64Array(4),
    q2 = new Float64Array(4);
  const q21 = new Float64Array(4),
    q12 = new Float64Array(4);
  const pose = new Float64Array(4);
  const step = new Float64Array(4);
  const update = () => {
    axes[0].set(directionAt(values.lon1, values.lat1));
    axes[1].set(directionAt(values.lon2, values.lat2));
    quatFromAxisAngle(q1, axes[0], values.th1);
    quatFromAxisAngle(q2, axes[1], values.th2);
    hamilton(q21, q2, q1);
    hamilton(q12, q1, q2);
    // Part of the way: the first turn of the chosen order, then the second after it.
    const [first, second] = values.order === '21' ? [0, 1] : [1, 0];
    const angles = [values.th1, values.th2];
    const done = values.order === '21' ? q1 : q2;
    if (values.t <= 1) {
      quatFromAxisAngle(pose, axes[first] as Float64Array, values.t * (angles[first] as number));
    } else {
      quatFromAxisAngle(
        step,
        axes[second] as Float64Array,
        (values.t - 1) * (angles[second] as number),
      );
      hamilton(pose, step, done);
    }
  };

  // ——— The scene ———
  const arrowTurn = new Float64Array(4);
  const other = () => (values.order === '21' ? q12 : q21);
  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'Uma esfera de vidro com os eixos a₁ e a₂ das duas rotações e, no centro, o avião fazendo as duas rotações na ordem escolhida; em transparência, o resultado na outra ordem.',
        en: 'A glass sphere with the axes a₁ and a₂ of the two rotations and, at the centre, the airplane making both turns in the chosen order; faint, the result in the other order.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          glass: new GlassSphere(RADIUS).setup(gl),
          markers: HANDLE_COLORS.map((color) => new Marker(color).setup(gl)),
          airplane: createGpuMesh(gl, createAirplane()),
          worldAxes: createGpuMesh(gl, createAxisLines(RADIUS + 0.2)),
          arrows: HANDLE_COLORS.map((color) =>
            createGpuMesh(
              gl,
              createArrow(RADIUS + 0.5, color, {
                shaftRadius: 0.022,
                headRadius: 0.075,
                headLength: 0.26,
              }),
            ),
          ),
        }),
        (
          gl,
          { renderer, glass, markers, airplane, worldAxes, arrows },
          _frame: FrameInfo,
          viewProjection: mat4,
        ) => {
          clearStage(gl);
          renderer.begin(viewProjection);
          renderer.draw(airplane, pose, [0, 0, 0], 0.62);
          axes.forEach((axis, i) => {
            markers[i]?.draw(renderer, scaled(axis, RADIUS));
            // The axis from the centre out through its point: the direction a turn is measured by.
            greatCircleRotation(arrowTurn, [0, 0, 1], axis);
            renderer.draw(arrows[i] as GpuMesh, arrowTurn);
          });
          renderer.begin(viewProjection, { ambient: 0.6 });
          renderer.draw(worldAxes);
          glass.drawGrid(renderer);
          if (values.ghost) {
            renderer.begin(viewProjection);
            drawTranslucent(gl, 0.3, () => renderer.draw(airplane, other(), [0, 0, 0], 0.62));
          }
          glass.drawShell(gl, renderer);
        },
      ),
      { azimuth: degToRad(-35), elevation: degToRad(22), distance: 7.3, target: [0, 0, 0] },
    ),
  );
  const labels: StageLabel[] = [
    ...axisLabels(RADIUS + 0.2).map((l) => ({ ...l, className: `${l.className} faint` })),
    ...axes.map((axis, i) => ({
      text: i === 0 ? 'a₁' : 'a₂',
      className: i === 0 ? 'handle-a' : 'handle-b',
      at: () => scaled(axis, RADIUS),
    })),
  ];
  stage?.setLabels(labels);

  // ——— Controls ———
  const angleSliders = [
    angleSliderFor(demo, 'th1', { label: { pt: 'θ₁: ângulo', en: 'θ₁: angle' } }),
    angleSliderFor(demo, 'th2', { label: { pt: 'θ₂: ângulo', en: 'θ₂: angle' } }),
  ];
  const axisKeys = [
    ['lon1', 'lat1'],
    ['lon2', 'lat2'],
  ] as const;
  const points = axisKeys.map((keys, i) => {
    const n = i === 0 ? '₁' : '₂';
    return spherePointFor(
      demo,
      keys,
      { pt: `a${n}`, en: `a${n}` },
      {
        title: {
          pt: `Rotação q${n}: eixo a${n} e ângulo`,
          en: `Rotation q${n}: axis a${n} and angle`,
        },
        extra: [(angleSliders[i] as AngleSlider).element],
      },
    );
  });
  spherePickerFor(
    demo,
    stage,
    RADIUS,
    axisKeys.map((keys, i) => ({ keys, direction: () => axes[i] as Float64Array })),
  );

  const swap = h('button', { type: 'button' });
  demo.listen(swap, 'click', () => demo.set({ order: values.order === '21' ? '12' : '21' }));
  const sameAxis = actionButton({ pt: 'a₂ = a₁ (mesmo eixo)', en: 'a₂ = a₁ (same axis)' }, () =>
    demo.set({ lon2: values.lon1, lat2: values.lat1 }),
  );
  // The case where the orders give opposite quaternions: i j = k = −j i.
  const halfTurns = actionButton(
    { pt: 'Meias-voltas em x e em y', en: 'Half turns about x and y' },
    () => demo.set({ th1: Math.PI, th2: Math.PI, lon1: 0, lat1: 0, lon2: degToRad(90), lat2: 0 }),
  );
  const ghost = toggleFor(demo, 'ghost', {
    pt: 'Mostrar a outra ordem (transparente)',
    en: 'Show the other order (faint)',
  });
  const firstName = () => (values.order === '21' ? 'q₁' : 'q₂');
  const secondName = () => (values.order === '21' ? 'q₂' : 'q₁');
  const play = progressPlayerFor(demo, 't', { seconds: SECONDS });
  const progress = progressSliderFor(demo, 't', play, {
    label: { pt: 'As duas rotações, em ordem', en: 'The two turns, in order' },
    step: 0.01,
    describe: (value) =>
      value <= 0
        ? t({ pt: 'início', en: 'start' })
        : value < 1
          ? t(
              { pt: '{q}: {percent} %', en: '{q}: {percent}%' },
              { q: firstName(), percent: String(Math.round(value * 100)) },
            )
          : value < 2
            ? t(
                { pt: '{a} feito; {q}: {percent} %', en: '{a} done; {q}: {percent}%' },
                {
                  a: firstName(),
                  q: secondName(),
                  percent: String(Math.round((value - 1) * 100)),
                },
              )
            : t({ pt: 'as duas feitas', en: 'both done' }),
  });

  // ——— Readouts ———
  const readouts = [demo.own(new QuaternionReadout(4)), demo.own(new QuaternionReadout(4))];
  const formulas = [h('p', { className: 'readout-line' }), h('p', { className: 'readout-line' })];
  const units = h('p', { className: 'readout-line' });
  const composites = {
    '21': {
      title: h('h3', { className: 'reading-title' }),
      line: h('p', { className: 'readout-line composite' }),
    },
    '12': {
      title: h('h3', { className: 'reading-title' }),
      line: h('p', { className: 'readout-line composite' }),
    },
  } satisfies Record<Order, { title: HTMLElement; line: HTMLElement }>;
  const verdict = h('p', { className: 'readout-line big-readout order-verdict' });

  context.controls.append(
    ...points.map((p) => p.element),
    h('div', { className: 'button-row' }, swap, sameAxis, halfTurns),
    fieldset(
      { pt: 'Passo a passo', en: 'Step by step' },
      progress.element,
      h('div', { className: 'button-row' }, play.element, ghost.element),
    ),
  );
  context.readouts.append(
    heading({ pt: 'As duas rotações', en: 'The two rotations' }),
    formulas[0] as HTMLElement,
    (readouts[0] as QuaternionReadout).element,
    formulas[1] as HTMLElement,
    (readouts[1] as QuaternionReadout).element,
    units,
    heading({ pt: 'As duas composições', en: 'The two compositions' }),
    composites['21'].title,
    composites['21'].line,
    composites['12'].title,
    composites['12'].line,
    verdict,
  );
  context.stage.append(
    paragraph(
      {
        pt: 'Arraste a₁ ou a₂ sobre a esfera (ou use os controles); arrastando fora deles, a câmera gira.',
        en: 'Drag a₁ or a₂ over the sphere (or use the controls); dragging elsewhere orbits the camera.',
      },
      'stage-hint',
    ),
  );

  return {
    render({ settled }) {
      update();
      const thetas = [values.th1, values.th2];
      [q1, q2].forEach((q, i) => {
        readouts[i]?.set(q);
        const n = i === 0 ? '₁' : '₂';
        const half = formatAngle((thetas[i] as number) / 2);
        (formulas[i] as HTMLElement).textContent =
          `q${n} = ⟨cos ${half}, a${n} sin ${half}⟩, a${n} = ${formatVector(axes[i] as Float64Array)}`;
      });
      units.textContent = t(
        {
          pt: '|q₁| = {a}, |q₂| = {b}: eixos unitários dão quatérnios unitários.',
          en: '|q₁| = {a}, |q₂| = {b}: unit axes give unit quaternions.',
        },
        { a: formatNumber(quatLength(q1), 4), b: formatNumber(quatLength(q2), 4) },
      );
      const describe = (q: Float64Array) => {
        const axis = new Float64Array(3);
        const angleValue = axisAngleFromQuat(axis, q);
        // A half turn about a is one about −a: both signs of q, rounded either side of q₀ = 0, name
        // the axis whose first clear component is positive, so that q and −q read alike.
        if (Math.PI - angleValue < 1e-9 && (axis.find((c) => Math.abs(c) > 1e-9) ?? 1) < 0) {
          for (let i = 0; i < 3; i++) axis[i] = -(axis[i] as number);
        }
        return t(
          { pt: '{q}: {angle} em torno de {axis}', en: '{q}: {angle} about {axis}' },
          { q: formatQuaternion(q, 4), angle: formatAngle(angleValue), axis: formatVector(axis) },
        );
      };
      for (const order of ORDERS) {
        const chosen = values.order === order;
        const { title, line } = composites[order];
        title.textContent =
          t(
            order === '21'
              ? { pt: 'q₂q₁: primeiro q₁, depois q₂', en: 'q₂q₁: first q₁, then q₂' }
              : { pt: 'q₁q₂: primeiro q₂, depois q₁', en: 'q₁q₂: first q₂, then q₁' },
          ) + (chosen ? t({ pt: ' (no avião)', en: ' (on the airplane)' }) : '');
        title.classList.toggle('chosen', chosen);
        line.textContent = describe(order === '21' ? q21 : q12);
        line.classList.toggle('chosen', chosen);
      }
      const comparison = compareOrders(q1, q2);
      verdict.classList.toggle('same', comparison.kind !== 'different');
      verdict.textContent = t(
        comparison.kind === 'equal'
          ? comparison.reason === 'same-axis'
            ? {
                pt: 'q₂q₁ = q₁q₂: nesta escolha a ordem não importa. Os eixos estão na mesma reta (a₂ = ±a₁): as partes vetoriais são paralelas, v₁ × v₂ = 0.',
                en: 'q₂q₁ = q₁q₂: here the order does not matter. The axes lie on one line (a₂ = ±a₁): the vector parts are parallel, v₁ × v₂ = 0.',
              }
            : {
                pt: 'q₂q₁ = q₁q₂: nesta escolha a ordem não importa. Um dos giros é nulo (0° ou 360°, q = ±1), e ±1 comuta com qualquer quatérnio.',
                en: 'q₂q₁ = q₁q₂: here the order does not matter. One of the turns is none (0° or 360°, q = ±1), and ±1 commutes with every quaternion.',
              }
          : comparison.kind === 'opposite'
            ? {
                pt: 'q₂q₁ = −q₁q₂: quatérnios opostos, a mesma rotação. São duas meias-voltas em torno de eixos perpendiculares: o avião não vê a ordem, o sinal do quatérnio vê.',
                en: 'q₂q₁ = −q₁q₂: opposite quaternions, the same rotation. These are two half turns about perpendicular axes: the airplane does not see the order, the quaternion’s sign does.',
              }
            : {
                pt: 'q₂q₁ ≠ ±q₁q₂: rotações diferentes; as duas ordens diferem por uma rotação de {angle}.',
                en: 'q₂q₁ ≠ ±q₁q₂: different rotations; the two orders differ by a rotation of {angle}.',
              },
        { angle: formatAngle(rotationAngleBetween(q21, q12)) },
      );
      swap.textContent = t(
        values.order === '21'
          ? { pt: 'Trocar a ordem: q₁q₂', en: 'Swap the order: q₁q₂' }
          : { pt: 'Trocar a ordem: q₂q₁', en: 'Swap the order: q₂q₁' },
      );
      progress.refresh();
      if (settled) context.announce(verdict.textContent);
    },
  };
});
