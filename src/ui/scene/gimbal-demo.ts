/**
 * The gimbal demo both Euler-angle slides share: the rig (gimbal-rig.ts) with its controls (the
 * sequence, one slider per ring, reset, go to the lock, traces) and its readouts (the distance to
 * the lock, the angles, the airplane's quaternion). A slide adds what is its own around them.
 *
 * The state lives in the URL (`gimbalFields`): the sequence, the three angles and whether the traces
 * are drawn; every readout is a function of it.
 */
import type { quat } from 'gl-matrix';
import { AXIS_ORDERS, isProperEuler, wrapAngle } from '../../math/euler';
import {
  gimbalFrames,
  lockAngle,
  lockSign,
  nearestLockBeta,
  type AxisOrder,
  type RingIndex,
} from '../../math/gimbal';
import { h } from '../shell/dom';
import { formatAngle, radiansToUnits } from '../format/format';
import { actionButton, heading, legend } from '../shell/localized';
import {
  GimbalRig,
  LOCK_THRESHOLD,
  MOTION_NAMES,
  RING_ANGLES,
  tracedPoint,
  type Angles,
} from './gimbal-rig';
import { t, type Bilingual } from '../shell/strings';
import { angle, boolean, choice } from '../demo/url-state';
import type { DemoScope, RenderInfo } from '../demo/runtime';
import { angleSliderFor, type AngleSlider } from '../widgets/angle-slider';
import { Choice, toggleFor } from '../widgets/controls';
import { QuaternionReadout } from '../widgets/readouts';

/** The URL fields of a gimbal demo, with the slide's defaults (angles in radians). */
export function gimbalFields(defaults: {
  seq: AxisOrder;
  alpha: number;
  beta: number;
  gamma: number;
}) {
  const range = { min: -Math.PI, max: Math.PI };
  return {
    seq: choice(AXIS_ORDERS, defaults.seq),
    alpha: angle({ default: defaults.alpha, ...range }),
    beta: angle({ default: defaults.beta, ...range }),
    gamma: angle({ default: defaults.gamma, ...range }),
    traces: boolean({ default: true }),
  };
}

/** The state's key for each ring's angle, outer to inner. */
const RING_KEYS = ['alpha', 'beta', 'gamma'] as const;

const RING_PLACE: readonly Bilingual[] = [
  { pt: 'anel externo', en: 'outer ring' },
  { pt: 'anel do meio', en: 'middle ring' },
  { pt: 'anel interno', en: 'inner ring' },
];

/** The sequence's product, e.g. "Rz(α) Ry(β) Rx(γ)". */
export function orderProductText(order: AxisOrder): string {
  return [0, 1, 2]
    .map((k) => `R${(order[k] as string).toLowerCase()}(${RING_ANGLES[k]})`)
    .join(' ');
}

/** What a ring does, e.g. "α — outer ring, about Z (yaw)". */
function ringLabel(order: AxisOrder, ring: RingIndex): Bilingual {
  const letter = order[ring] as 'X' | 'Y' | 'Z';
  const motion = MOTION_NAMES[letter];
  const place = RING_PLACE[ring] as Bilingual;
  return {
    pt: `${RING_ANGLES[ring]} — ${place.pt}, em torno de ${letter} (${motion.pt})`,
    en: `${RING_ANGLES[ring]} — ${place.en}, about ${letter} (${motion.en})`,
  };
}

export interface GimbalDemoOptions {
  /** What the canvas shows, for screen readers. */
  readonly label: Bilingual;
  /** Where the camera starts (radians). */
  readonly view?: { readonly azimuth: number; readonly elevation: number };
  /** Name the rings' motions (guinada, arfagem, rolagem) in the 3D view too. */
  readonly motionNames?: boolean;
  /** After the reader picks a sequence in the selector. */
  readonly onSequenceChosen?: () => void;
}

/** The state a gimbal demo reads and sets (`gimbalFields`). */
export type GimbalSchema = ReturnType<typeof gimbalFields>;

/** A gimbal demo in a slide's runtime: the slide calls `render` first in its own render. */
export class GimbalDemo<S extends GimbalSchema = GimbalSchema> {
  readonly rig: GimbalRig;
  /** The orientation of the airplane (gl-matrix order), kept up to date. */
  readonly orientation = new Float64Array(4);
  readonly sequenceControl: HTMLElement;
  readonly ringControls: HTMLElement;
  readonly buttons: HTMLElement;
  readonly lockReadout: HTMLElement;
  readonly orientationReadout: HTMLElement;
  private readonly sliders: AngleSlider[];
  private readonly badges: HTMLElement[] = [];
  private readonly tags: HTMLElement[] = [];
  private readonly quaternion: QuaternionReadout;
  private readonly meter: HTMLMeterElement;
  private readonly meterText: HTMLElement;
  private readonly status: HTMLElement;
  private readonly anglesLine: HTMLElement;
  private readonly productLine: HTMLElement;
  private readonly tracesNote: HTMLElement;
  private readonly frames: readonly [quat, quat, quat] = [
    new Float64Array(4),
    new Float64Array(4),
    new Float64Array(4),
  ];
  private readonly demo: DemoScope<GimbalSchema>;

  /** `scope`: the slide's, whose state has the gimbal's fields (and maybe more). */
  constructor(scope: DemoScope<S>, options: GimbalDemoOptions) {
    // Sound: the gimbal reads and sets only its own keys, which every such state has.
    const demo = scope as unknown as DemoScope<GimbalSchema>;
    this.demo = demo;
    const values = demo.values;
    this.rig = demo.own(
      new GimbalRig(demo.context.stage, {
        label: options.label,
        order: values.seq,
        angles: this.angles(),
        traces: values.traces,
        motionNames: options.motionNames ?? false,
        ...(options.view ? { view: options.view } : {}),
        onDrag: ([alpha, beta, gamma]) => demo.set({ alpha, beta, gamma }),
      }),
    );

    this.sequenceControl = demo.control(
      'seq',
      (order, input) =>
        new Choice<AxisOrder>(
          { pt: 'Sequência (intrínseca)', en: 'Sequence (intrinsic)' },
          AXIS_ORDERS.map((order) => ({
            value: order,
            label: isProperEuler(order)
              ? { pt: `${order} — Euler próprio`, en: `${order} — proper Euler` }
              : { pt: `${order} — Tait–Bryan`, en: `${order} — Tait–Bryan` },
          })),
          order,
          (chosen) => {
            input(chosen);
            options.onSequenceChosen?.();
          },
        ),
    ).element;

    this.sliders = ([0, 1, 2] as const).map((k) => {
      // The label follows the sequence: read through getters at every render.
      const label: Bilingual = {
        get pt() {
          return ringLabel(values.seq, k).pt;
        },
        get en() {
          return ringLabel(values.seq, k).en;
        },
      };
      const slider = angleSliderFor(demo, RING_KEYS[k], { label });
      // The ring's colour (its axis's) and number beside its name (colour is never the only cue).
      const tag = h('span', { className: 'ring-tag', 'aria-hidden': 'true' }, `${k + 1}`);
      this.tags.push(tag);
      const badge = h('span', { className: 'lock-badge', hidden: true });
      slider.element.querySelector('label')?.prepend(tag);
      slider.element.querySelector('label')?.append(badge);
      slider.element.classList.add('ring-slider', `ring-${k + 1}`);
      this.badges.push(badge);
      return slider;
    });
    this.ringControls = h(
      'fieldset',
      { className: 'ring-controls' },
      legend({ pt: 'Anéis, de fora para dentro', en: 'Rings, outside in' }),
      ...this.sliders.map((s) => s.element),
    );

    this.buttons = h(
      'div',
      { className: 'button-row' },
      actionButton({ pt: 'Levar ao travamento', en: 'Go to the lock' }, () =>
        demo.set({ beta: nearestLockBeta(values.beta, values.seq) }),
      ),
      actionButton({ pt: 'Zerar os ângulos', en: 'Reset the angles' }, () =>
        demo.set({ alpha: 0, beta: 0, gamma: 0 }),
      ),
      toggleFor(demo, 'traces', { pt: 'Mostrar os caminhos', en: 'Show the paths' }).element,
    );

    // The distance to the lock.
    const meterLabel = heading({ pt: 'Distância ao travamento', en: 'Distance to the lock' });
    meterLabel.id = 'lock-meter-label';
    this.meter = h('meter', {
      className: 'lock-meter',
      min: 0,
      max: 90,
      low: 10,
      optimum: 90,
      'aria-labelledby': 'lock-meter-label',
    });
    this.meterText = h('span', { className: 'lock-distance' });
    this.status = h('p', { className: 'lock-status' });
    this.anglesLine = h('p', { className: 'readout-line' });
    this.lockReadout = h(
      'section',
      { className: 'lock-readout' },
      meterLabel,
      h('div', { className: 'lock-gauge' }, this.meter, this.meterText),
      this.status,
      this.anglesLine,
    );

    this.productLine = h('p', { className: 'readout-line formula-line' });
    this.tracesNote = h('p', { className: 'readout-caption traces-note' });
    this.quaternion = demo.own(new QuaternionReadout());
    this.orientationReadout = h(
      'section',
      {},
      heading({ pt: 'Orientação do avião', en: 'The airplane’s orientation' }),
      this.productLine,
      this.quaternion.element,
      this.tracesNote,
    );
  }

  /** The angles (α, β, γ) in radians. */
  angles(): Angles {
    const { alpha, beta, gamma } = this.demo.values;
    return [alpha, beta, gamma];
  }

  /** Moves the rig to the state and writes the readouts (announced once settled). */
  render({ changed, settled }: RenderInfo): void {
    const order = this.demo.values.seq;
    const angles = this.angles();
    if (changed.has('seq')) this.rig.setOrder(order);
    if (RING_KEYS.some((key) => changed.has(key))) this.rig.setAngles(angles);
    if (changed.has('traces')) this.rig.setTraces(this.demo.values.traces);
    // Re-render the sliders' labels and colours (they follow the sequence).
    this.sliders.forEach((slider, k) => slider.set(angles[k] as number));
    this.tags.forEach((tag, k) => {
      tag.className = `ring-tag axis-${(order[k] as string).toLowerCase()}`;
    });
    gimbalFrames(this.frames, angles, order);
    this.orientation.set(this.frames[2]);
    this.quaternion.set(this.orientation);
    this.productLine.textContent = t(
      {
        pt: 'R = {product} (o anel externo à esquerda)',
        en: 'R = {product} (the outer ring leftmost)',
      },
      { product: orderProductText(order) },
    );

    const distance = lockAngle(angles, order);
    const locked = distance < LOCK_THRESHOLD;
    this.meter.max = radiansToUnits(Math.PI / 2);
    this.meter.low = radiansToUnits(Math.PI / 18);
    this.meter.optimum = this.meter.max;
    this.meter.value = radiansToUnits(locked ? 0 : distance);
    this.meterText.textContent = formatAngle(locked ? 0 : distance);
    this.meter.setAttribute('aria-valuetext', formatAngle(locked ? 0 : distance));
    this.lockReadout.classList.toggle('locked', locked);
    const sign = lockSign(angles, order);
    const combination = sign > 0 ? 'α + γ' : 'α − γ';
    const combined = wrapAngle(angles[0] + sign * angles[2]);
    const lockBeta = formatAngle(nearestLockBeta(angles[1], order));
    const outer = `α (${order[0]})`,
      inner = `γ (${order[2]})`;
    this.status.textContent = locked
      ? t(
          {
            pt: 'Travado: os anéis {outer} e {inner} giram em torno da mesma reta. Um grau de liberdade se perdeu: só {combination} = {value} importa.',
            en: 'Locked: rings {outer} and {inner} turn about the same line. A degree of freedom is lost: only {combination} = {value} matters.',
          },
          { outer, inner, combination, value: formatAngle(combined) },
        )
      : t(
          distance < Math.PI / 18
            ? {
                pt: 'Perto do travamento (β = {lock}): os eixos de {outer} e {inner} quase se alinham.',
                en: 'Close to the lock (β = {lock}): the axes of {outer} and {inner} almost line up.',
              }
            : {
                pt: 'Livre: os três anéis giram em torno de três eixos diferentes. O travamento mais próximo é em β = {lock}.',
                en: 'Free: the three rings turn about three different axes. The nearest lock is at β = {lock}.',
              },
          { outer, inner, lock: lockBeta },
        );
    this.status.classList.toggle('locked', locked);
    // The combination only means something at (or near) the lock.
    const near = distance < Math.PI / 18;
    this.anglesLine.textContent =
      `α = ${formatAngle(angles[0])}, β = ${formatAngle(angles[1])}, γ = ${formatAngle(angles[2])}` +
      (near ? `; ${combination} = ${formatAngle(combined)}` : '');
    this.sliders.forEach((slider, k) => {
      const flagged = locked && k !== 1;
      slider.element.classList.toggle('locked', flagged);
      const badge = this.badges[k] as HTMLElement;
      badge.hidden = !flagged;
      badge.textContent = flagged
        ? t(
            { pt: 'travado com {other}', en: 'locked with {other}' },
            { other: k === 0 ? 'γ' : 'α' },
          )
        : '';
    });
    const traced = tracedPoint(order).name;
    this.tracesNote.textContent = this.demo.values.traces
      ? t(
          {
            pt: 'Caminhos {point}: girando só α (escuro, contínuo) e só γ (magenta, tracejado). No travamento os dois coincidem.',
            en: 'Paths {point}: turning α alone (dark, solid) and γ alone (magenta, dashed). At the lock they coincide.',
          },
          { point: t(traced) },
        )
      : '';
    if (settled)
      this.demo.context.announce(`${this.meterText.textContent}. ${this.status.textContent}`);
  }
}
