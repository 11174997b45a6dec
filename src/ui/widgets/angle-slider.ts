/**
 * An angle control: a SliderField in the reader's units (degrees or radians), with the unit beside
 * the field and, for an axis-bound angle, the axis's colour swatch and letter. Its spoken value
 * carries the unit.
 */
import { h } from '../shell/dom';
import { formatAngle, parseTypedAngle, radiansToUnits, unitsToRadians } from '../format/format';
import { getUnits } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';
import { angleRefusal } from './typed-input';
import type { DemoScope, NumberKey } from '../demo/runtime';
import type { Schema } from '../demo/url-state';
import { SliderField, type SliderScale } from './slider-field';

export interface AngleSliderOptions {
  readonly label: Bilingual;
  readonly minRadians: number;
  readonly maxRadians: number;
  readonly valueRadians: number;
  /** Colour swatch and letter for an axis-bound angle (colour is never the only cue). */
  readonly axis?: 'x' | 'y' | 'z';
  readonly onInput: (radians: number) => void;
}

const degrees = () => getUnits() === 'deg';

/** Angles in radians, shown and typed in the reader's units. */
const ANGLE_SCALE: SliderScale = {
  shown: radiansToUnits,
  fromShown: unitsToRadians,
  step: () => (degrees() ? 0.5 : 0.005),
  digits: () => (degrees() ? 1 : 3),
  // Refused: no angle, or beyond 1000 turns.
  parse: (text) => {
    const radians = parseTypedAngle(text);
    return Number.isFinite(radians) ? { value: radians } : { refusal: () => angleRefusal(radians) };
  },
  outOfRange: (radians) => ({
    pt: `Fora do intervalo: ajustado para ${formatAngle(radians, undefined, 'pt')}.`,
    en: `Out of range: set to ${formatAngle(radians, undefined, 'en')}.`,
  }),
  valueText: (radians) => formatAngle(radians),
  fieldName: (label) => `${label} (${degrees() ? t('degrees') : t('radians')})`,
};

export class AngleSlider extends SliderField {
  private readonly unitText: HTMLElement;
  private readonly swatch: HTMLElement;

  constructor(options: AngleSliderOptions) {
    const swatch = h('span', { className: 'axis-tag', 'aria-hidden': 'true' });
    const unitText = h('span', { className: 'unit', 'aria-hidden': 'true' });
    const { minRadians: min, maxRadians: max, valueRadians: value } = options;
    super({ ...options, min, max, value }, ANGLE_SCALE, 'angle', 'angle-slider', {
      before: swatch,
      after: unitText,
    });
    this.swatch = swatch;
    this.unitText = unitText;
    this.showAxis(options.axis);
    this.render();
  }

  get radians(): number {
    return this.current;
  }

  /** Renames the slider, and changes or removes its axis swatch (when the axis it turns about changes). */
  setLabel(label: Bilingual, axis?: 'x' | 'y' | 'z'): void {
    this.label = label;
    this.showAxis(axis);
    this.render();
  }

  private showAxis(axis: 'x' | 'y' | 'z' | undefined): void {
    this.swatch.className = axis ? `axis-tag axis-${axis}` : 'axis-tag';
    this.swatch.hidden = !axis;
    this.swatch.textContent = axis ? axis.toUpperCase() : '';
  }

  protected override render(): void {
    super.render();
    this.unitText.textContent = degrees() ? '°' : 'rad';
  }
}

/** An AngleSlider for one of a demo's angle keys: its range and value from the schema, bound to it. */
export function angleSliderFor<S extends Schema>(
  demo: DemoScope<S>,
  key: NumberKey<S>,
  options: Pick<AngleSliderOptions, 'label' | 'axis'>,
): AngleSlider {
  const { min, max } = demo.range(key);
  return demo.control(
    key,
    (value, input) =>
      new AngleSlider({
        ...options,
        minRadians: min,
        maxRadians: max,
        valueRadians: value as number,
        onInput: input as (radians: number) => void,
      }),
  );
}
