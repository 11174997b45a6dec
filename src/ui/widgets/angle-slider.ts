/**
 * An angle control: a slider and a typed number side by side, in the reader's units (degrees or
 * radians), kept in step. The slider is a native range input, so it has the ARIA slider role,
 * arrow/PageUp/PageDown/Home/End keys and touch for free; its spoken value carries the unit.
 */
import { h, uid } from '../shell/dom';
import {
  formatAngle,
  formatNumber,
  parseTypedAngle,
  radiansToUnits,
  unitsToRadians,
} from '../format/format';
import { getUnits, onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';
import { angleRefusal } from './typed-input';
import type { DemoScope, NumberKey } from '../demo/runtime';
import type { Schema } from '../demo/url-state';

export interface AngleSliderOptions {
  readonly label: Bilingual;
  readonly minRadians: number;
  readonly maxRadians: number;
  readonly valueRadians: number;
  /** Colour swatch and letter for an axis-bound angle (colour is never the only cue). */
  readonly axis?: 'x' | 'y' | 'z';
  readonly onInput: (radians: number) => void;
}

export class AngleSlider {
  readonly element: HTMLElement;
  private readonly range: HTMLInputElement;
  private readonly number: HTMLInputElement;
  private readonly labelText: HTMLElement;
  private readonly unitText: HTMLElement;
  private readonly error: HTMLElement;
  private value: number;
  /** The message under the field, made when shown (it follows the language and the units). */
  private errorMessage: (() => Bilingual) | null = null;
  private label: Bilingual;
  private readonly swatch: HTMLElement;
  private readonly unsubscribe: () => void;

  constructor(private readonly options: AngleSliderOptions) {
    this.value = clamp(options.valueRadians, options.minRadians, options.maxRadians);
    const id = uid('angle');
    this.labelText = h('span', { className: 'label-text' });
    this.range = h('input', { type: 'range', id, className: 'angle-range' });
    this.number = h('input', {
      type: 'text',
      inputmode: 'decimal',
      className: 'angle-number',
      'aria-describedby': `${id}-error`,
      autocomplete: 'off',
      spellcheck: 'false',
    });
    this.unitText = h('span', { className: 'unit', 'aria-hidden': 'true' });
    this.error = h('span', { className: 'field-error', id: `${id}-error`, role: 'status' });
    this.label = options.label;
    this.swatch = h('span', { className: 'axis-tag', 'aria-hidden': 'true' });
    this.showAxis(options.axis);
    this.element = h(
      'div',
      { className: 'angle-slider' },
      h('label', { for: id }, this.swatch, this.labelText),
      h('div', { className: 'angle-inputs' }, this.range, this.number, this.unitText),
      this.error,
    );
    this.range.addEventListener('input', () => {
      // A message about typed text is stale once the slider moves.
      this.errorMessage = null;
      this.number.removeAttribute('aria-invalid');
      this.set(unitsToRadians(Number(this.range.value)), true);
    });
    // 'change' fires on Enter and on leaving the field: one commit per edit.
    this.number.addEventListener('change', () => this.commitTyped());
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  get radians(): number {
    return this.value;
  }

  /** Sets the angle (clamped); `notify` calls onInput as a person's change would. */
  set(radians: number, notify = false): void {
    if (!Number.isFinite(radians)) return;
    this.value = clamp(radians, this.options.minRadians, this.options.maxRadians);
    this.render();
    if (notify) this.options.onInput(this.value);
  }

  /** Renames the slider, and changes or removes its axis swatch (when the axis it turns about changes). */
  setLabel(label: Bilingual, axis?: 'x' | 'y' | 'z'): void {
    this.label = label;
    this.showAxis(axis);
    this.render();
  }

  dispose(): void {
    this.unsubscribe();
    this.element.remove();
  }

  private showAxis(axis: 'x' | 'y' | 'z' | undefined): void {
    this.swatch.className = axis ? `axis-tag axis-${axis}` : 'axis-tag';
    this.swatch.hidden = !axis;
    this.swatch.textContent = axis ? axis.toUpperCase() : '';
  }

  private commitTyped(): void {
    const radians = parseTypedAngle(this.number.value);
    if (!Number.isFinite(radians)) {
      // Refused (no angle, or beyond 1000 turns): the value stays, the text stays to be corrected.
      this.number.setAttribute('aria-invalid', 'true');
      this.errorMessage = () => angleRefusal(radians);
      this.render();
      return;
    }
    const min = this.options.minRadians,
      max = this.options.maxRadians;
    this.number.removeAttribute('aria-invalid');
    this.errorMessage =
      radians < min || radians > max
        ? () => ({
            pt: `Fora do intervalo: ajustado para ${formatAngle(this.value, undefined, 'pt')}.`,
            en: `Out of range: set to ${formatAngle(this.value, undefined, 'en')}.`,
          })
        : null;
    this.set(radians, true);
    // Show what was taken (clamped, in canonical notation), even in the focused field.
    this.number.value = formatNumber(radiansToUnits(this.value), getUnits() === 'deg' ? 1 : 3);
  }

  private render(): void {
    const units = getUnits();
    const degrees = units === 'deg';
    this.labelText.textContent = t(this.label);
    this.range.min = String(radiansToUnits(this.options.minRadians));
    this.range.max = String(radiansToUnits(this.options.maxRadians));
    this.range.step = degrees ? '0.5' : '0.005';
    this.range.value = String(radiansToUnits(this.value));
    this.range.setAttribute('aria-valuetext', formatAngle(this.value));
    if (document.activeElement !== this.number) {
      this.number.value = formatNumber(radiansToUnits(this.value), degrees ? 1 : 3);
    }
    this.number.setAttribute(
      'aria-label',
      `${t(this.label)} (${degrees ? t('degrees') : t('radians')})`,
    );
    this.unitText.textContent = degrees ? '°' : 'rad';
    this.error.textContent = this.errorMessage ? t(this.errorMessage()) : '';
  }
}

function clamp(value: number, min: number, max: number): number {
  return value < min ? min : value > max ? max : value;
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
