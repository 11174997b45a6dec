/**
 * "O produto de complexos": with z = r e^{iφ} and w = s e^{iθ}, zw = rs e^{i(φ+θ)}: to
 * multiply, multiply the lengths and add the angles. The angles are drawn as arcs (the product's
 * arc is φ's arc followed by θ's), and the triangle 0, 1, z reappears at 0, w, zw, scaled by s and
 * turned by θ.
 */
import 'katex/dist/katex.min.css';
import { complexAbs, complexArg, complexMultiply } from '../../math/complex';
import { h } from '../../ui/shell/dom';
import { formatAngle } from '../../ui/format/format';
import { heading } from '../../ui/shell/localized';
import { t, type Bilingual } from '../../ui/shell/strings';
import { boolean, complex, defineState } from '../../ui/demo/url-state';
import { mountDemo } from '../../ui/demo/runtime';
import { toggleFor } from '../../ui/widgets/controls';
import { ComplexPlane, rgba, TONES, type Complex } from '../../ui/widgets/complex-plane';
import { exampleButtons, pointsZW, TYPED_STEP } from '../../ui/widgets/complex-point';
import {
  angleSum,
  complexText,
  formula,
  gap,
  num,
  toneName,
} from '../../ui/widgets/complex-readouts';

/** The parts a and b stay within ±MAX_PART (the view zooms out to hold what is typed). */
const MAX_PART = 100;
/** Radii of the angle arcs, plane units: φ, θ, then φ + θ. */
const ARC = { z: 0.42, w: 0.6, product: 0.8 } as const;

const STATE = defineState({
  z: complex({ default: [1.6, 0.6], min: -MAX_PART, max: MAX_PART, step: TYPED_STEP }),
  w: complex({ default: [0.8, 1.1], min: -MAX_PART, max: MAX_PART, step: TYPED_STEP }),
  triangles: boolean({ default: true }),
});

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  const product: [number, number] = [0, 0];

  const { z, w } = pointsZW(demo, {
    maxPart: MAX_PART,
    legends: ['z = r e^(iφ)', 'w = s e^(iθ)'],
    wPolarNames: ['s', 'θ'],
  });

  demo.view(
    new ComplexPlane(context.stage, {
      label: {
        pt: 'z, w e o produto zw a partir da origem, com os ângulos φ de z e θ de w em arcos; o arco de zw é o de φ seguido do de θ. O triângulo 0, 1, z reaparece em 0, w, zw, ampliado e girado.',
        en: 'z, w and the product zw from the origin, with the angles φ of z and θ of w as arcs; the arc of zw is φ’s followed by θ’s. The triangle 0, 1, z reappears at 0, w, zw, scaled and turned.',
      },
      halfHeight: 2.7,
      halfWidth: 2.9,
      handles: [z.handle, w.handle],
      fit: () => [values.z, values.w, product],
      draw: ({ painter }) => {
        const a = values.z,
          b = values.w;
        const phi = complexArg(a),
          theta = complexArg(b);
        if (values.triangles) {
          painter.fill([[0, 0], [1, 0], a], rgba(TONES.z, 0.1));
          painter.stroke([[0, 0], [1, 0], a], 1.25, rgba(TONES.z, 0.6), { closed: true });
          painter.fill([[0, 0], b, product], rgba(TONES.product, 0.1));
          painter.stroke([[0, 0], b, product], 1.25, rgba(TONES.product, 0.6), { closed: true });
          painter.disc([1, 0], 4, rgba('#3d434b'));
        }
        // φ, θ, and φ + θ as φ's arc continued by θ's (the sum, not the wrapped argument).
        const arc = (radius: number, from: number, to: number, tone: string) => {
          if (Math.abs(to - from) > 1e-6)
            painter.arc([0, 0], radius, from, to, 2.5, rgba(tone, 0.9));
        };
        arc(ARC.z, 0, phi, TONES.z);
        arc(ARC.w, 0, theta, TONES.w);
        arc(ARC.product, 0, phi, TONES.z);
        arc(ARC.product, phi, phi + theta, TONES.w);
        painter.arrow([0, 0], product, 3, rgba(TONES.product));
        painter.arrow([0, 0], a, 3, rgba(TONES.z), 12, 9);
        painter.arrow([0, 0], b, 3, rgba(TONES.w), 12, 9);
      },
      labels: () => {
        const phi = complexArg(values.z),
          theta = complexArg(values.w);
        const on = (radius: number, angle: number): Complex => [
          radius * Math.cos(angle),
          radius * Math.sin(angle),
        ];
        return [
          { text: 'z', at: values.z, tone: TONES.z },
          { text: 'w', at: values.w, tone: TONES.w },
          { text: 'zw', at: product, tone: TONES.product },
          ...(values.triangles
            ? [{ text: '1', at: [1, 0] as Complex, offset: [8, 12] as const, className: 'plain' }]
            : []),
          { text: 'φ', at: on(ARC.z, phi / 2), tone: TONES.z, offset: [0, 0] as const },
          { text: 'θ', at: on(ARC.w, theta / 2), tone: TONES.w, offset: [0, 0] as const },
        ];
      },
    }),
  );

  // ——— Controls ———
  const triangles = toggleFor(demo, 'triangles', {
    pt: 'Triângulos semelhantes',
    en: 'Similar triangles',
  });
  const setW = (value: Complex) => demo.set({ w: value });
  const examples = demo.own(
    exampleButtons({ pt: 'Multiplique z por:', en: 'Multiply z by:' }, [
      { label: 'i', apply: () => setW([0, 1]) },
      { label: '−1', apply: () => setW([-1, 0]) },
      { label: '2', apply: () => setW([2, 0]) },
      { label: '½', apply: () => setW([0.5, 0]) },
      {
        label: { pt: '1/z (o inverso)', en: '1/z (the inverse)' },
        apply: () => {
          const [a, b] = values.z;
          const n = a * a + b * b;
          if (n < 1e-8) return;
          // Inside the plane's range, rounded as typed values are (the URL's four decimals).
          const clamp = (x: number) => Math.max(-MAX_PART, Math.min(MAX_PART, x));
          setW([clamp(Math.round((a / n) * 1e4) / 1e4), clamp(Math.round((-b / n) * 1e4) / 1e4)]);
        },
      },
    ]),
  );
  context.controls.append(
    z.fields.element,
    w.fields.element,
    examples.element,
    h('div', { className: 'button-row' }, triangles.element),
  );

  // ——— Readouts ———
  const body = h('div', { className: 'cx-readouts' });
  context.readouts.append(heading({ pt: 'Valores', en: 'Readouts' }), body);

  const cell = (...parts: (Node | string)[]) => h('td', {}, ...parts);
  const headerCell = (text: Bilingual) => h('th', { scope: 'col' }, t(text));

  return {
    render({ settled }) {
      complexMultiply(product, values.z, values.w);
      const r = complexAbs(values.z),
        s = complexAbs(values.w),
        length = complexAbs(product);
      const phi = complexArg(values.z),
        theta = complexArg(values.w),
        argP = complexArg(product);
      const Z = () => toneName('z', TONES.z),
        W = () => toneName('w', TONES.w),
        P = () => toneName('zw', TONES.product);
      const sum = angleSum(phi, theta);
      const table = h(
        'table',
        { className: 'cx-table' },
        h(
          'thead',
          {},
          h(
            'tr',
            {},
            h(
              'th',
              { scope: 'col' },
              h('span', { className: 'visually-hidden' }, t({ pt: 'número', en: 'number' })),
            ),
            headerCell({ pt: 'comprimento', en: 'length' }),
            headerCell({ pt: 'ângulo', en: 'angle' }),
          ),
        ),
        h(
          'tbody',
          {},
          h(
            'tr',
            {},
            h('th', { scope: 'row' }, Z()),
            cell(`r = ${num(r)}`),
            cell(`φ = ${formatAngle(phi)}`),
          ),
          h(
            'tr',
            {},
            h('th', { scope: 'row' }, W()),
            cell(`s = ${num(s)}`),
            cell(`θ = ${formatAngle(theta)}`),
          ),
          h(
            'tr',
            { className: 'cx-product-row' },
            h('th', { scope: 'row' }, P()),
            cell(`rs = ${num(r)} × ${num(s)} = ${num(r * s)}`),
            cell('φ + θ = ', ...sum.parts),
          ),
        ),
      );
      body.replaceChildren(
        formula(
          P(),
          ' = r e',
          h('sup', {}, 'iφ'),
          ' · s e',
          h('sup', {}, 'iθ'),
          ' = rs e',
          h('sup', {}, 'i(φ+θ)'),
        ),
        table,
        h(
          'h3',
          { className: 'cx-subhead' },
          t({ pt: 'Conferindo pela fórmula', en: 'Checking with the formula' }),
        ),
        formula(P(), ` = (ac − bd) + (ad + bc)i = ${complexText(product)}`),
        formula('|', P(), `| = ${num(length, 3)}`, gap(), 'arg ', P(), ` = ${formatAngle(argP)}`),
      );
      if (settled)
        context.announce(
          `|zw| = ${num(r, 3)} × ${num(s, 3)} = ${num(length, 3)}; arg zw = ${formatAngle(argP)}`,
        );
    },
  };
});
