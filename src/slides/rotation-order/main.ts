/**
 * "Ordem das rotações": the same three turns read about the fixed world axes (extrinsic)
 * or about the axes that move with the body (intrinsic). The animation applies the turns one after
 * another; the world/body switch works at any moment, and the model jumps to the pose the other
 * reading gives at that point. The turn under way is drawn about its axis, labelled; the readouts
 * give the pose now and where each reading ends, and a button shows that the body reading is the
 * world reading of the turns in reverse order.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { mat3FromQuat } from '../../math/quat';
import {
  quatFromSequence,
  reversedSequence,
  sequenceConvention,
  type AxisFrame,
} from '../../math/sequence';
import { type AxisIndex } from '../../math/euler';
import { h } from '../../ui/shell/dom';
import { fieldset, heading } from '../../ui/shell/localized';
import { createTurnStage } from '../../ui/scene/turn-stage';
import {
  currentTurn,
  MODEL_KINDS,
  modelChoice,
  presetRow,
  stepPlayerFor,
  turnCue,
  turnWords,
} from '../../ui/scene/sequence-demo';
import { rotationSequence, type Sequence } from '../../ui/demo/sequence-state';
import { mountDemo } from '../../ui/demo/runtime';
import { t, type Bilingual } from '../../ui/shell/strings';
import { choice, defineState, number } from '../../ui/demo/url-state';
import { FrameSwitch } from '../../ui/widgets/frame-switch';
import { MatrixReadout } from '../../ui/widgets/readouts';
import { SequenceEditor } from '../../ui/widgets/sequence-editor';
import {
  compactAngle,
  ComparisonReadout,
  productNodes,
  SequenceReadout,
} from '../../ui/widgets/sequence-readout';

const STEPS = 3;
const turn = (axis: AxisIndex, degrees: number) => ({ axis, angleInRadians: degToRad(degrees) });
const AIRPLANE: Sequence = [turn(2, 90), turn(1, -30), turn(0, 45)];

const STATE = defineState({
  // A link may hold fewer than three turns: the editor fills the rest, and that is the state.
  s: rotationSequence({ default: AIRPLANE, maxSteps: STEPS, maxDegrees: 360, fill: STEPS }),
  frame: choice(['world', 'body'] as const, 'body'),
  t: number({ min: 0, max: STEPS, default: STEPS, step: 0.01 }),
  model: choice(MODEL_KINDS, 'airplane'),
});

const NAMES: Record<AxisFrame, Bilingual> = {
  body: { pt: 'R_corpo', en: 'R_body' },
  world: { pt: 'R_mundo', en: 'R_world' },
};

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  const view = demo.own(
    createTurnStage(context.stage, {
      label: {
        pt: 'Um modelo girado por três giros seguidos, com os eixos fixos do mundo (linhas finas) e os eixos do próprio corpo (setas); o eixo do giro em curso aparece como uma seta grossa com um anel.',
        en: 'A model turned by three turns in a row, with the fixed world axes (thin lines) and the body’s own axes (arrows); the axis of the turn under way shows as a thick arrow with a ring.',
      },
      positions: [[0, 0, 0]],
      model: values.model,
      camera: {
        azimuth: degToRad(-38),
        elevation: degToRad(24),
        distance: 7.4,
        target: [0, 0, 0],
      },
      reach: 1.7,
      titleHeight: -1.25,
      bodyAxes: true,
      airplaneScale: 1.15,
    }),
  );

  const poseNow = demo.own(new MatrixReadout(3, { showChecks: false }));
  const poseFormula = h('p', { className: 'readout-line formula-line' });
  const poseCaption = h('p', { className: 'readout-caption' });
  const pose = new Float64Array(4);
  const poseMatrix = new Float64Array(9);
  const readings = {
    body: demo.own(new SequenceReadout({ name: NAMES.body, frame: 'body', convention: true })),
    world: demo.own(new SequenceReadout({ name: NAMES.world, frame: 'world', convention: true })),
  };
  const comparison = demo.own(
    new ComparisonReadout([NAMES.body, NAMES.world], {
      same: {
        pt: 'Aqui as duas leituras chegam à mesma pose.',
        en: 'Here both readings reach the same pose.',
      },
      different: {
        pt: 'As duas leituras dos mesmos ângulos terminam em poses diferentes.',
        en: 'The two readings of the same angles end in different poses.',
      },
    }),
  );
  const equivalence = h('p', { className: 'readout-line equivalence-line' });
  const status = h('p', { className: 'step-status' });

  /** The same rotation, read the other way: reversed turns, the other frame. */
  function equivalenceText(): string {
    const steps = values.s;
    const other: AxisFrame = values.frame === 'body' ? 'world' : 'body';
    const angles = (list: Sequence) => list.map((s) => compactAngle(s.angleInRadians)).join('; ');
    // SciPy's name when the turns are a convention; else their letters, in the same case rule.
    const name = (list: Sequence, frame: AxisFrame) => {
      const letters = list.map((s) => 'xyz'[s.axis]).join('');
      return (
        sequenceConvention(list, frame) ?? (frame === 'body' ? letters.toUpperCase() : letters)
      );
    };
    const reversed = reversedSequence(steps);
    return t(
      {
        pt: 'A mesma pose final, lida do outro jeito: {frameA} {a}({anglesA}) = {frameB} {b}({anglesB}), os giros em ordem inversa.',
        en: 'The same final pose, read the other way: {frameA} {a}({anglesA}) = {frameB} {b}({anglesB}), the turns in reverse order.',
      },
      {
        frameA: t(
          values.frame === 'body' ? { pt: 'corpo', en: 'body' } : { pt: 'mundo', en: 'world' },
        ),
        a: name(steps, values.frame),
        anglesA: angles(steps),
        frameB: t(other === 'body' ? { pt: 'corpo', en: 'body' } : { pt: 'mundo', en: 'world' }),
        b: name(reversed, other),
        anglesB: angles(reversed),
      },
    );
  }

  function renderStatus(): void {
    const steps = values.s;
    const p = values.t;
    const index = currentTurn(steps, p);
    const whole = Math.abs(p - Math.round(p)) < 1e-9;
    if (index === null) {
      status.textContent = t({
        pt: 'Fim: os três giros aplicados.',
        en: 'End: all three turns applied.',
      });
    } else if (whole) {
      status.textContent = t(
        {
          pt: '{done} de 3 giros feitos. Próximo: {turn}.',
          en: '{done} of 3 turns done. Next: {turn}.',
        },
        { done: Math.round(p), turn: turnWords(steps, values.frame, index) },
      );
    } else {
      status.textContent = t(
        { pt: 'Giro {k} de 3: {turn}.', en: 'Turn {k} of 3: {turn}.' },
        { k: index + 1, turn: turnWords(steps, values.frame, index) },
      );
    }
  }

  const frames = demo.control(
    'frame',
    (value, input) =>
      new FrameSwitch({ pt: 'Girar em torno dos', en: 'Turn about the' }, value, input),
  );
  const editor = demo.control(
    's',
    (value, input) =>
      new SequenceEditor({
        rows: STEPS,
        allowEmpty: false,
        steps: value,
        maxRadians: degToRad(360),
        rowLabel: (i) => ({ pt: `${i + 1}º giro`, en: `Turn ${i + 1}` }),
        onChange: input,
      }),
  );
  const player = stepPlayerFor(demo, STEPS);

  const reverse = h('button', { type: 'button', className: 'reverse' });
  demo.listen(reverse, 'click', () =>
    demo.set({
      s: reversedSequence(values.s),
      frame: values.frame === 'body' ? 'world' : 'body',
    }),
  );

  const preset = (s: Sequence, frame: AxisFrame) => () => demo.set({ s, frame });
  const presets = presetRow(demo, { pt: 'Exemplos', en: 'Examples' }, [
    {
      label: { pt: 'Avião: guinada, arfagem, rolagem', en: 'Airplane: yaw, pitch, roll' },
      apply: preset(AIRPLANE, 'body'),
    },
    {
      label: { pt: 'Câmera: guinada e arfagem', en: 'Camera: yaw and pitch' },
      apply: preset([turn(2, 60), turn(1, -35), turn(0, 0)], 'body'),
    },
    {
      label: { pt: 'Três giros de 90°', en: 'Three 90° turns' },
      apply: preset([turn(0, 90), turn(1, 90), turn(2, 90)], 'world'),
    },
    {
      label: { pt: 'Euler clássico ZXZ', en: 'Classic Euler ZXZ' },
      apply: preset([turn(2, 45), turn(0, 60), turn(2, 30)], 'body'),
    },
  ]);

  const model = modelChoice(demo, view);

  context.controls.append(
    fieldset(
      { pt: 'Os três giros, na ordem', en: 'The three turns, in order' },
      editor.element,
      presets,
    ),
    fieldset(
      { pt: 'Leitura e animação', en: 'Reading and animation' },
      frames.element,
      player.element,
      status,
      h('div', { className: 'button-row' }, reverse),
    ),
    model.element,
  );
  context.readouts.append(
    heading({ pt: 'A pose agora', en: 'The pose now' }),
    h('div', { className: 'pose-readout' }, poseFormula, poseNow.element, poseCaption),
    heading({ pt: 'Onde cada leitura termina', en: 'Where each reading ends' }),
    h('div', { className: 'reading-pair' }, readings.body.element, readings.world.element),
    comparison.element,
    equivalence,
  );
  return {
    render({ cause, settled }) {
      if (cause !== 'state')
        reverse.textContent = t({
          pt: 'Inverter a ordem e trocar a leitura',
          en: 'Reverse the order and switch the reading',
        });
      const steps = values.s;
      const frame = values.frame;
      quatFromSequence(pose, steps, frame, values.t);
      poseNow.set(mat3FromQuat(poseMatrix, pose));
      poseFormula.replaceChildren(
        h('span', { className: 'readout-name' }, 'R', h('sub', {}, t({ pt: 'agora', en: 'now' }))),
        ' = ',
        ...productNodes(steps, frame, values.t),
      );
      poseCaption.textContent = t(
        frame === 'body'
          ? {
              pt: 'Leitura nos eixos do corpo: cada giro multiplica à direita, R = R₁ R₂ R₃.',
              en: 'Read about the body axes: each turn multiplies on the right, R = R₁ R₂ R₃.',
            }
          : {
              pt: 'Leitura nos eixos do mundo: cada giro multiplica à esquerda, R = R₃ R₂ R₁.',
              en: 'Read about the world axes: each turn multiplies on the left, R = R₃ R₂ R₁.',
            },
      );
      readings.body.set(steps, 'body');
      readings.world.set(steps, 'world');
      readings.body.element.classList.toggle('current-reading', frame === 'body');
      readings.world.element.classList.toggle('current-reading', frame === 'world');
      comparison.set(
        readings.body.matrix,
        readings.world.matrix,
        readings.body.quat,
        readings.world.quat,
      );
      equivalence.textContent = equivalenceText();
      renderStatus();
      const [slot] = view.slots;
      if (slot) {
        slot.orientation.set(pose);
        slot.title = t(
          frame === 'body'
            ? { pt: 'eixos do corpo', en: 'body axes' }
            : { pt: 'eixos do mundo', en: 'world axes' },
        );
        slot.turning = turnCue(steps, frame, values.t);
        view.update();
      }
      if (cause === 'state' && settled)
        context.announce(`${status.textContent} ${comparison.summary()}`);
    },
  };
});
