/**
 * "A fórmula de Euler": e^{iφ} = cos φ + i sin φ is the point of the unit circle at angle
 * φ, with cos φ and sin φ as its shadows on the axes; scaled by r it is z = r e^{iφ}, the polar form
 * of any complex number. The reader turns φ (slider, drag on the circle, play) and drags z.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { complexAbs, complexArg, complexFromPolar } from '../../math/complex';
import { wrapAngle } from '../../math/euler';
import { snapComplex } from '../../ui/format/complex-text';
import { h } from '../../ui/shell/dom';
import { formatAngle } from '../../ui/format/format';
import { heading } from '../../ui/shell/localized';
import { t } from '../../ui/shell/strings';
import { angle, defineState, number } from '../../ui/demo/url-state';
import { mountDemo, type Animation } from '../../ui/demo/runtime';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { ComplexFields } from '../../ui/widgets/complex-fields';
import { ComplexPlane, rgba, TONES, type PlaneHandle } from '../../ui/widgets/complex-plane';
import { DRAG_STEP, exampleButtons } from '../../ui/widgets/complex-point';
import {
  complexText,
  continued,
  factor,
  formula,
  num,
  polar,
  sup,
  toneName,
  gap,
  notableAngle,
} from '../../ui/widgets/complex-readouts';
import { PlayPause } from '../../ui/widgets/controls';

const MAX_R = 1.8;
/** Degrees per second while playing. */
const SPEED = 40;
/** A drag nearer 0 than this keeps the angle it had (the origin has none). */
const NO_ANGLE = 0.02;

const STATE = defineState({
  phi: angle({ default: degToRad(40), min: -Math.PI, max: Math.PI }),
  r: number({ default: 1.5, min: 0, max: MAX_R, step: 0.0001 }),
});

/** e^{iφ}: 'e' then a superscript iφ. */
const eToTheIPhi = () => h('span', { className: 'cx-exp' }, 'e', sup('iφ'));

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  const unit: [number, number] = [1, 0];
  const z: [number, number] = [0, 0];

  const setAngle = (radians: number) => demo.set({ phi: wrapAngle(radians) });
  const unitHandle: PlaneHandle = {
    id: 'u',
    tone: TONES.z,
    label: { pt: 'Ponto e^(iφ) no círculo unitário', en: 'Point e^(iφ) on the unit circle' },
    keys: 'polar',
    get: () => unit,
    move: (to, how) => {
      // Dragged to a tenth of a degree; a key turns by whole steps from where it was.
      const a = complexArg(to);
      setAngle(how === 'drag' ? degToRad(Math.round((a * 1800) / Math.PI) / 10) : a);
    },
  };
  const zHandle: PlaneHandle = {
    id: 'z',
    tone: TONES.sum,
    label: { pt: 'Ponto z = r e^(iφ)', en: 'Point z = r e^(iφ)' },
    get: () => z,
    move: (to) => {
      const snapped = snapComplex(to, DRAG_STEP);
      const r = Math.min(MAX_R, complexAbs(snapped));
      demo.set({ r: Math.round(r * 100) / 100 });
      if (r > NO_ANGLE) setAngle(degToRad(Math.round((complexArg(snapped) * 1800) / Math.PI) / 10));
    },
  };

  demo.view(
    new ComplexPlane(context.stage, {
      label: {
        pt: 'O círculo unitário com o ponto e elevado a iφ, suas projeções cos φ no eixo real e sin φ no eixo imaginário, e o ponto z = r e^(iφ) na mesma direção.',
        en: 'The unit circle with the point e to the iφ, its projections cos φ on the real axis and sin φ on the imaginary axis, and the point z = r e^(iφ) in the same direction.',
      },
      halfHeight: 1.95,
      halfWidth: 2.05,
      unitCircle: 'strong',
      handles: [zHandle, unitHandle],
      draw: ({ painter }) => {
        const [c, s] = unit;
        // The right triangle 0, cos φ, e^{iφ}: its sides are cos φ and sin φ, its long side 1.
        painter.fill([[0, 0], [c, 0], unit], rgba(TONES.z, 0.07));
        painter.segment(unit, [c, 0], 1.5, rgba(TONES.cos, 0.8), [5, 4]);
        painter.segment(unit, [0, s], 1.5, rgba(TONES.sin, 0.8), [5, 4]);
        painter.segment([0, 0], [c, 0], 6, rgba(TONES.cos, 0.85));
        painter.segment([0, 0], [0, s], 6, rgba(TONES.sin, 0.85));
        // |z| = r: the circle of radius r, and the ray through e^{iφ} out to z.
        if (values.r > 0.01) painter.circle([0, 0], values.r, 1.25, rgba(TONES.sum, 0.45), [6, 5]);
        const outside = values.r >= 1;
        const drawZ = () => painter.arrow([0, 0], z, 3, rgba(TONES.sum), 12, 9);
        const drawUnit = () => painter.arrow([0, 0], unit, 3, rgba(TONES.z), 12, 9);
        if (outside) {
          drawZ();
          drawUnit();
        } else {
          drawUnit();
          drawZ();
        }
        const arcRadius = 0.32;
        painter.arc([0, 0], arcRadius, 0, values.phi, 2, rgba('#3d434b', 0.85));
      },
      labels: () => {
        const [c, s] = unit;
        const mid = values.phi / 2;
        return [
          // Both points are on one ray: e^{iφ} is named to its side, z beyond its end.
          { text: 'e', sup: 'iφ', at: unit, tone: TONES.z, offset: [-22 * s, 22 * c] },
          { text: 'z', at: z, tone: TONES.sum, offset: [14 * c + 10 * s, 14 * s - 10 * c] },
          { text: 'φ', at: [0.5 * Math.cos(mid), 0.5 * Math.sin(mid)], offset: [0, 0] },
          { text: 'cos φ', at: [c / 2, 0], tone: TONES.cos, offset: [0, s >= 0 ? -16 : 16] },
          { text: 'sin φ', at: [0, s / 2], tone: TONES.sin, offset: [c >= 0 ? -30 : 30, 0] },
        ];
      },
    }),
  );

  // ——— Controls ———
  const slider = angleSliderFor(demo, 'phi', { label: { pt: 'Ângulo φ', en: 'Angle φ' } });
  // Not settled while playing (the URL is written when it stops).
  let turning: Animation | null = null;
  const play = demo.own(
    new PlayPause((on) => {
      turning?.stop();
      if (!on) return;
      let last = 0;
      turning = demo.animate((elapsed) => {
        const dt = Math.min(0.1, (elapsed - last) / 1000);
        last = elapsed;
        demo.set({ phi: wrapAngle(values.phi + degToRad(SPEED) * dt) }, { settled: false });
      });
    }),
  );

  const fields = demo.own(
    new ComplexFields({
      name: 'z',
      tone: TONES.sum,
      legend: { pt: 'z = r e^(iφ) (arraste ou digite)', en: 'z = r e^(iφ) (drag or type)' },
      maxPart: MAX_R,
      maxRadius: MAX_R,
      onCommit: (typed, polarForm) => {
        const r = polarForm ? polarForm.r : complexAbs(typed);
        demo.set({ r: Math.min(MAX_R, r) });
        if (r > 0) setAngle(polarForm ? polarForm.angle : complexArg(typed));
        if (!polarForm && r > MAX_R)
          return {
            pt: `O comprimento fica até ${num(MAX_R, 1)}: ajustei r mantendo o ângulo.`,
            en: `The length goes up to ${num(MAX_R, 1)}: r was adjusted, keeping the angle.`,
          };
      },
    }),
  );
  // In radians the buttons say π/2 and π, as the formulas do.
  const notable = (degrees: number, radians: string) => () =>
    `φ = ${notableAngle(degrees, radians)}`;
  const examples = demo.own(
    exampleButtons({ pt: 'Ângulos notáveis:', en: 'Notable angles:' }, [
      { label: notable(0, '0'), apply: () => setAngle(0) },
      { label: notable(90, 'π/2'), apply: () => setAngle(degToRad(90)) },
      { label: notable(180, 'π'), apply: () => setAngle(Math.PI) },
      { label: notable(-90, '−π/2'), apply: () => setAngle(degToRad(-90)) },
    ]),
  );
  context.controls.append(
    slider.element,
    h('div', { className: 'button-row' }, play.element),
    examples.element,
    fields.element,
  );

  // ——— Readouts ———
  const body = h('div', { className: 'cx-readouts' });
  context.readouts.append(heading({ pt: 'Valores', en: 'Readouts' }), body);

  return {
    render({ settled }) {
      complexFromPolar(unit, 1, values.phi);
      complexFromPolar(z, values.r, values.phi);
      fields.write(z, settled);
      const [c, s] = unit;
      const cos = toneName('cos φ', TONES.cos, true),
        sin = toneName('sin φ', TONES.sin, true);
      const U = () => toneName('', TONES.z);
      const unitName = () => {
        const name = U();
        name.append(eToTheIPhi());
        return name;
      };
      const Z = () => toneName('z', TONES.sum);
      body.replaceChildren(
        formula(`φ = ${formatAngle(values.phi)}`),
        formula(cos, ` = ${num(c, 3)}`, gap(), sin, ` = ${num(s, 3)}`),
        formula(unitName(), ' = ', cos.cloneNode(true), ' + i ', sin.cloneNode(true)),
        continued(`= ${complexText(unit, 3)}`),
        formula(
          '|',
          unitName(),
          `|² = cos²φ + sin²φ = ${num(c * c, 3)} + ${num(s * s, 3)} = ${num(c * c + s * s, 3)}`,
        ),
        h('h3', { className: 'cx-subhead' }, t({ pt: 'Forma polar', en: 'Polar form' })),
        formula(Z(), ' = r ', eToTheIPhi(), ' = ', polar(values.r, values.phi)),
        continued(
          `= r cos φ + i r sin φ = ${factor(values.r)}·${factor(c, 3)} + i·${factor(values.r)}·${factor(s, 3)}`,
        ),
        continued(`= ${complexText(z, 3)}`),
        formula(
          '|',
          Z(),
          `| = r = ${num(values.r)}`,
          gap(),
          'arg ',
          Z(),
          ` = φ = ${formatAngle(values.phi)}`,
        ),
      );
      if (values.r === 0)
        body.append(
          h(
            'p',
            { className: 'field-note' },
            t({
              pt: 'Com r = 0, z é a origem: qualquer ângulo serve.',
              en: 'With r = 0, z is the origin: any angle will do.',
            }),
          ),
        );
      if (settled)
        context.announce(
          `φ = ${formatAngle(values.phi)}, cos φ = ${num(c, 3)}, sin φ = ${num(s, 3)}, z = ${complexText(z, 3)}`,
        );
    },
  };
});
