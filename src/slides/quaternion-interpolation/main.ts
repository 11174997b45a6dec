/**
 * "Interpolação de quatérnios": two orientations are four points of S³, ±p and ±q, and
 * from p two great arcs reach the orientation q: the one to q and the one to −q, together half a
 * great circle. One turns less than 180° in 3D, the other more. Interpolating from p to q as they
 * are may take the long one; negating q when p · q < 0 always takes the short one. The reader sets
 * p and q, sees both arcs on the S³ view, and switches between the shortest and the direct path
 * while the airplane follows slerp along the chosen one.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { dot4, quatFromAxisAngle } from '../../math/quat';
import { greatArcBetween } from '../../math/hypersphere';
import { slerp, type InterpolationPath } from '../../math/interpolate';
import { h, readoutLine } from '../../ui/shell/dom';
import { formatAngle, formatNumber, formatQuaternionPair } from '../../ui/format/format';
import {
  GREAT_SPHERES,
  GreatSphereToggles,
  HypersphereView,
  type S3Point,
} from '../../ui/scene/hypersphere-view';
import { GreatCircleFigure } from '../../ui/scene/great-circle-figure';
import { actionButton, fieldset, heading } from '../../ui/shell/localized';
import { directionAt, SpherePointSliders } from '../../ui/pointer/sphere-picker';
import { HANDLE_COLORS, HIGHLIGHT } from '../../ui/scene/sphere-scene';
import { t } from '../../ui/shell/strings';
import { angle, choice, defineState, number, subset } from '../../ui/demo/url-state';
import { mountDemo } from '../../ui/demo/runtime';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { Toggle } from '../../ui/widgets/controls';
import { parameterPlayerFor } from '../../ui/widgets/parameter-player';
import type { Color } from '../../gl/geometry';

const TURN = 2 * Math.PI;
const PATHS = ['shortest', 'direct'] as const;
/** The arc that turns less than 180° in 3D, and the one that turns more (labels: CSS classes). */
const SHORT_COLOR: Color = [0.12, 0.6, 0.45];
const LONG_COLOR: Color = [0.8, 0.3, 0.28];
const MINUS_Q: Color = [0.72, 0.6, 0.88];

const STATE = defineState({
  plon: angle({ default: 0, min: -Math.PI, max: Math.PI }),
  plat: angle({ default: degToRad(90), min: -Math.PI / 2, max: Math.PI / 2 }),
  pa: angle({ default: degToRad(120), min: -TURN, max: TURN }),
  qlon: angle({ default: degToRad(40), min: -Math.PI, max: Math.PI }),
  qlat: angle({ default: degToRad(-20), min: -Math.PI / 2, max: Math.PI / 2 }),
  qa: angle({ default: degToRad(250), min: -TURN, max: TURN }),
  path: choice(PATHS, 'shortest'),
  t: number({ default: 0.5, min: 0, max: 1, step: 0.001 }),
  ref: subset(GREAT_SPHERES, ['w']),
});

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  // ——— The geometry, from the state ———
  const p = new Float64Array(4);
  const q = new Float64Array(4);
  const minusQ = new Float64Array(4);
  const toQ = new Float64Array(4);
  const toMinusQ = new Float64Array(4);
  const current = new Float64Array(4);
  let omegaQ = 0;
  let omegaMinusQ = 0;
  let dot = 0;
  const update = () => {
    quatFromAxisAngle(p, directionAt(values.plon, values.plat), values.pa);
    quatFromAxisAngle(q, directionAt(values.qlon, values.qlat), values.qa);
    for (let i = 0; i < 4; i++) minusQ[i] = -(q[i] as number);
    dot = dot4(p, q);
    omegaQ = greatArcBetween(toQ, p, q);
    omegaMinusQ = greatArcBetween(toMinusQ, p, minusQ);
    slerp(current, p, q, values.t, values.path as InterpolationPath);
  };
  /** Whether the path followed goes to −q (shortest with p · q < 0). */
  const followsMinusQ = () => values.path === 'shortest' && dot < 0;
  /** The 4D length of the arc followed. */
  const followedOmega = () => (followsMinusQ() ? omegaMinusQ : omegaQ);

  const view = demo.own(
    new HypersphereView(context.stage, {
      description: {
        pt: 'À esquerda, S³ projetada em 3D a partir de −1: p, q e −q, o arco de p até q e o de p até −q (o seguido mais grosso) e o ponto da interpolação; à direita, o avião nessa orientação.',
        en: 'On the left, S³ projected into 3D from −1: p, q and −q, the arc from p to q and the one from p to −q (the one followed thicker) and the interpolated point; on the right, the airplane at that orientation.',
      },
      model: () => current,
      caption: () => `slerp(p, q, ${formatNumber(values.t, 3)})`,
    }),
  );

  const scene = () => {
    const shortIsToQ = omegaQ <= omegaMinusQ;
    const followed = followsMinusQ() ? 'minus' : 'q';
    const arcTo = (target: 'q' | 'minus') => {
      const short = (target === 'q') === shortIsToQ;
      return {
        start: p,
        tangent: target === 'q' ? toQ : toMinusQ,
        from: 0,
        to: target === 'q' ? omegaQ : omegaMinusQ,
        color: short ? SHORT_COLOR : LONG_COLOR,
        width: followed === target ? 0.036 : 0.013,
      };
    };
    const points: S3Point[] = [
      { q: p, label: 'p', className: 'handle-a', color: HANDLE_COLORS[0] },
      { q, label: 'q', className: 'handle-b', color: HANDLE_COLORS[1] },
      { q: minusQ, label: '−q', className: 'handle-b', color: MINUS_Q },
      { q: current, label: 'slerp', className: 's3-walker', color: HIGHLIGHT, size: 0.07 },
    ];
    return { points, arcs: [arcTo('q'), arcTo('minus')], spheres: values.ref };
  };

  // ——— Controls ———
  /** A key's axis (longitude, latitude) and angle, in one fieldset, and what `extra` adds. */
  const keySliders = (name: 'p' | 'q', ...extra: HTMLElement[]) => {
    const angle = angleSliderFor(demo, `${name}a`, {
      label: { pt: `Ângulo de ${name}`, en: `Angle of ${name}` },
    });
    return demo.own(
      new SpherePointSliders(
        { pt: `Eixo de ${name}`, en: `Axis of ${name}` },
        values[`${name}lon`],
        values[`${name}lat`],
        (lon, lat) => demo.set({ [`${name}lon`]: lon, [`${name}lat`]: lat }),
        {
          title: { pt: `${name}: eixo e ângulo`, en: `${name}: axis and angle` },
          extra: [angle.element, ...extra],
        },
      ),
    );
  };
  const pPoint = keySliders('p');
  const negate = actionButton(
    { pt: 'Trocar q por −q (ângulo ± 360°)', en: 'Replace q by −q (angle ± 360°)' },
    () => demo.set({ qa: values.qa > 0 ? values.qa - TURN : values.qa + TURN }),
  );
  const qPoint = keySliders('q', h('div', { className: 'button-row' }, negate));
  const shortest = demo.own(
    new Toggle(
      {
        pt: 'Caminho mais curto: negar q quando p · q < 0',
        en: 'Shortest path: negate q when p · q < 0',
      },
      values.path === 'shortest',
      (pressed) => demo.set({ path: pressed ? 'shortest' : 'direct' }),
    ),
  );
  const player = parameterPlayerFor(demo, 't', {
    label: { pt: 'Parâmetro t', en: 'Parameter t' },
  });
  const sphereToggles = demo.own(
    new GreatSphereToggles(
      () => values.ref,
      (spheres) => demo.set({ ref: spheres }),
    ),
  );

  // ——— Readouts ———
  const dotLine = h('p', { className: 'readout-line big-readout s3-dot' });
  const flag = h('p', { className: 'readout-line degenerate-note', role: 'status' });
  const arcs = h('div', { className: 'readout-lines' });
  const followed = h('p', { className: 'readout-line big-readout s3-followed' });
  const progress = h('div', { className: 'readout-lines' });
  const circle = new GreatCircleFigure();

  context.controls.append(
    pPoint.element,
    qPoint.element,
    fieldset(
      { pt: 'A interpolação', en: 'The interpolation' },
      h('div', { className: 'button-row' }, shortest.element),
      player.element,
    ),
    sphereToggles.element,
  );
  context.readouts.append(
    heading({ pt: 'Os dois arcos', en: 'The two arcs' }),
    dotLine,
    flag,
    arcs,
    followed,
    circle.element,
    heading({ pt: 'Ao longo do arco', en: 'Along the arc' }),
    progress,
  );

  return {
    render({ settled }) {
      update();
      dotLine.textContent = `p · q = ${formatNumber(dot, 4)}${dot < 0 ? ' < 0' : ' ≥ 0'}`;
      dotLine.dataset.sign = dot < 0 ? 'negative' : 'positive';
      flag.hidden = !(dot < 0);
      flag.textContent = t(
        values.path === 'shortest'
          ? {
              pt: 'p · q < 0: q está do lado de lá de S³. O caminho mais curto usa −q, a mesma orientação.',
              en: 'p · q < 0: q lies on the far side of S³. The shortest path uses −q, the same orientation.',
            }
          : {
              pt: 'p · q < 0: indo direto até q, a interpolação dá a volta longa (mais de 180° em 3D).',
              en: 'p · q < 0: going straight to q, the interpolation takes the long way round (over 180° in 3D).',
            },
      );
      const arcLine = (name: string, omega: number) => {
        const short = 2 * omega <= Math.PI;
        return readoutLine(
          t({ pt: `Arco de p até ${name}:`, en: `Arc from p to ${name}:` }),
          t(
            {
              pt: '{omega} em S³, giro de {turn} em 3D ({kind})',
              en: '{omega} on S³, a {turn} turn in 3D ({kind})',
            },
            {
              omega: formatAngle(omega),
              turn: formatAngle(2 * omega),
              kind: short
                ? t({ pt: '≤ 180°, o curto', en: '≤ 180°, the short one' })
                : t({ pt: '> 180°, o longo', en: '> 180°, the long one' }),
            },
          ),
          short ? 's3-short' : 's3-long',
        );
      };
      arcs.replaceChildren(arcLine('q', omegaQ), arcLine('−q', omegaMinusQ));
      const omega = followedOmega();
      const turnAngle = 2 * omega;
      followed.textContent = t(
        {
          pt: 'Seguindo o arco até {end}: giro total de {turn} ({kind})',
          en: 'Following the arc to {end}: a total turn of {turn} ({kind})',
        },
        {
          end: followsMinusQ() ? '−q' : 'q',
          turn: formatAngle(turnAngle),
          kind: turnAngle <= Math.PI ? '≤ 180°' : '> 180°',
        },
      );
      followed.dataset.end = followsMinusQ() ? 'minus-q' : 'q';
      followed.dataset.turn = String(turnAngle);
      progress.replaceChildren(
        readoutLine('p =', formatQuaternionPair(p, 3)),
        readoutLine('q =', formatQuaternionPair(q, 3)),
        readoutLine(
          `slerp(p, q, ${formatNumber(values.t, 3)}) =`,
          formatQuaternionPair(current, 3),
          's3-walker-line',
        ),
        readoutLine(
          t({ pt: 'Percorrido:', en: 'Travelled:' }),
          t(
            {
              pt: '{distance} em S³, giro de {turn} em 3D',
              en: '{distance} on S³, a {turn} turn in 3D',
            },
            {
              distance: formatAngle(values.t * omega),
              turn: formatAngle(2 * values.t * omega),
            },
          ),
        ),
      );
      circle.show({ omega: omegaQ, followed: followsMinusQ() ? 'minus-q' : 'q', t: values.t });
      sphereToggles.sync();
      shortest.set(values.path === 'shortest');
      view.show(scene());
      view.refresh();
      if (settled) context.announce(`${dotLine.textContent}. ${followed.textContent}`);
    },
  };
});
