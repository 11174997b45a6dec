/**
 * A quaternion typed as four numbers in the lecture's order, scalar first: p0, p1, p2, p3 for
 * p = p0 + p1 i + p2 j + p3 k. Reads and writes gl-matrix's order [x, y, z, w] = [p1, p2, p3, p0],
 * so the demo never reorders by hand. Any quaternion: nothing is normalized here.
 */
import type { ReadonlyQuat } from 'gl-matrix';
import type { DemoScope } from '../demo/runtime';
import type { QuatTuple, Schema, Values } from '../demo/url-state';
import { fieldset, paragraph } from '../shell/localized';
import { onPreferencesChange } from '../shell/preferences';
import type { Bilingual } from '../shell/strings';
import { NumberFields } from './number-fields';

const SUBSCRIPTS = ['₀', '₁', '₂', '₃'];

export class QuaternionFields {
  readonly fields: NumberFields;
  /** What `set` last showed, shown again (in the new decimal mark) when the language changes. */
  private value: ReadonlyQuat | null = null;
  private readonly unsubscribe: () => void;

  /** `name` is the quaternion's letter (p, q, r); `limit` bounds each component (typed). */
  constructor(
    readonly name: string,
    onCommit: () => void,
    readonly limit = 1000,
  ) {
    this.fields = new NumberFields(
      SUBSCRIPTS.map((s) => `${name}${s}`),
      'quaternion-fields',
      onCommit,
    );
    this.unsubscribe = onPreferencesChange(() => {
      if (this.value) this.write(this.value);
    });
  }

  get element(): HTMLElement {
    return this.fields.element;
  }

  /** The typed quaternion in gl-matrix order, or null (the message shown at the fields). */
  read(): [number, number, number, number] | null {
    const typed = this.fields.read();
    if (!typed) return null;
    const [s = 0, x = 0, y = 0, z = 0] = typed;
    if ([s, x, y, z].some((c) => Math.abs(c) > this.limit)) {
      this.fields.fail(
        {
          pt: `Use componentes entre −${this.limit} e ${this.limit}.`,
          en: `Use components between −${this.limit} and ${this.limit}.`,
        },
        true,
      );
      return null;
    }
    this.fields.fail(null);
    return [x, y, z, s];
  }

  /** Shows q (gl-matrix order) scalar first; the field being typed in is kept unless `force`. */
  write(q: ReadonlyQuat, digits = 3, force = false): void {
    this.fields.write([q[3], q[0], q[1], q[2]], digits, force);
  }

  /** Shows q, the field being typed in kept (as a control bound to a demo's key). */
  set(q: ReadonlyQuat): void {
    this.value = q;
    this.write(q);
  }

  dispose(): void {
    this.unsubscribe();
    this.fields.dispose();
  }
}

/** A demo's keys that hold a quaternion. */
export type QuaternionKey<S extends Schema> = {
  [K in keyof S]: Values<S>[K] extends QuatTuple ? K : never;
}[keyof S] &
  string;

/**
 * The fields of some of a demo's quaternion keys (each named after its key), in a fieldset under
 * `legend`, then `caption` and `after`. What is typed sets the key; each key's value is shown
 * wherever it was set from (the field being typed in is kept as typed).
 */
export function quaternionFieldset<S extends Schema>(
  demo: DemoScope<S>,
  keys: readonly QuaternionKey<S>[],
  options: { readonly limit: number; readonly legend: Bilingual; readonly caption: Bilingual },
  ...after: HTMLElement[]
): HTMLElement {
  const editors = keys.map((key) => {
    const fields: QuaternionFields = new QuaternionFields(
      key,
      () => {
        const typed = fields.read();
        if (typed) demo.set({ [key]: typed } as Partial<Values<S>>);
      },
      options.limit,
    );
    fields.set(demo.values[key] as QuatTuple);
    return demo.bind(key, fields);
  });
  return fieldset(
    options.legend,
    ...editors.map((e) => e.element),
    paragraph(options.caption, 'readout-caption'),
    ...after,
  );
}
