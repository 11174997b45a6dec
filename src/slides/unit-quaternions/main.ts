/**
 * "Quatérnios unitários": the quaternions with |q| = 1 form S³, a three-dimensional
 * "surface" in 4D. Two rotations p and q (axis and angle each) are two points of S³; their 4D
 * angle φ, from p·q = |p||q| cos φ, is half the 3D angle of the rotation that takes one
 * orientation to the other (measured to the nearer of ±q, which are one orientation). The plane of
 * p and q cuts S³ in a great circle, drawn flat beside the two airplanes.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { angle4D, rotationAngleBetween } from '../../math/sphere';
import { conjugate, dot4, hamilton, quatFromAxisAngle, quatLength } from '../../math/quat';
import { mountDemo } from '../../ui/demo/runtime';
import { h, svg } from '../../ui/shell/dom';
import { formatAngle, formatNumber } from '../../ui/format/format';
import { heading } from '../../ui/shell/localized';
import { createModelStage } from '../../ui/scene/model-stage';
import { formatQuaternion } from '../../ui/format/quaternion-text';
import { directionAt, spherePointFor } from '../../ui/pointer/sphere-picker';
import { t } from '../../ui/shell/strings';
import { angle, boolean, defineState } from '../../ui/demo/url-state';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { toggleFor } from '../../ui/widgets/controls';
import { QuaternionReadout } from '../../ui/widgets/readouts';

const TURN = 2 * Math.PI;

const STATE = defineState({
  plon: angle({ default: 0, min: -Math.PI, max: Math.PI }),
  plat: angle({ default: degToRad(90), min: -Math.PI / 2, max: Math.PI / 2 }),
  pa: angle({ default: degToRad(60), min: -TURN, max: TURN }),
  qlon: angle({ default: degToRad(30), min: -Math.PI, max: Math.PI }),
  qlat: angle({ default: degToRad(20), min: -Math.PI / 2, max: Math.PI / 2 }),
  qa: angle({ default: degToRad(150), min: -TURN, max: TURN }),
  neg: boolean({ default: false }),
});

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  const pAxis = new Float64Array(3),
    qAxis = new Float64Array(3);
  const p = new Float64Array(4),
    q = new Float64Array(4);
  const relative = new Float64Array(4);
  const update = () => {
    pAxis.set(directionAt(values.plon, values.plat));
    qAxis.set(directionAt(values.qlon, values.qlat));
    quatFromAxisAngle(p, pAxis, values.pa);
    quatFromAxisAngle(q, qAxis, values.qa);
    if (values.neg) for (let i = 0; i < 4; i++) q[i] = -(q[i] as number);
    // The rotation that takes orientation p to orientation q: r p = q, r = q p⁻¹ = q p*.
    hamilton(relative, q, conjugate(new Float64Array(4), p));
  };
  const models = demo.own(
    createModelStage(
      context.stage,
      {
        pt: 'Dois aviões: à esquerda girado por p, à direita por q, cada um com o seu eixo de rotação.',
        en: 'Two airplanes: on the left turned by p, on the right by q, each with its axis of rotation.',
      },
      [
        { mesh: 'airplane', rotation: () => p, label: () => 'p', axis: () => pAxis },
        {
          mesh: 'airplane',
          rotation: () => q,
          label: () => (values.neg ? '−q' : 'q'),
          axis: () => qAxis,
        },
      ],
    ),
  );

  // ——— Controls ———
  const pAngle = angleSliderFor(demo, 'pa', { label: { pt: 'Ângulo de p', en: 'Angle of p' } });
  const qAngle = angleSliderFor(demo, 'qa', { label: { pt: 'Ângulo de q', en: 'Angle of q' } });
  const pPoint = spherePointFor(
    demo,
    ['plon', 'plat'],
    { pt: 'Eixo de p', en: 'Axis of p' },
    {
      title: { pt: 'p: eixo e ângulo', en: 'p: axis and angle' },
      extra: [pAngle.element],
    },
  );
  const qPoint = spherePointFor(
    demo,
    ['qlon', 'qlat'],
    { pt: 'Eixo de q', en: 'Axis of q' },
    {
      title: { pt: 'q: eixo e ângulo', en: 'q: axis and angle' },
      extra: [qAngle.element],
    },
  );
  const negate = toggleFor(demo, 'neg', {
    pt: 'Usar −q no lugar de q (mesma rotação)',
    en: 'Use −q instead of q (same rotation)',
  });

  // ——— Readouts ———
  const pReadout = demo.own(new QuaternionReadout(4, 'p'));
  const qReadout = demo.own(new QuaternionReadout(4));
  const qTitle = h('h3', { className: 'reading-title' });
  const lengths = h('p', { className: 'readout-line' });
  const dotLine = h('p', { className: 'readout-line' });
  const angleLine = h('p', { className: 'readout-line' });
  const shortest = h('p', { className: 'readout-line' });
  const rotationLine = h('p', { className: 'readout-line big-readout' });
  const relativeLine = h('p', { className: 'readout-line formula-note' });
  const figureCaption = h('figcaption', { className: 'readout-caption' });
  const figure = svg('svg', {
    viewBox: '-1.55 -1.45 3.1 2.9',
    class: 'great-circle-figure',
    role: 'img',
  });

  /** The great circle of S³ through p and q, in their plane: p at the right, q at φ from it. */
  function drawFigure(phi: number): void {
    const at = (a: number) => [Math.cos(a), -Math.sin(a)] as const;
    const arc = (from: number, to: number, radius: number) => {
      const [x0, y0] = [radius * Math.cos(from), -radius * Math.sin(from)];
      const [x1, y1] = [radius * Math.cos(to), -radius * Math.sin(to)];
      const large = Math.abs(to - from) > Math.PI ? 1 : 0;
      return `M ${x0} ${y0} A ${radius} ${radius} 0 ${large} 0 ${x1} ${y1}`;
    };
    const near = phi <= Math.PI / 2;
    const qName = values.neg ? '−q' : 'q';
    const otherName = values.neg ? 'q' : '−q';
    const point = (a: number, name: string, className: string) => {
      const [x, y] = at(a);
      const [lx, ly] = [1.22 * Math.cos(a), -1.22 * Math.sin(a)];
      return [
        svg('circle', { cx: x, cy: y, r: 0.06, class: className }),
        svg(
          'text',
          { x: lx, y: ly + 0.07, class: `figure-label ${className}`, 'text-anchor': 'middle' },
          name,
        ),
      ];
    };
    const mid = (a: number, b: number, r: number, text: string, className: string) =>
      svg(
        'text',
        {
          x: r * Math.cos((a + b) / 2),
          y: -r * Math.sin((a + b) / 2) + 0.06,
          class: `figure-label ${className}`,
          'text-anchor': 'middle',
        },
        text,
      );
    figure.replaceChildren(
      svg('circle', { cx: 0, cy: 0, r: 1, class: 'figure-circle' }),
      svg('line', { x1: -1, y1: 0, x2: 1, y2: 0, class: 'figure-axis' }),
      svg('path', { d: arc(0, phi, 1), class: near ? 'figure-arc shortest' : 'figure-arc' }),
      phi > Math.PI / 2
        ? svg('path', { d: arc(phi - Math.PI, 0, 1), class: 'figure-arc shortest' })
        : svg('g', {}),
      svg('path', { d: arc(0, phi, 0.42), class: 'figure-angle' }),
      mid(0, phi, 0.6, 'φ', 'figure-phi'),
      ...(phi > Math.PI / 2 ? [mid(phi - Math.PI, 0, 0.72, 'φ′', 'figure-phi')] : []),
      ...point(0, 'p', 'figure-p'),
      ...point(phi, qName, 'figure-q'),
      ...point(phi + Math.PI, otherName, 'figure-minus'),
    );
    figure.setAttribute(
      'aria-label',
      t(
        {
          pt: 'O grande círculo de S³ pelo plano de p e q: q a {phi} de p, e o seu oposto do outro lado; o arco mais curto até p tem {near}.',
          en: 'The great circle of S³ in the plane of p and q: q at {phi} from p, and its opposite across; the shorter arc to p spans {near}.',
        },
        { phi: formatAngle(phi), near: formatAngle(Math.min(phi, Math.PI - phi)) },
      ),
    );
  }

  context.controls.append(
    pPoint.element,
    qPoint.element,
    h('div', { className: 'button-row' }, negate.element),
  );
  context.readouts.append(
    heading({ pt: 'Dois pontos de S³', en: 'Two points of S³' }),
    h('h3', { className: 'reading-title' }, 'p'),
    pReadout.element,
    qTitle,
    qReadout.element,
    lengths,
    dotLine,
    angleLine,
    shortest,
    rotationLine,
    h('figure', { className: 'great-circle' }, figure, figureCaption),
    relativeLine,
  );

  return {
    render({ settled }) {
      update();
      pReadout.set(p);
      qReadout.set(q);
      qTitle.textContent = values.neg ? '−q' : 'q';
      const cosine = dot4(p, q);
      const phi = angle4D(p, q);
      const nearer = Math.min(phi, Math.PI - phi);
      const theta = rotationAngleBetween(p, q);
      // With the toggle on, q below is −q: the readouts name it so.
      const name = values.neg ? '−q' : 'q';
      const other = values.neg ? 'q' : '−q';
      const factor = values.neg ? '(−q)' : 'q';
      lengths.textContent = `|p| = ${formatNumber(quatLength(p), 4)}, |${name}| = ${formatNumber(quatLength(q), 4)}`;
      const sum = 'p₀q₀ + p₁q₁ + p₂q₂ + p₃q₃';
      dotLine.textContent = `p · ${factor} = ${values.neg ? `−(${sum})` : sum} = ${formatNumber(cosine, 4)} = cos φ`;
      const names = { q: factor, name, other, near: formatAngle(nearer) };
      angleLine.textContent = t(
        {
          pt: 'Ângulo em 4D: φ = arccos(p · {q}) = {phi}',
          en: '4D angle: φ = arccos(p · {q}) = {phi}',
        },
        { q: factor, phi: formatAngle(phi) },
      );
      shortest.textContent =
        cosine < 0
          ? t(
              {
                pt: 'p · {q} < 0: {other} está mais perto de p. Até o representante mais próximo, φ′ = arccos |p · {q}| = {near}.',
                en: 'p · {q} < 0: {other} is nearer to p. To the nearer representative, φ′ = arccos |p · {q}| = {near}.',
              },
              names,
            )
          : t(
              {
                pt: 'p · {q} ≥ 0: {name} já é o representante mais próximo, φ′ = φ = {near}.',
                en: 'p · {q} ≥ 0: {name} is already the nearer representative, φ′ = φ = {near}.',
              },
              names,
            );
      rotationLine.textContent = t(
        {
          pt: 'Rotação 3D de p até q: θ = {theta} = 2 × φ′ ({twice})',
          en: '3D rotation from p to q: θ = {theta} = 2 × φ′ ({twice})',
        },
        // q and −q are one orientation: the same line either way.
        { theta: formatAngle(theta), twice: `2 × ${formatAngle(nearer)}` },
      );
      relativeLine.textContent = t(
        {
          pt: 'É a rotação r = {name} p*, que leva p a {name} (r p = {name}): r = {r}, e cos(θ/2) = |r₀| = |p · {q}|.',
          en: 'It is the rotation r = {name} p*, which takes p to {name} (r p = {name}): r = {r}, and cos(θ/2) = |r₀| = |p · {q}|.',
        },
        { name, q: factor, r: formatQuaternion(relative, 3) },
      );
      drawFigure(phi);
      figureCaption.textContent = t({
        pt: 'O plano de p e q corta S³ num grande círculo; q e −q ficam em lados opostos. O arco mais grosso é o mais curto até p.',
        en: 'The plane of p and q cuts S³ in a great circle; q and −q sit on opposite sides. The thicker arc is the shorter one to p.',
      });
      models.refresh();
      if (settled) context.announce(rotationLine.textContent);
    },
  };
});
