/**
 * An orientation set by the airplane's three angles, yaw (about Z), pitch (about the new Y) and
 * roll (about the newest X): the intrinsic Z-Y-X convention of `createAirplane`, whose nose is +X.
 * Three AngleSliders in a fieldset, in the ranges eulerFromQuat gives back for 'ZYX' (yaw and roll
 * in [−180°, 180°], pitch in [−90°, 90°]), so the numbers shown are the ones a conversion returns.
 */
import type { quat } from 'gl-matrix';
import { quatFromEuler } from '../../math/euler';
import { degToRad } from '../../math/angle';
import { h } from '../shell/dom';
import { legend } from '../shell/localized';
import type { Bilingual } from '../shell/strings';
import type { DemoScope } from '../demo/runtime';
import { angle, type Schema, type Values } from '../demo/url-state';
import { AngleSlider } from './angle-slider';

/** Yaw, pitch, roll in radians. */
export type YawPitchRoll = readonly [number, number, number];

/** A named pair of orientations, for a preset button. */
export interface PairPreset {
  readonly label: Bilingual;
  readonly a: YawPitchRoll;
  readonly b: YawPitchRoll;
}

/** Yaw, pitch and roll given in degrees. */
export const yprDegrees = (yaw: number, pitch: number, roll: number): YawPitchRoll => [
  degToRad(yaw),
  degToRad(pitch),
  degToRad(roll),
];

export class OrientationSliders {
  readonly element: HTMLFieldSetElement;
  private readonly sliders: readonly [AngleSlider, AngleSlider, AngleSlider];

  constructor(
    title: Bilingual,
    initial: YawPitchRoll,
    onInput: (angles: YawPitchRoll) => void,
    className = '',
  ) {
    const changed = () => onInput(this.angles);
    const slider = (label: Bilingual, axis: 'x' | 'y' | 'z', max: number, value: number) =>
      new AngleSlider({
        label,
        axis,
        minRadians: -max,
        maxRadians: max,
        valueRadians: value,
        onInput: changed,
      });
    this.sliders = [
      slider({ pt: 'Guinada (yaw), em torno de Z', en: 'Yaw, about Z' }, 'z', Math.PI, initial[0]),
      slider(
        {
          pt: 'Arfagem (pitch), em torno do novo Y (+ baixa o nariz)',
          en: 'Pitch, about the new Y (+ lowers the nose)',
        },
        'y',
        Math.PI / 2,
        initial[1],
      ),
      slider(
        { pt: 'Rolagem (roll), em torno do novo X', en: 'Roll, about the new X' },
        'x',
        Math.PI,
        initial[2],
      ),
    ];
    this.element = h(
      'fieldset',
      { className: `orientation-sliders ${className}`.trim() },
      legend(title),
      ...this.sliders.map((s) => s.element),
    );
  }

  get angles(): YawPitchRoll {
    return [this.sliders[0].radians, this.sliders[1].radians, this.sliders[2].radians];
  }

  /** Shows new angles without calling onInput. */
  set(angles: YawPitchRoll): void {
    this.sliders.forEach((s, i) => s.set(angles[i] as number));
  }

  /** The orientation as a unit quaternion: Rz(yaw) Ry(pitch) Rx(roll). */
  quaternion(out: quat): quat {
    return quatFromEuler(out, this.angles, 'ZYX');
  }

  dispose(): void {
    for (const s of this.sliders) s.dispose();
  }
}

/** Two orientations A and B as they are kept in a demo's URL state. */
export interface PairValues {
  ayaw: number;
  apitch: number;
  aroll: number;
  byaw: number;
  bpitch: number;
  broll: number;
}

/** The URL fields of a pair (ayaw, apitch, aroll, byaw, bpitch, broll), in the sliders' ranges. */
export function orientationPairFields(a: YawPitchRoll, b: YawPitchRoll) {
  const turn = (value: number) => angle({ default: value, min: -Math.PI, max: Math.PI });
  const pitch = (value: number) => angle({ default: value, min: -Math.PI / 2, max: Math.PI / 2 });
  return {
    ayaw: turn(a[0]),
    apitch: pitch(a[1]),
    aroll: turn(a[2]),
    byaw: turn(b[0]),
    bpitch: pitch(b[1]),
    broll: turn(b[2]),
  };
}

/** Sliders for two orientations A and B, written into the demo's values as they move. */
export class OrientationPair {
  readonly a: OrientationSliders;
  readonly b: OrientationSliders;

  constructor(
    titles: { readonly a: Bilingual; readonly b: Bilingual },
    private readonly values: PairValues,
    private readonly onChange: () => void,
  ) {
    this.a = new OrientationSliders(titles.a, [values.ayaw, values.apitch, values.aroll], (v) => {
      [values.ayaw, values.apitch, values.aroll] = v;
      onChange();
    });
    this.b = new OrientationSliders(titles.b, [values.byaw, values.bpitch, values.broll], (v) => {
      [values.byaw, values.bpitch, values.broll] = v;
      onChange();
    });
  }

  /** Sets both (sliders and values), then calls onChange once. */
  set(a: YawPitchRoll, b: YawPitchRoll): void {
    [this.values.ayaw, this.values.apitch, this.values.aroll] = a;
    [this.values.byaw, this.values.bpitch, this.values.broll] = b;
    this.a.set(a);
    this.b.set(b);
    this.onChange();
  }

  swap(): void {
    this.set(this.b.angles, this.a.angles);
  }

  /** Both as unit quaternions. */
  quaternions(outA: quat, outB: quat): void {
    this.a.quaternion(outA);
    this.b.quaternion(outB);
  }

  dispose(): void {
    this.a.dispose();
    this.b.dispose();
  }
}

const PAIR_KEYS = ['ayaw', 'apitch', 'aroll', 'byaw', 'bpitch', 'broll'] as const;

/**
 * An OrientationPair for a demo whose state holds the pair's six keys (orientationPairFields): the
 * sliders set them, and follow them when they are set from elsewhere (setState, a link).
 */
export function orientationPairFor<S extends Schema>(
  demo: DemoScope<S>,
  titles: { readonly a: Bilingual; readonly b: Bilingual },
): OrientationPair {
  const values = demo.values as unknown as PairValues;
  // The pair writes the six angles here as its sliders move; they are set from here.
  const keys = {} as PairValues;
  const copy = () => PAIR_KEYS.forEach((key) => (keys[key] = values[key]));
  copy();
  const pair = demo.own(
    new OrientationPair(titles, keys, () =>
      demo.set({ ...keys } as Partial<Values<S>>, { from: follower }),
    ),
  );
  const follower = {
    set() {
      copy();
      pair.a.set([values.ayaw, values.apitch, values.aroll]);
      pair.b.set([values.byaw, values.bpitch, values.broll]);
    },
    dispose() {},
  };
  for (const key of PAIR_KEYS) demo.bind(key as keyof S & string, follower);
  return pair;
}
