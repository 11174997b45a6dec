/**
 * A plain number control (an interpolation parameter t, a count): a SliderField without units,
 * shown to a fixed number of decimals.
 */
import { formatNumber, parseTypedNumber } from '../format/format';
import type { Bilingual } from '../shell/strings';
import type { DemoScope, NumberKey } from '../demo/runtime';
import type { Schema } from '../demo/url-state';
import { SliderField } from './slider-field';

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

export class NumberSlider extends SliderField {
  constructor(options: NumberSliderOptions) {
    const { min, max, digits } = options;
    const format = (value: number, language?: 'pt' | 'en') => formatNumber(value, digits, language);
    super(
      options,
      {
        shown: (value) => value,
        fromShown: (shown) => shown,
        step: () => options.step,
        digits: () => digits,
        // A number too large for a double (±∞) is out of range like any other, and clamped.
        parse: (text) => {
          const value = parseTypedNumber(text);
          return Number.isNaN(value) ? { refusal: () => NOT_A_NUMBER } : { value };
        },
        outOfRange: () => ({
          pt: `Fora do intervalo de ${format(min, 'pt')} a ${format(max, 'pt')}: ajustado.`,
          en: `Outside ${format(min, 'en')} to ${format(max, 'en')}: clamped.`,
        }),
        valueText: (value) => format(value),
        fieldName: (label) => label,
      },
      'number',
      'angle-slider number-slider',
    );
    this.render();
  }

  get value(): number {
    return this.current;
  }
}

const NOT_A_NUMBER: Bilingual = {
  pt: 'Digite um número, como 0,25.',
  en: 'Type a number, such as 0.25.',
};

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
