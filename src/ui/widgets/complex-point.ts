/**
 * One complex number the reader sets, both ways at once: a point to drag on the plane and the
 * fields to type it in. Dragged values are rounded to hundredths and typed ones to the URL's four
 * decimals, so what is shown is what a copied link reopens.
 */
import { snapComplex, type Complex } from '../format/complex-text';
import { h } from '../shell/dom';
import { t, type Bilingual } from '../shell/strings';
import { onPreferencesChange } from '../shell/preferences';
import type { DemoScope } from '../demo/runtime';
import type { ComplexTuple, Schema, Values } from '../demo/url-state';
import { ComplexFields } from './complex-fields';
import { TONES, type PlaneHandle } from './complex-plane';
import { withSuperscripts } from './complex-readouts';

/** What a drag or a key gives is rounded to this (tidy numbers to read). */
export const DRAG_STEP = 0.01;
/** What is typed is rounded to this (the URL's precision). */
export const TYPED_STEP = 0.0001;

export interface ComplexPointOptions {
  readonly id: string;
  readonly name: string;
  readonly tone: string;
  /** The point's accessible name: "Ponto z". */
  readonly label: Bilingual;
  /** The fields' legend: "z (arraste ou digite)". */
  /** Text, or text per language; `^(…)` is written as a superscript. */
  readonly legend: Bilingual | string;
  /** The names of the length and angle in the polar fields (r and φ unless said). */
  readonly polarNames?: readonly [string, string];
  /** |a| and |b| stay within this. */
  readonly maxPart: number;
  get(): Complex;
  /** Stores the new value, saves the URL and redraws. */
  set(z: Complex): void;
}

export interface ComplexPoint {
  readonly handle: PlaneHandle;
  readonly fields: ComplexFields;
}

function clampParts(z: Complex, max: number): [number, number] {
  const clamp = (x: number) => Math.max(-max, Math.min(max, x));
  return [clamp(z[0]), clamp(z[1])];
}

export function complexPoint(options: ComplexPointOptions): ComplexPoint {
  const { maxPart } = options;
  const handle: PlaneHandle = {
    id: options.id,
    tone: options.tone,
    label: options.label,
    get: options.get,
    move: (to) => options.set(snapComplex(clampParts(to, maxPart), DRAG_STEP)),
  };
  const fields = new ComplexFields({
    name: options.name,
    tone: options.tone,
    legend: options.legend,
    ...(options.polarNames ? { polarNames: options.polarNames } : {}),
    maxPart,
    maxRadius: maxPart,
    // The fields keep a and b (and r) within ±maxPart themselves.
    onCommit: (z) => {
      options.set(snapComplex(z, TYPED_STEP));
      return undefined;
    },
  });
  return { handle, fields };
}

/**
 * A row of buttons that each set the demo to an example (as real buttons, in both languages; a label
 * may be a function, asked again when the language or units change, and `^(…)` is a superscript).
 */
export function exampleButtons(
  caption: Bilingual,
  examples: readonly {
    readonly label: Bilingual | string | (() => string);
    readonly apply: () => void;
  }[],
): { readonly element: HTMLElement; dispose(): void } {
  const title = h('p', { className: 'examples-caption' });
  const buttons = examples.map((example) => {
    const button = h('button', { type: 'button' });
    button.addEventListener('click', example.apply);
    return { button, label: example.label };
  });
  const render = () => {
    title.textContent = t(caption);
    for (const { button, label } of buttons)
      button.replaceChildren(
        ...withSuperscripts(
          typeof label === 'string' ? label : typeof label === 'function' ? label() : t(label),
        ),
      );
  };
  render();
  const unsubscribe = onPreferencesChange(render);
  const element = h(
    'div',
    { className: 'examples' },
    title,
    h('div', { className: 'button-row' }, ...buttons.map((b) => b.button)),
  );
  return { element, dispose: unsubscribe };
}

/** A demo's keys that hold a complex number. */
export type ComplexKey<S extends Schema> = {
  [K in keyof S]: Values<S>[K] extends ComplexTuple ? K : never;
}[keyof S] &
  string;

/**
 * The point and fields for one of a demo's complex keys (named after it): what is dragged or typed
 * sets the key, and the fields show the key's value wherever it was set from.
 */
export function complexPointFor<S extends Schema>(
  demo: DemoScope<S>,
  key: ComplexKey<S>,
  options: Omit<ComplexPointOptions, 'id' | 'name' | 'get' | 'set'>,
): ComplexPoint {
  const point = complexPoint({
    ...options,
    id: key,
    name: key,
    get: () => demo.values[key] as Complex,
    set: (z) => demo.set({ [key]: z } as Partial<Values<S>>),
  });
  point.fields.set(demo.values[key] as Complex);
  demo.bind(key, point.fields);
  return point;
}

/** The points z and w that the sum and product slides offer, kept in the keys z and w. */
export function pointsZW<S extends Schema>(
  demo: DemoScope<S>,
  options: {
    readonly maxPart: number;
    /** The two groups of fields' legends, e.g. 'z = a + bi' and 'w = c + di'. */
    readonly legends: readonly [string, string];
    /** The names of w's length and angle (r and φ unless said). */
    readonly wPolarNames?: readonly [string, string];
  },
): { readonly z: ComplexPoint; readonly w: ComplexPoint } {
  const { maxPart, legends, wPolarNames } = options;
  return {
    z: complexPointFor(demo, 'z' as ComplexKey<S>, {
      tone: TONES.z,
      legend: legends[0],
      label: { pt: 'Ponto z', en: 'Point z' },
      maxPart,
    }),
    w: complexPointFor(demo, 'w' as ComplexKey<S>, {
      tone: TONES.w,
      legend: legends[1],
      label: { pt: 'Ponto w', en: 'Point w' },
      ...(wPolarNames ? { polarNames: wPolarNames } : {}),
      maxPart,
    }),
  };
}
