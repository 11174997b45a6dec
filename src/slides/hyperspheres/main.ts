/**
 * "Hiperesferas": standing at an orientation q on S³ there are three directions to walk
 * in, one for each axis u of 3D; walking a 4D distance s along the great circle exp(s u) q turns
 * the model by 2s about u. So a 90° arc is a half turn, 180° of arc (reaching −q) a full 360° turn
 * with the model back as it was, and only 360° of arc (a 720° turn) brings the quaternion back to
 * q. The reader picks q (axis and angle) and the direction u, and moves along the arc.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { angle4D, stereographicProjection } from '../../math/sphere';
import { greatCirclePoint, tangentAlongAxis } from '../../math/hypersphere';
import { quatFromAxisAngle } from '../../math/quat';
import { mountDemo } from '../../ui/demo/runtime';
import { h, readoutLine } from '../../ui/shell/dom';
import { formatAngle, formatNumber, formatQuaternionPair } from '../../ui/format/format';
import {
  GREAT_SPHERES,
  formatProjection,
  greatSphereTogglesFor,
  HypersphereView,
  type S3Arc,
  type S3Point,
} from '../../ui/scene/hypersphere-view';
import { actionButton, fieldset, heading } from '../../ui/shell/localized';
import { progressPlayerFor } from '../../ui/widgets/progress-player';
import { formatVector } from '../../ui/format/quaternion-text';
import { directionAt, spherePointFor } from '../../ui/pointer/sphere-picker';
import { HANDLE_COLORS, HIGHLIGHT } from '../../ui/scene/sphere-scene';
import { t } from '../../ui/shell/strings';
import { angle, defineState, subset } from '../../ui/demo/url-state';
import { AngleSlider, angleSliderFor } from '../../ui/widgets/angle-slider';

const TURN = 2 * Math.PI;
/** Seconds for the whole circle, s from 0 to 360°. */
const SECONDS = 8;
const CIRCLE_GREY = [0.55, 0.57, 0.62] as const;

const STATE = defineState({
  alon: angle({ default: degToRad(20), min: -Math.PI, max: Math.PI }),
  alat: angle({ default: degToRad(35), min: -Math.PI / 2, max: Math.PI / 2 }),
  qa: angle({ default: degToRad(140), min: -TURN, max: TURN }),
  ulon: angle({ default: 0, min: -Math.PI, max: Math.PI }),
  ulat: angle({ default: degToRad(90), min: -Math.PI / 2, max: Math.PI / 2 }),
  s: angle({ default: degToRad(60), min: 0, max: TURN }),
  ref: subset(GREAT_SPHERES, ['w']),
});

const PRESETS = [
  { name: 'i', lon: 0, lat: 0 },
  { name: 'j', lon: degToRad(90), lat: 0 },
  { name: 'k', lon: 0, lat: degToRad(90) },
] as const;

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  // ——— The geometry, from the state ———
  const qAxis = new Float64Array(3);
  const u = new Float64Array(3);
  const q = new Float64Array(4);
  const minusQ = new Float64Array(4);
  const tangent = new Float64Array(4);
  const walked = new Float64Array(4);
  const turn = new Float64Array(4);
  const projectedQ = new Float64Array(3);
  const projectedMinusQ = new Float64Array(3);
  const projectedWalked = new Float64Array(3);
  const update = () => {
    qAxis.set(directionAt(values.alon, values.alat));
    u.set(directionAt(values.ulon, values.ulat));
    quatFromAxisAngle(q, qAxis, values.qa);
    for (let i = 0; i < 4; i++) minusQ[i] = -(q[i] as number);
    tangentAlongAxis(tangent, q, u);
    greatCirclePoint(walked, q, tangent, values.s);
    // The turn made so far: exp(s u), a rotation by 2s about u (walked = turn · q).
    quatFromAxisAngle(turn, u, 2 * values.s);
    stereographicProjection(projectedQ, q);
    stereographicProjection(projectedMinusQ, minusQ);
    stereographicProjection(projectedWalked, walked);
  };
  const view = demo.own(
    new HypersphereView(context.stage, {
      description: {
        pt: 'À esquerda, S³ projetada em 3D a partir de −1: o ponto q, o seu oposto −q, o grande círculo exp(s u) q e o trecho já percorrido; à direita, o avião na orientação do ponto atual, com o eixo u.',
        en: 'On the left, S³ projected into 3D from −1: the point q, its opposite −q, the great circle exp(s u) q and the stretch walked so far; on the right, the airplane at the current point’s orientation, with the axis u.',
      },
      model: () => walked,
      caption: () => 'q(s) = exp(s u) q',
      axis: () => u,
    }),
  );

  const scene = () => {
    const circle: S3Arc = {
      start: q,
      tangent,
      from: 0,
      to: TURN,
      color: CIRCLE_GREY,
      width: 0.012,
    };
    const travelled: S3Arc = {
      start: q,
      tangent,
      from: 0,
      to: values.s,
      color: HIGHLIGHT,
      width: 0.032,
    };
    const points: S3Point[] = [
      { q, label: 'q', className: 'handle-a', color: HANDLE_COLORS[0] },
      { q: minusQ, label: '−q', className: 'handle-b', color: HANDLE_COLORS[1] },
      { q: walked, label: 'q(s)', className: 's3-walker', color: HIGHLIGHT, size: 0.07 },
    ];
    return { points, arcs: values.s > 0 ? [circle, travelled] : [circle], spheres: values.ref };
  };

  // ——— Controls ———
  const qAngle = angleSliderFor(demo, 'qa', { label: { pt: 'Ângulo de q', en: 'Angle of q' } });
  const qPoint = spherePointFor(
    demo,
    ['alon', 'alat'],
    { pt: 'Eixo de q', en: 'Axis of q' },
    {
      title: { pt: 'O ponto q: eixo e ângulo', en: 'The point q: axis and angle' },
      extra: [qAngle.element],
    },
  );
  const presets = PRESETS.map((preset) =>
    actionButton({ pt: `u = ${preset.name}`, en: `u = ${preset.name}` }, () =>
      demo.set({ ulon: preset.lon, ulat: preset.lat }),
    ),
  );
  const uPoint = spherePointFor(
    demo,
    ['ulon', 'ulat'],
    { pt: 'u', en: 'u' },
    {
      title: { pt: 'A direção u (um eixo de 3D)', en: 'The direction u (an axis of 3D)' },
      extra: [h('div', { className: 'button-row' }, ...presets)],
    },
  );
  const play = progressPlayerFor(demo, 's', {
    seconds: SECONDS,
    settle: (s) => degToRad(Math.round((s * 180) / Math.PI)),
  });
  const distance = demo.control(
    's',
    (value, input) =>
      new AngleSlider({
        label: { pt: 'Distância s em S³', en: 'Distance s on S³' },
        minRadians: 0,
        maxRadians: TURN,
        valueRadians: value,
        onInput: (radians) => {
          play.stop();
          input(radians);
        },
      }),
  );
  const stops = [0, 90, 180, 270, 360].map((degrees) =>
    actionButton({ pt: `s = ${degrees}°`, en: `s = ${degrees}°` }, () => {
      play.stop();
      demo.set({ s: degToRad(degrees) });
    }),
  );
  const sphereToggles = greatSphereTogglesFor(demo, 'ref');

  // ——— Readouts ———
  const walk = h('div', { className: 'readout-lines' });
  const milestone = h('p', { className: 'readout-line degenerate-note', role: 'status' });
  const pointLines = h('div', { className: 'readout-lines s3-points' });

  context.controls.append(
    fieldset(
      { pt: 'Andar pelo grande círculo', en: 'Walk along the great circle' },
      distance.element,
      h('div', { className: 'button-row' }, play.element, ...stops),
    ),
    uPoint.element,
    qPoint.element,
    sphereToggles.element,
  );
  context.readouts.append(
    heading({ pt: 'A caminhada', en: 'The walk' }),
    walk,
    milestone,
    heading({ pt: 'Os pontos e as suas projeções P', en: 'The points and their projections P' }),
    pointLines,
  );

  return {
    render({ settled }) {
      update();
      const s = values.s;
      const distanceText = readoutLine(
        t({ pt: 'Distância percorrida em S³ (4D):', en: 'Distance walked on S³ (4D):' }),
        `s = ${formatAngle(s)}`,
        's3-distance big-readout',
      );
      distanceText.dataset.value = String(s);
      const turnText = readoutLine(
        t({ pt: 'Ângulo girado em 3D, em torno de u:', en: 'Angle turned in 3D, about u:' }),
        `2s = ${formatAngle(2 * s)}`,
        's3-turn big-readout',
      );
      walk.replaceChildren(
        distanceText,
        turnText,
        readoutLine('u =', formatVector(u)),
        readoutLine('exp(s u) =', formatQuaternionPair(turn, 3)),
      );
      const degrees = Math.round(((s * 180) / Math.PI) * 1000) / 1000;
      milestone.hidden = ![90, 180, 270, 360].includes(degrees);
      milestone.textContent =
        degrees === 90
          ? t({
              pt: 'Um arco de 90° em S³ é meia volta (180°) em 3D: q(s) está a um quarto de círculo de q.',
              en: 'A 90° arc on S³ is a half turn (180°) in 3D: q(s) is a quarter circle away from q.',
            })
          : degrees === 180
            ? t({
                pt: 'Chegou a −q depois de um giro de 360°: o avião está exatamente como no começo. q e −q são a mesma orientação.',
                en: 'Reached −q after a 360° turn: the airplane is exactly as it started. q and −q are one orientation.',
              })
            : degrees === 270
              ? t({
                  pt: 'Três quartos do círculo: 540° em 3D, de novo meia volta a partir de q.',
                  en: 'Three quarters of the circle: 540° in 3D, again a half turn from q.',
                })
              : degrees === 360
                ? t({
                    pt: 'De volta a q depois do círculo inteiro: um giro de 720°, duas voltas completas.',
                    en: 'Back at q after the whole circle: a 720° turn, two full turns.',
                  })
                : '';
      const phi = angle4D([0, 0, 0, 1], walked);
      pointLines.replaceChildren(
        readoutLine('q =', formatQuaternionPair(q, 3)),
        readoutLine('P(q) =', formatProjection(projectedQ)),
        readoutLine('−q =', formatQuaternionPair(minusQ, 3)),
        readoutLine('P(−q) =', formatProjection(projectedMinusQ)),
        readoutLine('q(s) =', formatQuaternionPair(walked, 3)),
        readoutLine('P(q(s)) =', formatProjection(projectedWalked)),
        readoutLine(
          t({ pt: 'Ângulo 4D de 1 até q(s):', en: '4D angle from 1 to q(s):' }),
          `${formatAngle(phi)}, |P| = tan(φ/2) = ${formatNumber(Math.tan(phi / 2), 3)}`,
        ),
      );
      // Full precision for tests and for anyone checking the picture against the formula.
      pointLines.dataset.projectedQ = Array.from(projectedQ).join(',');
      pointLines.dataset.projectedMinusQ = Array.from(projectedMinusQ).join(',');
      pointLines.dataset.q = Array.from(q).join(',');
      view.show(scene());
      view.refresh();
      if (settled) context.announce(`${distanceText.textContent}. ${turnText.textContent}`);
    },
  };
});
