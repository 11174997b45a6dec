/**
 * A plain slider for a position along an animation or a path (t from 0 to `max`), with its value
 * spoken and shown as text the demo chooses ("passo 2 de 3, 40 %"). Angles have AngleSlider.
 */
import { h, uid } from '../shell/dom';
import { onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';

export interface ProgressSliderOptions {
  readonly label: Bilingual;
  readonly max: number;
  readonly step: number;
  readonly value: number;
  /** The value in words, for the visible text beside the slider and for screen readers. */
  readonly describe: (value: number) => string;
  readonly onInput: (value: number) => void;
}

export class ProgressSlider {
  readonly element: HTMLElement;
  private readonly range: HTMLInputElement;
  private readonly labelText: HTMLElement;
  private readonly valueText: HTMLElement;
  private value: number;
  private readonly unsubscribe: () => void;

  constructor(private readonly options: ProgressSliderOptions) {
    const id = uid('progress');
    this.value = clamp(options.value, options.max);
    this.labelText = h('span', { className: 'label-text' });
    this.valueText = h('output', { className: 'progress-value', for: id });
    this.range = h('input', {
      type: 'range',
      id,
      className: 'progress-range',
      min: '0',
      max: String(options.max),
      step: String(options.step),
    });
    this.range.addEventListener('input', () => this.set(Number(this.range.value), true));
    this.element = h(
      'div',
      { className: 'progress-slider' },
      h('label', { for: id }, this.labelText),
      h('div', { className: 'progress-inputs' }, this.range, this.valueText),
    );
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  get current(): number {
    return this.value;
  }

  /** Moves the slider (clamped to [0, max]); `notify` calls onInput as a person's change would. */
  set(value: number, notify = false): void {
    if (!Number.isFinite(value)) return;
    this.value = clamp(value, this.options.max);
    this.render();
    if (notify) this.options.onInput(this.value);
  }

  /** Re-reads the description (when what it depends on changed). */
  refresh(): void {
    this.render();
  }

  dispose(): void {
    this.unsubscribe();
  }

  private render(): void {
    this.labelText.textContent = t(this.options.label);
    this.range.value = String(this.value);
    const words = this.options.describe(this.value);
    this.range.setAttribute('aria-valuetext', words);
    this.valueText.textContent = words;
  }
}

function clamp(value: number, max: number): number {
  return value < 0 ? 0 : value > max ? max : value;
}
