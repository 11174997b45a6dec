/**
 * A complex number typed two ways: as a + bi, and in polar form by its length r = |z| and angle
 * φ = arg z (in the reader's units). Each row commits as a whole, on Enter or when focus leaves it,
 * and only if its text changed; a bad entry is refused with a message under its row.
 */
import { complexAbs, complexArg, complexFromPolar } from '../../math/complex';
import type { Complex } from '../format/complex-text';
import { h, uid } from '../shell/dom';
import {
  formatAngle,
  formatNumber,
  parseTypedAngle,
  parseTypedNumber,
  radiansToUnits,
} from '../format/format';
import { getUnits, onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';
import { withSuperscripts } from './complex-readouts';
import { angleRefusal, numberRefusal } from './typed-input';

export interface PolarInput {
  readonly r: number;
  readonly angle: number;
}

export interface ComplexFieldsOptions {
  /** The number's name: 'z'. */
  readonly name: string;
  /** The names of its length and angle in the polar row: ['r', 'φ'] unless said. */
  readonly polarNames?: readonly [string, string];
  readonly tone: string;
  /** Text, or text per language; `^(…)` is written as a superscript. */
  readonly legend: Bilingual | string;
  /** Each of a and b is kept within ±maxPart (Infinity: the demo limits what it takes itself). */
  readonly maxPart: number;
  /** r is kept within [minRadius, maxRadius]. */
  readonly maxRadius: number;
  readonly minRadius?: number;
  /** While this gives a number, |z| is held at it: r is shown but cannot be typed. */
  readonly fixedRadius?: () => number | null;
  /**
   * The reader typed z (and, from the polar row, its r and angle as typed). May return a note to
   * show under the row (what was done with the entry, e.g. normalized).
   */
  readonly onCommit: (z: Complex, polar: PolarInput | null) => Bilingual | undefined;
}

interface Row {
  readonly element: HTMLElement;
  readonly inputs: readonly HTMLInputElement[];
  readonly message: HTMLElement;
  shown: string;
  text: { readonly value: Bilingual; readonly kind: 'error' | 'note' } | null;
}

const NOT_A_NUMBER: Bilingual = {
  pt: 'Digite um número em cada campo (como 0,5 ou −1,2).',
  en: 'Type a number in each field (such as 0.5 or −1.2).',
};

export class ComplexFields {
  readonly element: HTMLElement;
  private readonly legendText: HTMLElement;
  private readonly cartesian: Row;
  private readonly polar: Row;
  private readonly unitText: HTMLElement;
  private value: Complex = [0, 0];
  private readonly unsubscribe: () => void;

  constructor(private readonly options: ComplexFieldsOptions) {
    const field = (className: string) =>
      h('input', {
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        className: `number-field ${className}`,
      });
    const name = () => {
      const element = h('span', { className: 'cx-name', style: `--tone: ${options.tone}` });
      element.textContent = options.name;
      return element;
    };
    const [lengthName, angleName] = options.polarNames ?? ['r', 'φ'];
    const re = field('cx-re'),
      im = field('cx-im'),
      r = field('cx-r'),
      angle = field('cx-angle');
    this.unitText = h('span', { className: 'unit', 'aria-hidden': 'true' });
    this.cartesian = this.row(
      'cx-cartesian',
      [re, im],
      h(
        'span',
        { className: 'cx-line' },
        name(),
        ' = ',
        re,
        ' + ',
        im,
        h('span', { className: 'cx-i' }, 'i'),
      ),
      () => this.commitCartesian(),
    );
    this.polar = this.row(
      'cx-polar',
      [r, angle],
      h(
        'span',
        { className: 'cx-line' },
        h('span', { className: 'cx-symbol' }, `${lengthName} = |`, name(), '| = '),
        r,
        h('span', { className: 'cx-symbol cx-gap' }, `${angleName} = arg `, name(), ' = '),
        angle,
        this.unitText,
      ),
      () => this.commitPolar(),
    );
    this.legendText = h('legend', {});
    this.element = h(
      'fieldset',
      { className: 'complex-fields' },
      this.legendText,
      this.cartesian.element,
      this.polar.element,
    );
    this.unsubscribe = onPreferencesChange(() => this.render(true));
    this.render(true);
  }

  /** Shows z in both rows; a row being typed in is left alone unless `force`. */
  write(z: Complex, force = false): void {
    this.value = [z[0], z[1]];
    this.fill(force);
  }

  /** Shows z in both rows, even one being typed in (as a control bound to a demo's key). */
  set(z: Complex): void {
    this.write(z, true);
  }

  dispose(): void {
    this.unsubscribe();
  }

  private row(
    className: string,
    inputs: readonly HTMLInputElement[],
    line: HTMLElement,
    commit: () => void,
  ): Row {
    const messageId = uid('cx-message');
    const message = h('p', { className: 'field-error', id: messageId, role: 'status' });
    for (const input of inputs) input.setAttribute('aria-describedby', messageId);
    const element = h('div', { className: `cx-row ${className}`, role: 'group' }, line, message);
    const row: Row = { element, inputs, message, shown: '', text: null };
    const text = () => inputs.map((input) => input.value).join('\u0000');
    const commitIfChanged = () => {
      if (text() !== row.shown) commit();
    };
    for (const input of inputs)
      input.addEventListener('keydown', (event) => {
        if (event.key === 'Enter') commitIfChanged();
      });
    element.addEventListener('focusout', (event) => {
      const next = event.relatedTarget as Node | null;
      if (!next || !element.contains(next)) commitIfChanged();
    });
    return row;
  }

  private commitCartesian(): void {
    const row = this.cartesian;
    const values = this.read(row);
    if (!values) return;
    const max = this.options.maxPart;
    const clamped = values.map((v) => Math.max(-max, Math.min(max, v)));
    const note = this.options.onCommit([clamped[0] as number, clamped[1] as number], null);
    const outside = clamped.some((v, i) => v !== values[i]);
    this.say(
      row,
      outside
        ? {
            pt: `Cada parte vai de −${short(max, 'pt')} a ${short(max, 'pt')}: ajustei para caber.`,
            en: `Each part goes from −${short(max, 'en')} to ${short(max, 'en')}: adjusted to fit.`,
          }
        : (note ?? null),
      'note',
    );
    this.fill(true);
  }

  private commitPolar(): void {
    const row = this.polar;
    const values = this.read(row);
    if (!values) return;
    const [typedR = 0, angle = 0] = values; // the angle in radians (read by parseTypedAngle)
    const fixed = this.options.fixedRadius?.() ?? null;
    const lengthName = this.options.polarNames?.[0] ?? 'r';
    if (fixed === null && typedR < 0) {
      row.inputs[0]?.setAttribute('aria-invalid', 'true');
      this.say(
        row,
        {
          pt: `${lengthName} é um comprimento: não pode ser negativo. (Para apontar ao contrário, some 180° ao ângulo.)`,
          en: `${lengthName} is a length: it cannot be negative. (To point the other way, add 180° to the angle.)`,
        },
        'error',
      );
      return;
    }
    const min = this.options.minRadius ?? 0,
      max = this.options.maxRadius;
    const r = fixed ?? Math.max(min, Math.min(max, typedR));
    const note = this.options.onCommit(complexFromPolar(new Float64Array(2), r, angle) as Complex, {
      r,
      angle,
    });
    const wrapped = Math.abs(angle) > Math.PI + 1e-9 && r > 0;
    this.say(
      row,
      fixed === null && r !== typedR
        ? {
            pt: `${lengthName} vai de ${short(min, 'pt')} a ${short(max, 'pt')}: ajustei para ${formatNumber(r, 2, 'pt')}.`,
            en: `${lengthName} goes from ${short(min, 'en')} to ${short(max, 'en')}: set to ${formatNumber(r, 2, 'en')}.`,
          }
        : (note ??
            (wrapped
              ? {
                  pt: `Ângulos que diferem por voltas inteiras dão o mesmo ponto: mostro o equivalente entre ${formatAngle(-Math.PI, undefined, 'pt')} e ${formatAngle(Math.PI, undefined, 'pt')}.`,
                  en: `Angles that differ by whole turns give the same point: shown as the one between ${formatAngle(-Math.PI, undefined, 'en')} and ${formatAngle(Math.PI, undefined, 'en')}.`,
                }
              : null)),
      'note',
    );
    this.fill(true);
  }

  /** The row's numbers, or null with the bad fields marked and a message. */
  private read(row: Row): number[] | null {
    // The polar row's second field is an angle, read (and refused) by the site's rule for angles.
    const angleAt = row === this.polar ? 1 : -1;
    const values = row.inputs.map((input, i) =>
      i === angleAt ? parseTypedAngle(input.value) : parseTypedNumber(input.value),
    );
    values.forEach((value, i) => {
      if (!Number.isFinite(value)) row.inputs[i]?.setAttribute('aria-invalid', 'true');
      else row.inputs[i]?.removeAttribute('aria-invalid');
    });
    const bad = values.findIndex((value) => !Number.isFinite(value));
    if (bad >= 0) {
      const typed = values[bad] as number;
      this.say(
        row,
        bad === angleAt ? angleRefusal(typed) : numberRefusal(typed, NOT_A_NUMBER),
        'error',
      );
    }
    return bad < 0 ? values : null;
  }

  private say(row: Row, text: Bilingual | null, kind: 'error' | 'note'): void {
    row.text = text ? { value: text, kind } : null;
    this.renderMessages();
  }

  private renderMessages(): void {
    for (const row of [this.cartesian, this.polar]) {
      row.message.textContent = row.text ? t(row.text.value) : '';
      row.message.className = row.text?.kind === 'note' ? 'field-note' : 'field-error';
    }
  }

  private fill(force: boolean): void {
    const z = this.value;
    const r = complexAbs(z);
    const angle = complexArg(z);
    const degrees = getUnits() === 'deg';
    const put = (row: Row, numbers: readonly string[]) => {
      const focused = row.inputs.some((input) => input === document.activeElement);
      if (focused && !force) return;
      row.inputs.forEach((input, i) => {
        input.value = numbers[i] ?? '';
        input.removeAttribute('aria-invalid');
      });
      row.shown = row.inputs.map((input) => input.value).join('\u0000');
    };
    put(this.cartesian, [formatNumber(z[0], 2), formatNumber(z[1], 2)]);
    put(this.polar, [formatNumber(r, 2), formatNumber(radiansToUnits(angle), degrees ? 1 : 3)]);
    const fixed = this.options.fixedRadius?.() ?? null;
    const radius = this.polar.inputs[0];
    if (radius) {
      radius.readOnly = fixed !== null;
      radius.classList.toggle('fixed', fixed !== null);
      const name = this.options.name;
      const [lengthName] = this.options.polarNames ?? ['r', 'φ'];
      radius.setAttribute(
        'aria-label',
        t({ pt: `Comprimento ${lengthName} de ${name}`, en: `Length ${lengthName} of ${name}` }) +
          (fixed !== null ? t({ pt: ' (fixo)', en: ' (fixed)' }) : ''),
      );
    }
  }

  private render(force: boolean): void {
    const name = this.options.name;
    const angleName = this.options.polarNames?.[1] ?? 'φ';
    this.legendText.replaceChildren(
      ...withSuperscripts(
        typeof this.options.legend === 'string' ? this.options.legend : t(this.options.legend),
      ),
    );
    const degrees = getUnits() === 'deg';
    this.unitText.textContent = degrees ? '°' : 'rad';
    const [re, im, , angle] = [...this.cartesian.inputs, ...this.polar.inputs];
    re?.setAttribute('aria-label', t({ pt: `Parte real de ${name}`, en: `Real part of ${name}` }));
    im?.setAttribute(
      'aria-label',
      t({ pt: `Parte imaginária de ${name}`, en: `Imaginary part of ${name}` }),
    );
    angle?.setAttribute(
      'aria-label',
      `${t({ pt: `Ângulo ${angleName} de ${name}`, en: `Angle ${angleName} of ${name}` })} (${degrees ? t('degrees') : t('radians')})`,
    );
    this.cartesian.element.setAttribute(
      'aria-label',
      t({ pt: `${name} na forma a + bi`, en: `${name} as a + bi` }),
    );
    this.polar.element.setAttribute(
      'aria-label',
      t({ pt: `${name} na forma polar`, en: `${name} in polar form` }),
    );
    this.renderMessages();
    this.fill(force);
  }
}

/** A limit as short as it can be written: 2, 2,5, 0,25. */
function short(x: number, language: 'pt' | 'en'): string {
  const digits = Number.isInteger(x) ? 0 : Number.isInteger(x * 10) ? 1 : 2;
  return formatNumber(x, digits, language);
}
