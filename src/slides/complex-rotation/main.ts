/**
 * "Rotação com números complexos": multiplying by c = e^{iθ} keeps lengths and turns the
 * plane by θ. A letter F is turned on the GPU by the complex number itself: the vertex shader
 * (shaders/complex-rotate.vert) takes c as the `u_rotor` uniform and computes (x·a − y·b, x·b + y·a).
 * The reader sets c on the unit circle (or frees its length to see the scaling), and multiplies by
 * c again and again: the powers cⁿ.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import rotateSource from '../../../shaders/complex-rotate.vert?raw';
import { createGpuMesh } from '../../gl/buffers';
import { createLetterF } from '../../gl/geometry';
import {
  complexAbs,
  complexArg,
  complexFromPolar,
  complexMultiply,
  complexPower,
} from '../../math/complex';
import { wrapAngle } from '../../math/euler';
import type { PlaneRenderer } from '../../gl/plane-renderer';
import type { PlaneView } from '../../gl/plane-view';
import { withResources } from '../../gl/resources';
import { h } from '../../ui/shell/dom';
import { formatAngle, formatNumber } from '../../ui/format/format';
import { actionButton, heading } from '../../ui/shell/localized';
import { t, type Bilingual } from '../../ui/shell/strings';
import { angle, boolean, defineState, integer, number } from '../../ui/demo/url-state';
import { mountDemo, type Animation } from '../../ui/demo/runtime';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { ComplexFields } from '../../ui/widgets/complex-fields';
import {
  ComplexPlane,
  rgb,
  rgba,
  TONES,
  type Complex,
  type PlaneHandle,
} from '../../ui/widgets/complex-plane';
import { exampleButtons } from '../../ui/widgets/complex-point';
import {
  complexText,
  continued,
  factor,
  formula,
  notableAngle,
  num,
  toneName,
  gap,
} from '../../ui/widgets/complex-readouts';
import { prefersReducedMotion, Toggle } from '../../ui/widgets/controls';

/** Where the F stands before any turn: its lower-left corner, and its height. */
export const F_CORNER: Complex = [0.3, 0.15];
export const F_SIZE = 1;
/** The corners of the box around the F. */
const F_BOX: readonly Complex[] = [
  F_CORNER,
  [F_CORNER[0] + 0.68 * F_SIZE, F_CORNER[1]],
  [F_CORNER[0] + 0.68 * F_SIZE, F_CORNER[1] + F_SIZE],
  [F_CORNER[0], F_CORNER[1] + F_SIZE],
];
/** The F's top-right corner, the vertex followed in the readouts. */
const P: Complex = [F_CORNER[0] + 0.68 * F_SIZE, F_CORNER[1] + F_SIZE];
const MIN_R = 0.5;
const MAX_R = 1.5;
const MAX_N = 36;
/** How long one "× c" takes to turn the F, milliseconds. */
const TWEEN_MS = 450;

const STATE = defineState({
  angle: angle({ default: degToRad(30), min: -Math.PI, max: Math.PI }),
  free: boolean({ default: false }),
  r: number({ default: 1, min: MIN_R, max: MAX_R, step: 0.0001 }),
  n: integer({ default: 1, min: 0, max: MAX_N }),
});

mountDemo({
  state: STATE,
  setup(demo) {
    const { context, values } = demo;
    const c: [number, number] = [1, 0];
    const power: [number, number] = [1, 0];
    const turnedP: [number, number] = [0, 0];
    const length = () => (values.free ? values.r : 1);
    const compute = () => {
      complexFromPolar(c, length(), values.angle);
      complexPower(power, c, values.n);
      complexMultiply(turnedP, power, P);
    };

    const setAngle = (radians: number) => demo.set({ angle: wrapAngle(radians) });
    const setLength = (r: number) => demo.set({ r: Math.max(MIN_R, Math.min(MAX_R, r)) });

    const handle: PlaneHandle = {
      id: 'c',
      tone: TONES.w,
      label: { pt: 'O número c', en: 'The number c' },
      get keys() {
        return values.free ? ('cartesian' as const) : ('polar' as const);
      },
      get: () => c,
      move: (to, how) => {
        const a = complexArg(to);
        // Drags land on tenths of a degree (and hundredths of length); keys step from where c was.
        setAngle(how === 'drag' ? degToRad(Math.round((a * 1800) / Math.PI) / 10) : a);
        if (values.free) {
          const r = complexAbs(to);
          setLength(how === 'drag' ? Math.round(r * 100) / 100 : r);
        }
      },
    };

    // While "× c" plays, the F turns from cⁿF to cⁿ⁺¹F along t ↦ cᵗ (|c|ᵗ e^{iθt}); at rest t = n.
    let shownPower = values.n;
    /** The step shown turning, to the power `turnTo`. */
    let turn: Animation | null = null;
    let turnTo = 0;
    const shownRotor: [number, number] = [1, 0];
    const shownP: [number, number] = [0, 0];
    const rotorAt = (out: [number, number], t: number) => {
      if (t === values.n) return ((out[0] = power[0]), (out[1] = power[1]), out);
      const r = length() ** t;
      out[0] = r * Math.cos(values.angle * t);
      out[1] = r * Math.sin(values.angle * t);
      return out;
    };
    const ghost = new Float64Array(2);
    const plane = demo.view(
      new ComplexPlane(context.stage, {
        label: {
          pt: 'Uma letra F girada pelo número complexo c no vertex shader, com as cópias anteriores esmaecidas, o ponto c no círculo unitário e o caminho do canto p do F.',
          en: 'A letter F turned by the complex number c in the vertex shader, its earlier copies faded, the point c on the unit circle and the path of the F’s corner p.',
        },
        halfHeight: 1.9,
        halfWidth: 2.0,
        unitCircle: 'strong',
        handles: [handle],
        // The F as it is now, and c: a growing F makes the view zoom out.
        fit: () => [
          c,
          ...F_BOX.map((corner) => {
            const out: [number, number] = [0, 0];
            complexMultiply(out, power, corner);
            return out;
          }),
        ],
        meshes: withResources(
          (gl) => createGpuMesh(gl, createLetterF(rgb(TONES.shape), F_CORNER, F_SIZE)),
          (_gl, shape, renderer: PlaneRenderer, view: PlaneView) => {
            // c⁰F, c¹F, … faded, then cⁿF: the same mesh each time, only u_rotor changes.
            for (let k = 0; k < Math.min(values.n, Math.ceil(shownPower)); k++) {
              complexPower(ghost, c, k);
              renderer.drawRotated(shape, ghost, view, k === 0 ? 0.22 : 0.12);
            }
            renderer.drawRotated(shape, rotorAt(shownRotor, shownPower), view, 1);
          },
        ),
        draw: ({ painter }) => {
          // The path of p through the powers: r^t e^{iθt} p for t from 0 to n (a circle when |c| = 1).
          const steps = Math.max(8, Math.ceil(Math.abs(values.angle * shownPower) / degToRad(3)));
          const trail: Complex[] = [];
          for (let i = 0; i <= steps; i++) {
            const s = (shownPower * i) / steps;
            const turn: Complex = [
              length() ** s * Math.cos(values.angle * s),
              length() ** s * Math.sin(values.angle * s),
            ];
            const point: [number, number] = [0, 0];
            complexMultiply(point, turn, P);
            trail.push(point);
          }
          if (shownPower > 0) painter.stroke(trail, 1.5, rgba('#3d434b', 0.7), { dash: [5, 4] });
          painter.disc(P, 4, rgba('#3d434b'));
          complexMultiply(shownP, rotorAt(shownRotor, shownPower), P);
          painter.disc(shownP, 4.5, rgba('#1d2126'));
          // c itself, its angle, and cⁿ when it is not c.
          painter.arc([0, 0], 0.3, 0, values.angle, 2, rgba(TONES.w, 0.9));
          if (values.n !== 1 && complexAbs(power) < 2.6)
            painter.arrow([0, 0], power, 2, rgba(TONES.w, 0.45), 10, 5);
          painter.arrow([0, 0], c, 3, rgba(TONES.w), 12, 9);
        },
        labels: () => {
          // c¹ is written c.
          const superscript = values.n === 1 ? '' : powerText(values.n);
          const half = values.angle / 2;
          return [
            { text: 'c', at: c, tone: TONES.w },
            {
              text: 'θ',
              at: [0.46 * Math.cos(half), 0.46 * Math.sin(half)],
              tone: TONES.w,
              offset: [0, 0],
            },
            { text: 'p', at: P, offset: [10, -10] },
            { text: `c${superscript}p`, at: shownP, offset: [12, 12] },
            ...(values.n !== 1 && complexAbs(power) < 2.6
              ? [{ text: `c${superscript}`, at: power, tone: TONES.w }]
              : []),
          ];
        },
      }),
    );

    // ——— Controls ———
    const slider = angleSliderFor(demo, 'angle', {
      label: { pt: 'Ângulo θ de c', en: 'Angle θ of c' },
    });
    const free = demo.bind(
      'free',
      new Toggle(
        { pt: 'Deixar |c| diferente de 1', en: 'Let |c| differ from 1' },
        values.free,
        (on) => demo.set(on ? { free: on } : { free: on, r: 1 }),
      ),
    );
    const fields = demo.own(
      new ComplexFields({
        name: 'c',
        tone: TONES.w,
        legend: { pt: 'c (arraste ou digite)', en: 'c (drag or type)' },
        polarNames: ['r', 'θ'],
        // Any a + bi is taken: its direction gives θ, and its length is held or limited below.
        maxPart: Infinity,
        minRadius: MIN_R,
        maxRadius: MAX_R,
        fixedRadius: () => (values.free ? null : 1),
        onCommit: (typed, polar): Bilingual | undefined => {
          if (polar) {
            setAngle(polar.angle);
            if (values.free) setLength(polar.r);
            return;
          }
          const r = complexAbs(typed);
          if (r === 0)
            return {
              pt: 'O zero não tem direção (e apagaria o F): c ficou como estava.',
              en: 'Zero has no direction (and would wipe out the F): c stays as it was.',
            };
          setAngle(complexArg(typed));
          if (values.free) setLength(r);
          if (!values.free && Math.abs(r - 1) > 5e-5)
            return {
              pt: `Com |c| = 1, usei c/|c|: mesmo ângulo, comprimento 1 (o digitado tinha ${formatNumber(r, 3, 'pt')}).`,
              en: `With |c| = 1, c/|c| was used: the same angle, length 1 (the typed one had ${formatNumber(r, 3, 'en')}).`,
            };
          if (values.free && (r < MIN_R || r > MAX_R))
            return {
              pt: `|c| vai de ${formatNumber(MIN_R, 1, 'pt')} a ${formatNumber(MAX_R, 1, 'pt')}: ajustei mantendo o ângulo.`,
              en: `|c| goes from ${formatNumber(MIN_R, 1, 'en')} to ${formatNumber(MAX_R, 1, 'en')}: adjusted, keeping the angle.`,
            };
        },
      }),
    );
    const setPower = (n: number) => {
      turn?.stop();
      const from = shownPower;
      demo.set({ n: Math.max(0, Math.min(MAX_N, n)) });
      // One step is shown turning (unless the reader asked for less motion).
      if (prefersReducedMotion() || Math.abs(values.n - from) !== 1) return;
      const to = values.n;
      turnTo = to;
      // Only the picture moves: the plane is redrawn, the readouts (already at n) are not.
      turn = demo.animate((elapsed) => {
        const progress = Math.min(1, elapsed / TWEEN_MS);
        const eased = progress * progress * (3 - 2 * progress);
        shownPower = progress >= 1 ? to : from + (to - from) * eased;
        plane.requestRender();
        return progress < 1;
      });
    };
    const again = actionButton(
      { pt: '× c de novo', en: '× c again' },
      () => setPower(values.n + 1),
      'times-c',
    );
    const undo = actionButton({ pt: '÷ c', en: '÷ c' }, () => setPower(values.n - 1), 'divide-c');
    const restart = actionButton(
      { pt: 'Voltar a c¹', en: 'Back to c¹' },
      () => setPower(1),
      'restart-c',
    );
    const powerNote = h('p', { className: 'power-note', 'aria-live': 'off' });
    const examples = demo.own(
      exampleButtons({ pt: 'Exemplos de c:', en: 'Examples of c:' }, [
        {
          label: () => `i = e^(i·${notableAngle(90, 'π/2')})`,
          apply: () => example(degToRad(90), 1, 1),
        },
        {
          label: () =>
            t({
              pt: `e^(i·${notableAngle(72, '2π/5')}): 5 passos dão a volta`,
              en: `e^(i·${notableAngle(72, '2π/5')}): 5 steps go round`,
            }),
          apply: () => example(degToRad(72), 1, 5),
        },
        {
          label: () =>
            t({
              pt: `0,9 e^(i·${notableAngle(40, '2π/9')}): espiral`,
              en: `0.9 e^(i·${notableAngle(40, '2π/9')}): a spiral`,
            }),
          apply: () => example(degToRad(40), 0.9, 8),
        },
      ]),
    );
    function example(radians: number, r: number, n: number): void {
      demo.set({ angle: wrapAngle(radians), free: r !== 1, r, n });
    }
    context.controls.append(
      slider.element,
      fields.element,
      h('div', { className: 'button-row' }, free.element),
      h(
        'div',
        { className: 'power-controls' },
        h('div', { className: 'button-row' }, again, undo, restart),
        powerNote,
      ),
      examples.element,
    );

    // ——— Readouts ———
    const body = h('div', { className: 'cx-readouts' });
    context.readouts.append(heading({ pt: 'Valores', en: 'Readouts' }), body);
    // The shader, with the uniform it gets now.
    const uniform = h('code', { className: 'rotor-value' });
    const shaderCaption = h('span', { className: 'shader-caption' });
    context.wide.append(
      h(
        'details',
        { className: 'shader-panel', open: true },
        h('summary', {}, shaderCaption),
        h('pre', { className: 'shader-uniform', tabindex: 0 }, uniform),
        h('pre', { className: 'shader-source', tabindex: 0 }, h('code', {}, rotateSource.trim())),
      ),
    );

    return {
      render({ cause, settled, changed }) {
        // Any change but the step shown turning ends it: the picture shows the state as it now is.
        if (turn?.running && (values.n !== turnTo || [...changed].some((key) => key !== 'n')))
          turn.stop();
        if (!turn?.running) shownPower = values.n;
        compute();
        fields.write(c, cause !== 'preferences');
        const n = values.n;
        const superscript = powerText(n);
        const [a, b] = power;
        const C = () => toneName('c', TONES.w);
        const Cn = () => toneName(`c${superscript}`, TONES.w);
        const r = length();
        const nTimes = n * values.angle;
        const wrapped = Math.abs(wrapAngle(nTimes) - nTimes) > 1e-9;
        body.replaceChildren(
          formula(C(), ` = ${complexText(c, 3)}`),
          formula(
            '|',
            C(),
            `| = ${num(r, 2)}`,
            gap(),
            'arg ',
            C(),
            ` = θ = ${formatAngle(values.angle)}`,
          ),
          h('h3', { className: 'cx-subhead' }, t({ pt: 'Potência', en: 'Power' }) + ` n = ${n}`),
          formula(Cn(), ` = ${complexText(power, 3)}`),
          formula('|', Cn(), `| = |c|${superscript} = ${num(complexAbs(power), 3)}`),
          formula(
            'arg ',
            Cn(),
            ` = ${n}·θ = ${formatAngle(nTimes)}`,
            wrapped
              ? h('span', { className: 'cx-wrap' }, ` ≡ ${formatAngle(wrapAngle(nTimes))}`)
              : '',
          ),
          h('h3', { className: 'cx-subhead' }, t({ pt: 'Um vértice', en: 'One vertex' })),
          formula(`p = x + yi = ${complexText(P)}`),
          formula(`c${superscript}p = (x·a − y·b) + (x·b + y·a)i`),
          continued(
            `= (${factor(P[0])}·${factor(a, 3)} − ${factor(P[1])}·${factor(b, 3)}) + (${factor(P[0])}·${factor(b, 3)} + ${factor(P[1])}·${factor(a, 3)})i`,
          ),
          continued(`= ${complexText(turnedP, 3)}`),
          formula(
            `|p| = ${num(complexAbs(P), 3)}`,
            gap(),
            `|c${superscript}p| = ${num(complexAbs(turnedP), 3)}`,
          ),
        );
        if (r !== 1) {
          const stretch = r ** n;
          body.append(
            h(
              'p',
              { className: 'scale-note' },
              t({
                pt: `|c| = ${num(r)}: além de girar, cada multiplicação estica o F por ${num(r)} (a área, por ${num(r * r)}). Depois de ${n} vezes, por |c|${superscript} = ${num(stretch, 3)}. Só os números de comprimento 1 giram sem deformar.`,
                en: `|c| = ${num(r)}: besides turning, each multiplication stretches the F by ${num(r)} (its area by ${num(r * r)}). After ${n} times, by |c|${superscript} = ${num(stretch, 3)}. Only numbers of length 1 turn without distorting.`,
              }),
            ),
          );
        }
        powerNote.textContent = t({
          pt: `Mostrando c${superscript}F: o F multiplicado por c ${n === 1 ? 'uma vez' : `${n} vezes`}.`,
          en: `Showing c${superscript}F: the F multiplied by c ${n === 1 ? 'once' : `${n} times`}.`,
        });
        again.disabled = n >= MAX_N;
        undo.disabled = n <= 0;
        uniform.textContent = `uniform vec2 u_rotor; // = vec2(${glsl(a)}, ${glsl(b)}), c${superscript}`;
        shaderCaption.textContent = t({
          pt: 'O vertex shader que gira o F (shaders/complex-rotate.vert): cada vértice x + yi é multiplicado por u_rotor = a + bi.',
          en: 'The vertex shader that turns the F (shaders/complex-rotate.vert): each vertex x + yi is multiplied by u_rotor = a + bi.',
        });
        if (settled)
          context.announce(
            `c = ${complexText(c, 3)}, n = ${n}, c${superscript} = ${complexText(power, 3)}`,
          );
      },
    };
  },
});

/** A float as GLSL writes it, 3 decimals, never -0.000. */
function glsl(x: number): string {
  const text = x.toFixed(3);
  return text === '-0.000' ? '0.000' : text;
}

/** n as a superscript: ⁰ … ³⁶. */
function powerText(n: number): string {
  const digits = '⁰¹²³⁴⁵⁶⁷⁸⁹';
  return String(n)
    .split('')
    .map((d) => digits[Number(d)] ?? d)
    .join('');
}
