/**
 * One choice among a few dozen, shown all at once as radio buttons drawn as buttons, optionally in
 * labelled groups. Native radios: one Tab stop, arrow keys move the choice, screen readers say
 * "2 of 12". Used where a select would hide the structure (the 12 Euler sequences in two families).
 */
import { h, uid } from '../shell/dom';
import { onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';

export interface RadioGroup<T extends string> {
  readonly label: Bilingual;
  readonly options: readonly { readonly value: T; readonly label: Bilingual | string }[];
}

export class RadioButtons<T extends string> {
  readonly element: HTMLFieldSetElement;
  private readonly inputs = new Map<T, HTMLInputElement>();
  private readonly texts: (() => void)[] = [];
  private readonly unsubscribe: () => void;

  constructor(
    legendText: Bilingual,
    groups: readonly RadioGroup<T>[],
    initial: T,
    private readonly onChange: (value: T) => void,
  ) {
    const name = uid('radio');
    const legend = h('legend', {});
    this.texts.push(() => (legend.textContent = t(legendText)));
    this.element = h('fieldset', { className: 'radio-fieldset' }, legend);
    for (const group of groups) {
      const groupLabel = h('p', { className: 'radio-group-label', 'aria-hidden': 'true' });
      this.texts.push(() => (groupLabel.textContent = t(group.label)));
      const row = h('div', { className: 'radio-buttons' });
      for (const option of group.options) {
        const input = h('input', { type: 'radio', name, value: option.value });
        input.checked = option.value === initial;
        input.addEventListener('change', () => {
          if (input.checked) this.onChange(option.value);
        });
        const text = h('span', {});
        this.texts.push(() => {
          const words = typeof option.label === 'string' ? option.label : t(option.label);
          text.textContent = words;
          // The group's name goes into each option's accessible name (the visual heading is hidden).
          input.setAttribute('aria-label', `${words} (${t(group.label)})`);
        });
        this.inputs.set(option.value, input);
        row.append(h('label', {}, input, text));
      }
      this.element.append(groupLabel, row);
    }
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  get value(): T | undefined {
    for (const [value, input] of this.inputs) if (input.checked) return value;
    return undefined;
  }

  set(value: T): void {
    const input = this.inputs.get(value);
    if (input) input.checked = true;
  }

  dispose(): void {
    this.unsubscribe();
  }

  private render(): void {
    for (const text of this.texts) text();
  }
}
