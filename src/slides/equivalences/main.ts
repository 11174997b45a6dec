/**
 * "Equivalências": Ry(180°)Rx(180°) = Rz(180°). Two sequences of turns side by side, each
 * read about the world's axes or the body's, animated together so that both end at the same time;
 * their matrices, quaternions and ‖A − B‖ say whether they reach the same orientation.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { quatFromSequence, type AxisFrame } from '../../math/sequence';
import { type AxisIndex } from '../../math/euler';
import { h } from '../../ui/shell/dom';
import { fieldset, heading, legend } from '../../ui/shell/localized';
import { createTurnStage, sideBySide } from '../../ui/scene/turn-stage';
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
import { t } from '../../ui/shell/strings';
import { choice, defineState, number } from '../../ui/demo/url-state';
import { FrameSwitch } from '../../ui/widgets/frame-switch';
import { SequenceEditor } from '../../ui/widgets/sequence-editor';
import {
  ComparisonReadout,
  sequenceProductText,
  SequenceReadout,
} from '../../ui/widgets/sequence-readout';

const MAX_DEGREES = 360;
const ROWS = 3;
const AZIMUTH = degToRad(32);
const FRAMES = ['world', 'body'] as const;

const turn = (axis: AxisIndex, degrees: number) => ({ axis, angleInRadians: degToRad(degrees) });
const x = (d: number) => turn(0, d);
const y = (d: number) => turn(1, d);
const z = (d: number) => turn(2, d);

const STATE = defineState({
  A: rotationSequence({ default: [x(180), y(180)], maxSteps: ROWS, maxDegrees: MAX_DEGREES }),
  fa: choice(FRAMES, 'world'),
  B: rotationSequence({ default: [z(180)], maxSteps: ROWS, maxDegrees: MAX_DEGREES }),
  fb: choice(FRAMES, 'world'),
  t: number({ min: 0, max: ROWS, default: ROWS, step: 0.01 }),
  model: choice(MODEL_KINDS, 'cube'),
});

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  /** Both sides play in the same time: the longer one a turn per step, the other stretched. */
  const stepCount = () => Math.max(1, values.A.length, values.B.length);
  const local = (steps: Sequence) => (Math.min(values.t, stepCount()) * steps.length) / stepCount();

  const [left, right] = sideBySide(3.4, AZIMUTH);
  const view = demo.own(
    createTurnStage(context.stage, {
      label: {
        pt: 'Dois modelos iguais lado a lado: à esquerda a sequência A, à direita a sequência B, girando ao mesmo tempo.',
        en: 'Two identical models side by side: sequence A on the left, sequence B on the right, turning at the same time.',
      },
      positions: [left, right],
      model: values.model,
      camera: { azimuth: AZIMUTH, elevation: degToRad(20), distance: 7.6, target: [0, 0, 0.2] },
      reach: 1.25,
    }),
  );

  const readout = (name: string, frame: AxisFrame) =>
    demo.own(new SequenceReadout({ name, frame, quaternion: true, convention: true }));
  const readoutA = readout('A', values.fa);
  const readoutB = readout('B', values.fb);
  const comparison = demo.own(
    new ComparisonReadout(['A', 'B'], {
      same: {
        pt: 'Mesma orientação: as duas sequências são equivalentes.',
        en: 'Same orientation: the two sequences are equivalent.',
      },
      different: { pt: 'Orientações diferentes.', en: 'Different orientations.' },
    }),
  );
  const status = h('p', { className: 'step-status' });

  function sideWords(name: string, steps: Sequence, frame: AxisFrame): string {
    if (steps.length === 0)
      return t(
        { pt: '{n} não tem giros (é a identidade)', en: '{n} has no turns (the identity)' },
        { n: name },
      );
    const index = currentTurn(steps, local(steps));
    if (index === null) return t({ pt: '{n} terminou', en: '{n} is done' }, { n: name });
    return t(
      { pt: '{n} gira {turn}', en: '{n} turns {turn}' },
      { n: name, turn: turnWords(steps, frame, index) },
    );
  }

  const player = stepPlayerFor(demo, stepCount());

  // A sequence shown at its end stays at the end when a turn is added or taken away.
  let shownSteps = stepCount();
  const change = (partial: Partial<typeof values>, from?: object) => {
    const { t = values.t, ...sequences } = partial;
    const atEnd = t >= shownSteps - 1e-9;
    demo.set(sequences, { from });
    shownSteps = stepCount();
    player.setSteps(shownSteps);
    // While it plays the player keeps its own progress (only clamped to the new end).
    demo.set(
      { t: atEnd ? shownSteps : Math.min(t, shownSteps) },
      { from: player.isPlaying ? player : undefined },
    );
  };

  const side = (name: 'A' | 'B') => {
    const key = name === 'A' ? 'fa' : 'fb';
    const frames: FrameSwitch = demo.bind(
      key,
      new FrameSwitch(
        { pt: 'Ler os giros nos', en: 'Read the turns about the' },
        values[key],
        (frame) => change({ [key]: frame }, frames),
      ),
    );
    const editor: SequenceEditor = demo.bind(
      name,
      new SequenceEditor({
        rows: ROWS,
        allowEmpty: true,
        steps: values[name],
        maxRadians: degToRad(MAX_DEGREES),
        rowLabel: (i) => ({ pt: `${name}, ${i + 1}º giro`, en: `${name}, turn ${i + 1}` }),
        onChange: (steps) => change({ [name]: steps }, editor),
      }),
    );
    return { frames, editor };
  };
  const sideA = side('A');
  const sideB = side('B');

  // t: the end, once clamped to the new sequences.
  const preset = (A: Sequence, fa: AxisFrame, B: Sequence, fb: AxisFrame) => () =>
    change({ A, fa, B, fb, t: ROWS });
  const presets = presetRow(demo, { pt: 'Exemplos', en: 'Examples' }, [
    {
      label: {
        pt: 'Ry(180°)·Rx(180°) = Rz(180°): o da aula',
        en: 'Ry(180°)·Rx(180°) = Rz(180°): the lecture’s',
      },
      apply: preset([x(180), y(180)], 'world', [z(180)], 'world'),
    },
    {
      label: { pt: 'Intrínseca XYZ = extrínseca zyx', en: 'Intrinsic XYZ = extrinsic zyx' },
      apply: preset([x(30), y(45), z(60)], 'body', [z(60), y(45), x(30)], 'world'),
    },
    {
      label: 'Rx(90°)·Ry(90°) = Rz(90°)·Rx(90°)',
      apply: preset([y(90), x(90)], 'world', [x(90), z(90)], 'world'),
    },
    {
      label: { pt: 'Três meias-voltas = I', en: 'Three half-turns = I' },
      apply: preset([x(180), y(180), z(180)], 'world', [], 'world'),
    },
    {
      label: { pt: 'Dois ternos de ângulos ZYX', en: 'Two ZYX angle triples' },
      apply: preset([z(30), y(20), x(10)], 'body', [z(-150), y(160), x(-170)], 'body'),
    },
  ]);

  const model = modelChoice(demo, view);

  const sideFieldset = (name: 'A' | 'B', parts: ReturnType<typeof side>) =>
    h(
      'fieldset',
      { className: 'sequence-side' },
      legend(
        name === 'A'
          ? { pt: 'Sequência A (à esquerda)', en: 'Sequence A (left)' }
          : { pt: 'Sequência B (à direita)', en: 'Sequence B (right)' },
      ),
      parts.frames.element,
      parts.editor.element,
    );
  context.controls.append(
    sideFieldset('A', sideA),
    sideFieldset('B', sideB),
    presets,
    fieldset({ pt: 'Animação', en: 'Animation' }, player.element, status),
    model.element,
  );
  context.readouts.append(
    heading({ pt: 'As duas orientações', en: 'The two orientations' }),
    readoutA.element,
    readoutB.element,
    comparison.element,
  );
  return {
    render({ cause, settled }) {
      const { A, B, fa, fb } = values;
      readoutA.set(A, fa, local(A));
      readoutB.set(B, fb, local(B));
      comparison.set(readoutA.matrix, readoutB.matrix, readoutA.quat, readoutB.quat);
      status.textContent =
        values.t >= stepCount() - 1e-9
          ? t({
              pt: 'Fim: as duas sequências chegaram ao fim ao mesmo tempo.',
              en: 'End: both sequences have finished, at the same time.',
            })
          : `${sideWords('A', A, fa)}; ${sideWords('B', B, fb)}.`;
      const [slotA, slotB] = view.slots;
      if (slotA && slotB) {
        quatFromSequence(slotA.orientation, A, fa, local(A));
        quatFromSequence(slotB.orientation, B, fb, local(B));
        slotA.title = `A = ${sequenceProductText(A, fa)}`;
        slotB.title = `B = ${sequenceProductText(B, fb)}`;
        slotA.turning = turnCue(A, fa, local(A));
        slotB.turning = turnCue(B, fb, local(B));
        view.update();
      }
      if (cause === 'state' && settled) context.announce(comparison.summary());
    },
  };
});
