/**
 * "Números complexos": ℂ = {a + bi}, the length |a + bi| = √(a² + b²), the sum (the
 * parallelogram) and the product (ac − bd) + (ad + bc)i, with live numbers. The reader drags or
 * types z and w; the readouts already hint at the next slides: |zw| = |z||w| and the angles add.
 */
import 'katex/dist/katex.min.css';
import { complexAbs, complexAdd, complexArg, complexMultiply } from '../../math/complex';
import { h } from '../../ui/shell/dom';
import { formatAngle } from '../../ui/format/format';
import { heading } from '../../ui/shell/localized';
import { t } from '../../ui/shell/strings';
import { boolean, complex, defineState } from '../../ui/demo/url-state';
import { mountDemo } from '../../ui/demo/runtime';
import { toggleFor } from '../../ui/widgets/controls';
import { ComplexPlane, rgba, TONES } from '../../ui/widgets/complex-plane';
import { exampleButtons, pointsZW, TYPED_STEP } from '../../ui/widgets/complex-point';
import {
  angleSum,
  complexText,
  continued,
  factor,
  formula,
  num,
  toneName,
  gap,
} from '../../ui/widgets/complex-readouts';

/** The parts a and b stay within ±MAX_PART (the view zooms out to hold what is typed). */
const MAX_PART = 100;

const STATE = defineState({
  z: complex({ default: [1.5, 0.5], min: -MAX_PART, max: MAX_PART, step: TYPED_STEP }),
  w: complex({ default: [0.5, 1], min: -MAX_PART, max: MAX_PART, step: TYPED_STEP }),
  sum: boolean({ default: true }),
  product: boolean({ default: true }),
});

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  const sum: [number, number] = [0, 0];
  const product: [number, number] = [0, 0];

  const { z, w } = pointsZW(demo, {
    maxPart: MAX_PART,
    legends: ['z = a + bi', 'w = c + di'],
  });

  demo.view(
    new ComplexPlane(context.stage, {
      label: {
        pt: 'O plano complexo com os pontos z e w, a soma z + w no canto do paralelogramo que eles formam, e o produto zw.',
        en: 'The complex plane with the points z and w, their sum z + w at the far corner of the parallelogram they span, and the product zw.',
      },
      halfHeight: 2.7,
      halfWidth: 2.9,
      handles: [z.handle, w.handle],
      fit: () => [values.z, values.w, sum],
      draw: ({ painter }) => {
        const a = values.z,
          b = values.w;
        if (values.sum) {
          painter.fill([[0, 0], a, sum, b], rgba(TONES.sum, 0.08));
          painter.segment(a, sum, 1.5, rgba(TONES.w, 0.7), [6, 5]);
          painter.segment(b, sum, 1.5, rgba(TONES.z, 0.7), [6, 5]);
          painter.arrow([0, 0], sum, 2.5, rgba(TONES.sum));
        }
        if (values.product) painter.arrow([0, 0], product, 3, rgba(TONES.product));
        painter.arrow([0, 0], a, 3, rgba(TONES.z), 12, 9);
        painter.arrow([0, 0], b, 3, rgba(TONES.w), 12, 9);
      },
      labels: () => [
        { text: 'z', at: values.z, tone: TONES.z },
        { text: 'w', at: values.w, tone: TONES.w },
        ...(values.sum ? [{ text: 'z + w', at: sum, tone: TONES.sum }] : []),
        ...(values.product ? [{ text: 'zw', at: product, tone: TONES.product }] : []),
      ],
    }),
  );

  // ——— Controls ———
  const showSum = toggleFor(demo, 'sum', { pt: 'Mostrar z + w', en: 'Show z + w' });
  const showProduct = toggleFor(demo, 'product', { pt: 'Mostrar zw', en: 'Show zw' });
  const examples = demo.own(
    exampleButtons({ pt: 'Experimente:', en: 'Try:' }, [
      { label: 'z = w = i (i² = −1)', apply: () => demo.set({ z: [0, 1], w: [0, 1] }) },
      {
        label: { pt: 'w = conjugado de z', en: 'w = conjugate of z' },
        apply: () => demo.set({ w: [values.z[0], -values.z[1] + 0] }),
      },
      { label: { pt: 'w = i', en: 'w = i' }, apply: () => demo.set({ w: [0, 1] }) },
    ]),
  );
  context.controls.append(
    z.fields.element,
    w.fields.element,
    h('div', { className: 'button-row' }, showSum.element, showProduct.element),
    examples.element,
  );

  // ——— Readouts ———
  const body = h('div', { className: 'cx-readouts' });
  context.readouts.append(heading({ pt: 'Valores', en: 'Readouts' }), body);

  return {
    render({ settled }) {
      complexAdd(sum, values.z, values.w);
      complexMultiply(product, values.z, values.w);
      const [a, b] = values.z,
        [c, d] = values.w;
      const Z = toneName('z', TONES.z),
        W = () => toneName('w', TONES.w);
      const absZ = complexAbs(values.z),
        absW = complexAbs(values.w),
        absP = complexAbs(product);
      const argZ = complexArg(values.z),
        argW = complexArg(values.w),
        argP = complexArg(product);
      const length = (name: HTMLElement, x: number, y: number, value: number) =>
        formula(
          '|',
          name,
          `| = √(${factor(x)}² + ${factor(y)}²) = ${num(value, 3)}`,
          gap(),
          'arg ',
          name.cloneNode(true),
          ` = ${formatAngle(complexArg([x, y]))}`,
        );
      const P = () => toneName('zw', TONES.product);
      const S = () => toneName('z + w', TONES.sum);
      const angles = angleSum(argZ, argW);
      body.replaceChildren(
        formula(Z, ` = ${complexText(values.z)}`),
        length(toneName('z', TONES.z), a, b, absZ),
        formula(W(), ` = ${complexText(values.w)}`),
        length(W(), c, d, absW),
        h('h3', { className: 'cx-subhead' }, t({ pt: 'Soma', en: 'Sum' })),
        formula(S(), ' = (a + c) + (b + d)i'),
        continued(`= (${num(a)} + ${factor(c)}) + (${num(b)} + ${factor(d)})i`),
        continued(`= ${complexText(sum)}`),
        h('h3', { className: 'cx-subhead' }, t({ pt: 'Produto', en: 'Product' })),
        formula(P(), ' = (ac − bd) + (ad + bc)i'),
        continued(
          `= (${factor(a)}·${factor(c)} − ${factor(b)}·${factor(d)}) + (${factor(a)}·${factor(d)} + ${factor(b)}·${factor(c)})i`,
        ),
        continued(`= ${complexText(product)}`),
        formula(
          '|',
          P(),
          `| = ${num(absP, 3)} = |`,
          toneName('z', TONES.z),
          '|·|',
          W(),
          `| = ${num(absZ, 3)} × ${num(absW, 3)}`,
        ),
        formula(
          'arg ',
          P(),
          ` = ${formatAngle(argP)}`,
          gap(),
          'arg ',
          toneName('z', TONES.z),
          ' + arg ',
          W(),
          ' = ',
          ...angles.parts,
        ),
      );
      if (settled)
        context.announce(
          `z = ${complexText(values.z)}, w = ${complexText(values.w)}, z + w = ${complexText(sum)}, zw = ${complexText(product)}`,
        );
    },
  };
});
