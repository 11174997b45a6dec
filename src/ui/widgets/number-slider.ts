/**
 * A plain number control (an interpolation parameter t, a count): a native range input and a typed
 * field side by side, kept in step, like AngleSlider but without units. Bad input gets a message at
 * the field; an out-of-range number is clamped and says so.
 */
import { h, uid } from '../shell/dom';
import { formatNumber, parseTypedNumber } from '../format/format';
import { onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';
import type { DemoScope, NumberKey } from '../demo/runtime';
import type { Schema } from '../demo/url-state';

export interface NumberSliderOptions {
  readonly label: Bilingual;
  readonly min: number;
  readonly max: number;
  /** The range's step, and the typed field's resolution. */
  readonly step: number;
  /** Decimals shown in the field. */
  readonly digits: number;
  readonly value: number;
  readonly onInput: (value: number) => void;
}

export class NumberSlider {
  readonly element: HTMLElement;
  private readonly range: HTMLInputElement;
  private readonly number: HTMLInputElement;
  private readonly labelText: HTMLElement;
  private readonly error: HTMLElement;
  private current: number;
  private errorMessage: Bilingual | null = null;
  private readonly unsubscribe: () => void;

  constructor(private readonly options: NumberSliderOptions) {
    this.current = clamp(options.value, options.min, options.max);
    const id = uid('number');
    this.labelText = h('span', { className: 'label-text' });
    this.range = h('input', {
      type: 'range',
      id,
      className: 'angle-range',
      min: options.min,
      max: options.max,
      step: options.step,
    });
    this.number = h('input', {
      type: 'text',
      inputmode: 'decimal',
      className: 'angle-number',
      'aria-describedby': `${id}-error`,
      autocomplete: 'off',
      spellcheck: 'false',
    });
    this.error = h('span', { className: 'field-error', id: `${id}-error`, role: 'status' });
    this.element = h(
      'div',
      { className: 'angle-slider number-slider' },
      h('label', { for: id }, this.labelText),
      h('div', { className: 'angle-inputs' }, this.range, this.number),
      this.error,
    );
    this.range.addEventListener('input', () => this.set(Number(this.range.value), true));
    this.number.addEventListener('change', () => this.commitTyped());
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  get value(): number {
    return this.current;
  }

  /** Sets the value (clamped); `notify` calls onInput as a person's change would. */
  set(value: number, notify = false): void {
    if (!Number.isFinite(value)) return;
    this.current = clamp(value, this.options.min, this.options.max);
    this.render();
    if (notify) this.options.onInput(this.current);
  }

  dispose(): void {
    this.unsubscribe();
    this.element.remove();
  }

  private commitTyped(): void {
    const typed = parseTypedNumber(this.number.value);
    // A number too large for a double (±∞) is out of range like any other, and clamped.
    if (Number.isNaN(typed)) {
      this.number.setAttribute('aria-invalid', 'true');
      this.errorMessage = {
        pt: 'Digite um número, como 0,25.',
        en: 'Type a number, such as 0.25.',
      };
      this.render();
      return;
    }
    this.number.removeAttribute('aria-invalid');
    const { min, max } = this.options;
    this.errorMessage =
      typed < min || typed > max
        ? {
            pt: `Fora do intervalo de ${formatNumber(min, this.options.digits, 'pt')} a ${formatNumber(max, this.options.digits, 'pt')}: ajustado.`,
            en: `Outside ${formatNumber(min, this.options.digits, 'en')} to ${formatNumber(max, this.options.digits, 'en')}: clamped.`,
          }
        : null;
    this.set(clamp(typed, min, max), true);
    this.number.value = formatNumber(this.current, this.options.digits);
  }

  private render(): void {
    const label = t(this.options.label);
    this.labelText.textContent = label;
    this.range.value = String(this.current);
    this.range.setAttribute('aria-valuetext', formatNumber(this.current, this.options.digits));
    if (document.activeElement !== this.number)
      this.number.value = formatNumber(this.current, this.options.digits);
    this.number.setAttribute('aria-label', label);
    this.error.textContent = this.errorMessage ? t(this.errorMessage) : '';
  }
}

function clamp(value: number, min: number, max: number): number {
  return value < min ? min : value > max ? max : value;
}

/** A NumberSlider for one of a demo's number keys: its range and value from the schema, bound to it. */
export function numberSliderFor<S extends Schema>(
  demo: DemoScope<S>,
  key: NumberKey<S>,
  options: Pick<NumberSliderOptions, 'label' | 'digits'> & { readonly step?: number },
): NumberSlider {
  const { min, max, step } = demo.range(key);
  return demo.control(
    key,
    (value, input) =>
      new NumberSlider({
        ...options,
        min,
        max,
        step: options.step ?? step ?? (max - min) / 100,
        value: value as number,
        onInput: input as (value: number) => void,
      }),
  );
}
