/**
 * "Comutatividade": Rx(90°)Ry(90°) ≠ Ry(90°)Rx(90°). Two copies of one model side by side:
 * A = P·Q turns by Q first, then by P; B = Q·P the other way round, each turn about the world's
 * axes, step by step. The readouts give both products (the true ones: the lecture printed Rx(90°)
 * and Ry(90°) as the results, erratum 2) and ‖A − B‖; the reader picks other axes and angles.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { quatFromSequence } from '../../math/sequence';
import { type AxisIndex } from '../../math/euler';
import { h } from '../../ui/shell/dom';
import { fieldset, heading, paragraph } from '../../ui/shell/localized';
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
import type { Sequence } from '../../ui/demo/sequence-state';
import { mountDemo } from '../../ui/demo/runtime';
import { t, type Bilingual } from '../../ui/shell/strings';
import { angle, choice, defineState, number } from '../../ui/demo/url-state';
import { SequenceEditor } from '../../ui/widgets/sequence-editor';
import {
  ComparisonReadout,
  sequenceProductText,
  SequenceReadout,
} from '../../ui/widgets/sequence-readout';

const AXES = ['x', 'y', 'z'] as const;
const LIMIT = degToRad(360);
const AZIMUTH = degToRad(32);

const STATE = defineState({
  pAxis: choice(AXES, 'x'),
  pAngle: angle({ default: degToRad(90), min: -LIMIT, max: LIMIT }),
  qAxis: choice(AXES, 'y'),
  qAngle: angle({ default: degToRad(90), min: -LIMIT, max: LIMIT }),
  t: number({ min: 0, max: 2, default: 2, step: 0.01 }),
  model: choice(MODEL_KINDS, 'cube'),
});

/** Whole turns: an angle that is a multiple of 360° is no turn at all. */
const isWholeTurns = (radians: number) => Math.abs(Math.sin(radians / 2)) < 1e-9;
const isHalfTurn = (radians: number) => Math.abs(Math.cos(radians / 2)) < 1e-9;

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  const axisIndex = (letter: (typeof AXES)[number]) => AXES.indexOf(letter) as AxisIndex;

  /** The two factors as the reader set them: P (left) and Q (right). */
  const factors = (): Sequence => [
    { axis: axisIndex(values.pAxis), angleInRadians: values.pAngle },
    { axis: axisIndex(values.qAxis), angleInRadians: values.qAngle },
  ];
  // A = P·Q: Q is applied first, then P (about the world's axes). B = Q·P: P first.
  const sequences = (): [Sequence, Sequence] => {
    const [p, q] = factors() as [Sequence[number], Sequence[number]];
    return [
      [q, p],
      [p, q],
    ];
  };

  const [left, right] = sideBySide(3.4, AZIMUTH);
  const view = demo.own(
    createTurnStage(context.stage, {
      label: {
        pt: 'Dois modelos iguais lado a lado: à esquerda A = P·Q, à direita B = Q·P, cada um girado passo a passo em torno dos eixos do mundo.',
        en: 'Two identical models side by side: A = P·Q on the left, B = Q·P on the right, each turned step by step about the world axes.',
      },
      positions: [left, right],
      model: values.model,
      camera: { azimuth: AZIMUTH, elevation: degToRad(20), distance: 7.6, target: [0, 0, 0.2] },
      reach: 1.25,
    }),
  );

  const readoutA = demo.own(new SequenceReadout({ name: 'A', frame: 'world' }));
  const readoutB = demo.own(new SequenceReadout({ name: 'B', frame: 'world' }));
  const comparison = demo.own(
    new ComparisonReadout(['A', 'B'], {
      same: {
        pt: 'A = B: aqui a ordem não importa.',
        en: 'A = B: here the order does not matter.',
      },
      different: {
        pt: 'A ≠ B: a ordem dos fatores muda o resultado.',
        en: 'A ≠ B: the order of the factors changes the result.',
      },
    }),
  );
  const status = h('p', { className: 'step-status' });

  /** Why the two orders agree, when they do. */
  function reason(): Bilingual | null {
    const [p, q] = factors() as [Sequence[number], Sequence[number]];
    if (isWholeTurns(p.angleInRadians) || isWholeTurns(q.angleInRadians))
      return {
        pt: 'Um dos giros é uma volta inteira (ou nenhuma): a identidade comuta com tudo.',
        en: 'One of the turns is a whole turn (or none): the identity commutes with everything.',
      };
    if (p.axis === q.axis)
      return {
        pt: 'Giros em torno do mesmo eixo sempre comutam: os ângulos apenas se somam.',
        en: 'Turns about the same axis always commute: their angles just add up.',
      };
    if (isHalfTurn(p.angleInRadians) && isHalfTurn(q.angleInRadians))
      return {
        pt: 'Duas meias-voltas em torno de eixos perpendiculares comutam: as duas ordens dão a meia-volta em torno do terceiro eixo.',
        en: 'Two half-turns about perpendicular axes commute: both orders give the half-turn about the third axis.',
      };
    return null;
  }

  function renderStatus(): void {
    const [a, b] = sequences();
    const p = values.t;
    const index = currentTurn(a, p);
    if (p <= 1e-9) {
      status.textContent = t(
        {
          pt: 'Início: os dois modelos na identidade. Próximo passo: A gira {a}; B gira {b}.',
          en: 'Start: both models at the identity. Next step: A turns {a}; B turns {b}.',
        },
        { a: turnWords(a, 'world', 0), b: turnWords(b, 'world', 0) },
      );
    } else if (index === null) {
      status.textContent = t({
        pt: 'Fim: cada modelo mostra o seu produto, A à esquerda e B à direita.',
        en: 'End: each model shows its product, A on the left and B on the right.',
      });
    } else {
      const whole = Math.abs(p - Math.round(p)) < 1e-9;
      status.textContent = t(
        whole
          ? {
              pt: 'Passo {n} de 2 feito. Próximo: A gira {a}; B gira {b}.',
              en: 'Step {n} of 2 done. Next: A turns {a}; B turns {b}.',
            }
          : {
              pt: 'Passo {k} de 2: A gira {a}; B gira {b}.',
              en: 'Step {k} of 2: A turns {a}; B turns {b}.',
            },
        {
          n: Math.round(p),
          k: index + 1,
          a: turnWords(a, 'world', index),
          b: turnWords(b, 'world', index),
        },
      );
    }
  }

  function renderScene(): void {
    const [a, b] = sequences();
    const [slotA, slotB] = view.slots;
    if (!slotA || !slotB) return;
    const p = values.t;
    quatFromSequence(slotA.orientation, a, 'world', p);
    quatFromSequence(slotB.orientation, b, 'world', p);
    slotA.title = `A = ${sequenceProductText(a, 'world')}`;
    slotB.title = `B = ${sequenceProductText(b, 'world')}`;
    slotA.turning = turnCue(a, 'world', p);
    slotB.turning = turnCue(b, 'world', p);
    view.update();
  }

  const editor: SequenceEditor = demo.own(
    new SequenceEditor({
      rows: 2,
      allowEmpty: false,
      steps: factors(),
      maxRadians: LIMIT,
      rowLabel: (i) =>
        i === 0
          ? { pt: 'P, o fator da esquerda', en: 'P, the left factor' }
          : { pt: 'Q, o fator da direita', en: 'Q, the right factor' },
      onChange: ([p, q]) => {
        if (!p || !q) return;
        demo.set(
          {
            pAxis: AXES[p.axis],
            pAngle: p.angleInRadians,
            qAxis: AXES[q.axis],
            qAngle: q.angleInRadians,
          },
          { from: shown },
        );
      },
    }),
  );
  // The editor shows the four keys of P and Q, however they change.
  const shown = { set: () => editor.set(factors()), dispose: () => {} };
  for (const key of ['pAxis', 'pAngle', 'qAxis', 'qAngle'] as const) demo.bind(key, shown);

  const player = stepPlayerFor(demo, 2);

  const preset = (pAxis: AxisIndex, pDegrees: number, qAxis: AxisIndex, qDegrees: number) => () =>
    demo.set({
      t: 2,
      pAxis: AXES[pAxis],
      pAngle: degToRad(pDegrees),
      qAxis: AXES[qAxis],
      qAngle: degToRad(qDegrees),
    });
  const presets = presetRow(demo, { pt: 'Exemplos', en: 'Examples' }, [
    {
      label: {
        pt: 'Rx(90°), Ry(90°): o exemplo da aula',
        en: 'Rx(90°), Ry(90°): the lecture’s example',
      },
      apply: preset(0, 90, 1, 90),
    },
    { label: { pt: 'Mesmo eixo', en: 'Same axis' }, apply: preset(2, 30, 2, 60) },
    { label: { pt: 'Duas meias-voltas', en: 'Two half-turns' }, apply: preset(0, 180, 1, 180) },
    { label: { pt: 'Ângulos pequenos', en: 'Small angles' }, apply: preset(0, 10, 1, 10) },
    { label: 'Rx(90°), Ry(45°)', apply: preset(0, 90, 1, 45) },
  ]);

  const model = modelChoice(demo, view);

  context.controls.append(
    fieldset({ pt: 'Os dois giros, P e Q', en: 'The two turns, P and Q' }, editor.element, presets),
    fieldset({ pt: 'Passo a passo', en: 'Step by step' }, player.element, status),
    model.element,
  );
  const productsNote = paragraph(
    {
      pt: 'Com vetores-coluna, o fator da direita age primeiro: em A = P·Q o modelo gira Q e depois P, sempre em torno dos eixos fixos do mundo.',
      en: 'With column vectors the right factor acts first: in A = P·Q the model turns by Q and then by P, always about the fixed world axes.',
    },
    'readout-caption',
  );
  context.readouts.append(
    heading({ pt: 'Os dois produtos', en: 'The two products' }),
    productsNote,
    readoutA.element,
    readoutB.element,
    comparison.element,
  );
  return {
    render({ cause, settled }) {
      const [a, b] = sequences();
      readoutA.set(a, 'world', values.t);
      readoutB.set(b, 'world', values.t);
      comparison.set(readoutA.matrix, readoutB.matrix, readoutA.quat, readoutB.quat, reason());
      renderStatus();
      renderScene();
      if (cause === 'state' && settled) context.announce(comparison.summary());
    },
  };
});
