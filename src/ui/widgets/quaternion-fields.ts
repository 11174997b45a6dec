/**
 * A quaternion typed as four numbers in the lecture's order, scalar first: p0, p1, p2, p3 for
 * p = p0 + p1 i + p2 j + p3 k. Reads and writes gl-matrix's order [x, y, z, w] = [p1, p2, p3, p0],
 * so the demo never reorders by hand. Any quaternion: nothing is normalized here.
 */
import type { ReadonlyQuat } from 'gl-matrix';
import { NumberFields } from './number-fields';

const SUBSCRIPTS = ['₀', '₁', '₂', '₃'];

export class QuaternionFields {
  readonly fields: NumberFields;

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
}
