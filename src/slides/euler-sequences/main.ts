/**
 * "Sequências de Euler": the 12 axis sequences (6 Tait–Bryan, 6 proper Euler), each read
 * intrinsically (about the body's axes) or extrinsically (about the world's): 24 conventions. Two
 * airplanes side by side play the same three angles read both ways, intrinsic 'ABC' (a, b, c) and
 * extrinsic 'cba' (c, b, a): different moves on the way, the same pose at the end.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import type { mat4 } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import type { FrameInfo } from '../../gl/frame';
import { AXIS_COLORS, createAirplane, createArrow, createAxisLines } from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import {
  AXIS_ORDERS,
  EULER_SEQUENCES,
  isIntrinsic,
  isProperEuler,
  oppositeReading,
  quatFromEulerPartial,
  sequenceAxes,
  type AxisIndex,
  type EulerSequence,
} from '../../math/euler';
import { rotationAngleBetween, greatCircleRotation } from '../../math/sphere';
import { mat3FromQuat, rotateVec3 } from '../../math/quat';
import { mountDemo } from '../../ui/demo/runtime';
import { h } from '../../ui/shell/dom';
import { formatAngle } from '../../ui/format/format';
import { actionButton, fieldset, heading } from '../../ui/shell/localized';
import { clearStage, createStage, type StageLabel } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { angle, choice, defineState, number } from '../../ui/demo/url-state';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { progressPlayerFor, progressSliderFor } from '../../ui/widgets/progress-player';
import { prefersReducedMotion } from '../../ui/widgets/controls';
import { MatrixReadout } from '../../ui/widgets/readouts';
import { RadioButtons } from '../../ui/widgets/radio-buttons';

const LETTERS = ['x', 'y', 'z'] as const;
/** How far each airplane stands from the middle, along the camera's right. */
const SPREAD = 1.6;
const AXIS_LENGTH = 1.25;
/** Seconds per elementary rotation when playing. */
const SECONDS_PER_STEP = 1.4;

type Kind = 'intrinsic' | 'extrinsic';
const KINDS = ['intrinsic', 'extrinsic'] as const;
const ORDERS: readonly string[] = AXIS_ORDERS;

const STATE = defineState({
  seq: choice(EULER_SEQUENCES, 'XYZ'),
  a1: angle({ default: degToRad(40), min: -Math.PI, max: Math.PI }),
  a2: angle({ default: degToRad(50), min: -Math.PI, max: Math.PI }),
  a3: angle({ default: degToRad(60), min: -Math.PI, max: Math.PI }),
  t: number({ default: 3, min: 0, max: 3 }),
});

const KIND_TEXT: Record<Kind, Bilingual> = {
  intrinsic: { pt: 'intrínseca (eixos do corpo)', en: 'intrinsic (body axes)' },
  extrinsic: { pt: 'extrínseca (eixos do mundo)', en: 'extrinsic (world axes)' },
};

/** One airplane's reading: a convention and the angles that go with its letters. */
interface Reading {
  readonly seq: EulerSequence;
  readonly angles: readonly [number, number, number];
}

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  /** The reading picked, on the left, and its opposite reading (same rotation), on the right. */
  const readings = (): readonly [Reading, Reading] => {
    const angles = [values.a1, values.a2, values.a3] as const;
    return [
      { seq: values.seq, angles },
      { seq: oppositeReading(values.seq), angles: [angles[2], angles[1], angles[0]] },
    ];
  };
  const poses = [new Float64Array(4), new Float64Array(4)] as const;
  const before = new Float64Array(4);
  /** Per airplane: the axis the current step turns about (world coordinates), or null when done. */
  const turning: ({ axis: AxisIndex; direction: Float64Array } | null)[] = [null, null];
  const centres: [number, number, number][] = [
    [0, 0, 0],
    [0, 0, 0],
  ];

  const updatePoses = () => {
    readings().forEach((reading, i) => {
      const pose = poses[i] as Float64Array;
      quatFromEulerPartial(pose, reading.angles, reading.seq, values.t);
      const step = Math.min(2, Math.floor(values.t));
      if (values.t >= 3) {
        turning[i] = null;
        return;
      }
      const axis = sequenceAxes(reading.seq)[step] as AxisIndex;
      const unit = [0, 0, 0];
      unit[axis] = 1;
      const direction = new Float64Array(unit);
      // Body axes move with the airplane: the axis is where the pose before this step put it.
      if (isIntrinsic(reading.seq)) {
        quatFromEulerPartial(before, reading.angles, reading.seq, step);
        rotateVec3(direction, before, unit);
      }
      turning[i] = { axis, direction };
    });
  };

  const arrowTurn = new Float64Array(4);
  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'Dois aviões lado a lado: à esquerda a convenção escolhida, à direita a leitura oposta dos mesmos ângulos. A seta mostra o eixo da rotação em curso.',
        en: 'Two airplanes side by side: on the left the chosen convention, on the right the opposite reading of the same angles. The arrow shows the axis of the current turn.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          airplane: createGpuMesh(gl, createAirplane()),
          worldAxes: createGpuMesh(gl, createAxisLines(AXIS_LENGTH)),
          arrows: AXIS_COLORS.map((color) =>
            createGpuMesh(
              gl,
              createArrow(2 * AXIS_LENGTH, color, {
                shaftRadius: 0.02,
                headRadius: 0.07,
                headLength: 0.25,
              }),
            ),
          ),
        }),
        (
          gl,
          { renderer, airplane, worldAxes, arrows },
          _frame: FrameInfo,
          viewProjection: mat4,
        ) => {
          clearStage(gl);
          placeCentres();
          renderer.begin(viewProjection);
          poses.forEach((pose, i) => {
            const centre = centres[i] as [number, number, number];
            renderer.draw(airplane, pose, centre, 0.9);
            const turn = turning[i];
            if (!turn) return;
            // The arrow runs through the airplane along the axis being turned about.
            greatCircleRotation(arrowTurn, [0, 0, 1], turn.direction);
            const d = turn.direction;
            const tail: [number, number, number] = [
              centre[0] - AXIS_LENGTH * (d[0] as number),
              centre[1] - AXIS_LENGTH * (d[1] as number),
              centre[2] - AXIS_LENGTH * (d[2] as number),
            ];
            renderer.draw(arrows[turn.axis] as GpuMesh, arrowTurn, tail);
          });
          renderer.begin(viewProjection, { ambient: 0.6 });
          for (const centre of centres) renderer.draw(worldAxes, [0, 0, 0, 1], centre);
        },
      ),
      { azimuth: degToRad(-65), elevation: degToRad(20), distance: 7.6, target: [0, 0, 0] },
    ),
  );
  /** The two airplanes stand along the camera's right, so they stay side by side as it orbits. */
  function placeCentres(): void {
    const azimuth = stage?.camera.azimuth ?? 0;
    const right = [-Math.sin(azimuth), Math.cos(azimuth)] as const;
    centres[0] = [-SPREAD * right[0], -SPREAD * right[1], 0];
    centres[1] = [SPREAD * right[0], SPREAD * right[1], 0];
  }
  const panelLabel = (i: number): StageLabel => ({
    text: readings()[i]?.seq ?? '',
    className: 'panel-label',
    at: () => {
      const c = centres[i] as [number, number, number];
      return [c[0], c[1], c[2] + 1.75];
    },
  });
  const worldLabels = (i: number): StageLabel[] =>
    LETTERS.map((letter, k) => ({
      text: letter,
      className: `axis-${letter} faint`,
      at: () => {
        const c = centres[i] as [number, number, number];
        const reach = AXIS_LENGTH * 1.12;
        return [
          c[0] + (k === 0 ? reach : 0),
          c[1] + (k === 1 ? reach : 0),
          c[2] + (k === 2 ? reach : 0),
        ];
      },
    }));
  let labelled = '';
  /** The labels name the conventions: rebuilt only when the convention changes. */
  const setLabels = () => {
    if (labelled === values.seq) return;
    labelled = values.seq;
    stage?.setLabels([panelLabel(0), panelLabel(1), ...worldLabels(0), ...worldLabels(1)]);
  };

  // ——— Controls ———
  const axisOrder = (seq: EulerSequence) => seq.toUpperCase();
  const kindOf = (seq: EulerSequence): Kind => (isIntrinsic(seq) ? 'intrinsic' : 'extrinsic');
  const compose = (order: string, kind: Kind) =>
    (kind === 'intrinsic' ? order : order.toLowerCase()) as EulerSequence;
  /** The axis orders of one family (proper Euler or Tait–Bryan), as a group of radio buttons. */
  const orderGroup = (label: Bilingual, proper: boolean) => ({
    label,
    options: ORDERS.filter((o) => isProperEuler(o as EulerSequence) === proper).map((o) => ({
      value: o,
      label: o,
    })),
  });
  const orders = demo.own(
    new RadioButtons<string>(
      { pt: 'Sequência de eixos', en: 'Axis sequence' },
      [
        orderGroup(
          { pt: 'Tait–Bryan: três eixos diferentes', en: 'Tait–Bryan: three different axes' },
          false,
        ),
        orderGroup(
          {
            pt: 'Euler próprias: o primeiro eixo se repete no fim',
            en: 'Proper Euler: the first axis comes back last',
          },
          true,
        ),
      ],
      axisOrder(values.seq),
      (order) => pick(compose(order, kindOf(values.seq))),
    ),
  );
  const kinds = demo.own(
    new RadioButtons<Kind>(
      { pt: 'Leitura', en: 'Reading' },
      [
        {
          label: {
            pt: 'maiúsculas: intrínseca, minúsculas: extrínseca',
            en: 'upper case: intrinsic, lower case: extrinsic',
          },
          options: KINDS.map((kind) => ({ value: kind, label: KIND_TEXT[kind] })),
        },
      ],
      kindOf(values.seq),
      (kind) => pick(compose(axisOrder(values.seq), kind)),
    ),
  );
  const convention = h('p', { className: 'readout-line convention-name' });
  const pick = (seq: EulerSequence) => demo.set({ seq });

  const sliders = (['a1', 'a2', 'a3'] as const).map((key) =>
    angleSliderFor(demo, key, { label: { pt: '', en: '' } }),
  );

  const stepWords = (value: number): string => {
    if (value >= 3) return t({ pt: 'fim: as três rotações', en: 'end: all three turns' });
    if (value <= 0) return t({ pt: 'início: nenhuma rotação', en: 'start: no turn yet' });
    const step = Math.floor(value) + 1;
    const percent = Math.round((value - Math.floor(value)) * 100);
    return t(
      { pt: 'rotação {step} de 3, {percent} %', en: 'turn {step} of 3, {percent}%' },
      { step: String(step), percent: String(percent) },
    );
  };
  const play = progressPlayerFor(demo, 't', { seconds: 3 * SECONDS_PER_STEP });
  const progress = progressSliderFor(demo, 't', play, {
    label: { pt: 'Andamento das três rotações', en: 'Progress through the three turns' },
    step: 0.01,
    describe: stepWords,
  });
  const stepButton = (text: Bilingual, target: () => number) =>
    actionButton(text, () => {
      play.stop();
      demo.set({ t: target() });
    });
  const back = stepButton({ pt: '◀ Rotação anterior', en: '◀ Previous turn' }, () =>
    Math.max(0, Math.ceil(values.t) - 1),
  );
  const forward = stepButton({ pt: 'Próxima rotação ▶', en: 'Next turn ▶' }, () =>
    Math.min(3, Math.floor(values.t) + 1),
  );

  // ——— Readouts ———
  const columns = readings().map(() => ({
    title: h('h3', { className: 'reading-title' }),
    steps: h('ol', { className: 'reading-steps' }),
  }));
  const matrices = [demo.own(new MatrixReadout(3)), demo.own(new MatrixReadout(3))];
  const distance = h('p', { className: 'readout-line reading-distance' });

  context.controls.append(
    orders.element,
    kinds.element,
    convention,
    fieldset({ pt: 'Os três ângulos', en: 'The three angles' }, ...sliders.map((s) => s.element)),
    fieldset(
      { pt: 'Animação', en: 'Animation' },
      progress.element,
      h('div', { className: 'button-row' }, back, play.element, forward),
    ),
  );
  context.readouts.append(heading({ pt: 'As duas leituras', en: 'The two readings' }), distance);
  // Left and right under the stage, as the airplanes stand.
  context.wide.append(
    h(
      'div',
      { className: 'readings' },
      ...columns.map((column, i) =>
        h(
          'section',
          { className: 'reading' },
          column.title,
          column.steps,
          (matrices[i] as MatrixReadout).element,
        ),
      ),
    ),
  );
  // Nothing moves by itself for a reader who asked for less motion; otherwise play once on arrival
  // only if the link asked to start from the beginning.
  if (values.t === 0 && !prefersReducedMotion()) play.start();
  return {
    render({ cause, settled }) {
      updatePoses();
      const pair = readings();
      convention.textContent = t(
        { pt: 'Convenção {seq}: {kind}', en: 'Convention {seq}: {kind}' },
        { seq: values.seq, kind: t(KIND_TEXT[kindOf(values.seq)]) },
      );
      const letters = values.seq.split('');
      sliders.forEach((slider, i) => {
        const letter = letters[i] as string;
        slider.setLabel(
          {
            pt: `${'αβγ'[i] as string}: ${i + 1}ª rotação, em torno de ${letter}`,
            en: `${'αβγ'[i] as string}: turn ${i + 1}, about ${letter}`,
          },
          letter.toLowerCase() as 'x' | 'y' | 'z',
        );
      });
      const current = values.t >= 3 ? -1 : Math.floor(values.t);
      pair.forEach((reading, i) => {
        const column = columns[i];
        if (!column) return;
        const names = i === 0 ? ['α', 'β', 'γ'] : ['γ', 'β', 'α'];
        const side = t(i === 0 ? { pt: 'Esquerda', en: 'Left' } : { pt: 'Direita', en: 'Right' });
        column.title.textContent = `${side}: ${reading.seq} (${names.join(', ')}), ${t(KIND_TEXT[kindOf(reading.seq)])}`;
        const intrinsic = isIntrinsic(reading.seq);
        column.steps.replaceChildren(
          ...reading.seq.split('').map((letter, k) => {
            const item = h(
              'li',
              { className: k === current ? 'current' : k < current || current < 0 ? 'done' : '' },
              t(
                intrinsic
                  ? {
                      pt: '{name} = {angle} em torno do {letter} do corpo',
                      en: '{name} = {angle} about the body’s {letter}',
                    }
                  : {
                      pt: '{name} = {angle} em torno do {letter} do mundo',
                      en: '{name} = {angle} about the world’s {letter}',
                    },
                {
                  name: names[k] as string,
                  angle: formatAngle(reading.angles[k] as number),
                  letter: letter.toLowerCase(),
                },
              ),
            );
            if (k === current) item.setAttribute('aria-current', 'step');
            return item;
          }),
        );
        matrices[i]?.set(mat3FromQuat(new Float64Array(9), poses[i] as Float64Array));
      });
      const apart = rotationAngleBetween(poses[0], poses[1]);
      distance.classList.toggle('same', apart < 1e-9);
      distance.textContent =
        apart < 1e-9
          ? t({
              pt: 'Mesma orientação: as duas leituras chegaram ao mesmo lugar.',
              en: 'Same orientation: both readings have arrived at the same place.',
            })
          : t(
              {
                pt: 'Por enquanto as poses diferem por uma rotação de {angle}.',
                en: 'For now the poses differ by a rotation of {angle}.',
              },
              { angle: formatAngle(apart) },
            );
      progress.refresh();
      setLabels();
      // Said once the values settle after a change (not at the start, nor for a language switch).
      if (settled && cause === 'state')
        context.announce(`${convention.textContent}. ${distance.textContent}`);
    },
  };
});
