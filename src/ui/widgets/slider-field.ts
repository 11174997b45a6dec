/**
 * A slider and a typed field side by side, kept in step: the common body of AngleSlider and
 * NumberSlider. The slider is a native range input, so it has the ARIA slider role,
 * arrow/PageUp/PageDown/Home/End keys and touch for free. Typed text that is not a value gets a
 * message at the field (the value stays); an out-of-range value is clamped and says so.
 */
import { h, uid } from '../shell/dom';
import { formatNumber } from '../format/format';
import { onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';

export interface SliderFieldOptions {
  readonly label: Bilingual;
  readonly min: number;
  readonly max: number;
  readonly value: number;
  readonly onInput: (value: number) => void;
}

/** What a typed text gives: a value, or the message that refuses it. */
export type Typed = { readonly value: number } | { readonly refusal: () => Bilingual };

/** How a SliderField shows and reads its value: a plain number, or an angle in the reader's units. */
export interface SliderScale {
  /** The value as the range and the field hold it, and back. */
  shown(value: number): number;
  fromShown(shown: number): number;
  /** The range's step and the field's decimals, in shown numbers. */
  step(): number;
  digits(): number;
  parse(text: string): Typed;
  /** The message for a typed value outside the range (shown after clamping to `value`). */
  outOfRange(value: number): Bilingual;
  /** The spoken value, and the field's accessible name. */
  valueText(value: number): string;
  fieldName(label: string): string;
}

export class SliderField {
  readonly element: HTMLElement;
  private readonly range: HTMLInputElement;
  private readonly number: HTMLInputElement;
  private readonly labelText: HTMLElement;
  protected current: number;
  protected label: Bilingual;
  private readonly error: HTMLElement;
  /** The message under the field, made when shown (it follows the language and the units). */
  private errorMessage: (() => Bilingual) | null = null;
  private readonly unsubscribe: () => void;

  /** `name` prefixes the ids; `before` and `after` go beside the label text and the field. */
  constructor(
    private readonly field: SliderFieldOptions,
    private readonly scale: SliderScale,
    name: string,
    className: string,
    parts: { readonly before?: HTMLElement; readonly after?: HTMLElement } = {},
  ) {
    this.current = clamp(field.value, field.min, field.max);
    this.label = field.label;
    const id = uid(name);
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
    this.error = h('span', { className: 'field-error', id: `${id}-error`, role: 'status' });
    this.element = h(
      'div',
      { className },
      h('label', { for: id }, ...(parts.before ? [parts.before] : []), this.labelText),
      h(
        'div',
        { className: 'angle-inputs' },
        this.range,
        this.number,
        ...(parts.after ? [parts.after] : []),
      ),
      this.error,
    );
    this.range.addEventListener('input', () => {
      // A message about typed text is stale once the slider moves.
      this.errorMessage = null;
      this.number.removeAttribute('aria-invalid');
      this.set(this.scale.fromShown(Number(this.range.value)), true);
    });
    // 'change' fires on Enter and on leaving the field: one commit per edit.
    this.number.addEventListener('change', () => this.commitTyped());
    this.unsubscribe = onPreferencesChange(() => this.render());
  }

  /** Sets the value (clamped); `notify` calls onInput as a person's change would. */
  set(value: number, notify = false): void {
    if (!Number.isFinite(value)) return;
    this.current = clamp(value, this.field.min, this.field.max);
    this.render();
    if (notify) this.field.onInput(this.current);
  }

  dispose(): void {
    this.unsubscribe();
    this.element.remove();
  }

  private commitTyped(): void {
    const typed = this.scale.parse(this.number.value);
    if ('refusal' in typed) {
      // The value stays, and the text stays to be corrected.
      this.number.setAttribute('aria-invalid', 'true');
      this.errorMessage = typed.refusal;
      this.render();
      return;
    }
    this.number.removeAttribute('aria-invalid');
    const { min, max } = this.field;
    this.errorMessage =
      typed.value < min || typed.value > max ? () => this.scale.outOfRange(this.current) : null;
    this.set(clamp(typed.value, min, max), true);
    // Show what was taken (clamped, in canonical notation), even in the focused field.
    this.number.value = this.fieldText();
  }

  private fieldText(): string {
    return formatNumber(this.scale.shown(this.current), this.scale.digits());
  }

  protected render(): void {
    const label = t(this.label);
    this.labelText.textContent = label;
    const { shown } = this.scale;
    this.range.min = String(shown(this.field.min));
    this.range.max = String(shown(this.field.max));
    this.range.step = String(this.scale.step());
    this.range.value = String(shown(this.current));
    this.range.setAttribute('aria-valuetext', this.scale.valueText(this.current));
    if (document.activeElement !== this.number) this.number.value = this.fieldText();
    this.number.setAttribute('aria-label', this.scale.fieldName(label));
    this.error.textContent = this.errorMessage ? t(this.errorMessage()) : '';
  }
}

function clamp(value: number, min: number, max: number): number {
  return value < min ? min : value > max ? max : value;
}
