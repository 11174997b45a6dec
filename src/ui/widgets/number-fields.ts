/**
 * A group of number fields (a vector, a matrix, a quaternion) with one shared error line. The group
 * commits as a whole: on Enter, or when focus leaves the group, and only if its text changed.
 */
import { h, uid } from '../shell/dom';
import { formatNumber, parseTypedAngle, parseTypedNumber } from '../format/format';
import { onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';
import { angleRefusal, numberRefusal } from './typed-input';

export class NumberFields {
  readonly element: HTMLElement;
  readonly inputs: HTMLInputElement[];
  private readonly error: HTMLElement;
  private errorText: Bilingual | null = null;
  /**
   * Each field's text as last written or committed, to tell an edit from a look. A field `write`
   * skips (being typed in) keeps its earlier text here, so what is typed there still commits.
   */
  private shown: string[] = [];
  private readonly unsubscribe: () => void;

  constructor(labels: readonly string[], className: string, onCommit: () => void) {
    const errorId = uid('fields-error');
    this.error = h('p', { className: 'field-error', id: errorId, role: 'alert' });
    this.inputs = labels.map((label) =>
      h('input', {
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        'aria-label': label,
        'aria-describedby': errorId,
        className: 'number-field',
      }),
    );
    // A group commits as a whole: on Enter, or when focus leaves the group, and only if its text
    // changed since it was last shown, so typing x, y, z one by one does not turn the model at
    // every field, and Enter followed by leaving the field commits once.
    const commitIfChanged = () => {
      const text = this.inputs.map((input) => input.value);
      if (text.every((value, i) => value === this.shown[i])) return;
      this.shown = text;
      onCommit();
    };
    for (const input of this.inputs) {
      input.addEventListener('keydown', (event) => {
        if (event.key === 'Enter') commitIfChanged();
      });
    }
    this.element = h(
      'div',
      { className: `number-fields ${className}` },
      ...labels.map((label, i) =>
        h(
          'label',
          { className: 'number-label' },
          h('span', {}, label),
          this.inputs[i] as HTMLInputElement,
        ),
      ),
    );
    this.element.append(this.error);
    this.element.addEventListener('focusout', (event) => {
      const next = event.relatedTarget as Node | null;
      if (!next || !this.element.contains(next)) commitIfChanged();
    });
    this.unsubscribe = onPreferencesChange(() => this.renderError());
  }

  /** Stops following the language (the error line is written in it). */
  dispose(): void {
    this.unsubscribe();
  }

  /** The typed numbers, or null (and the bad fields marked) when one is not a number. */
  read(): number[] | null {
    return this.readWith(parseTypedNumber, (typed) =>
      numberRefusal(typed, {
        pt: 'Cada campo precisa de um número (como 0,5 ou −12).',
        en: 'Each field needs a number (such as 0.5 or −12).',
      }),
    );
  }

  /**
   * The typed angles in radians (in the reader's units, or multiples of π), or null (the bad fields
   * marked, and the message of the site's one rule for angles) when one is no angle or too large.
   */
  readAngles(): number[] | null {
    return this.readWith((text) => parseTypedAngle(text), angleRefusal);
  }

  private readWith(
    parse: (text: string) => number,
    refusal: (typed: number) => Bilingual,
  ): number[] | null {
    const values = this.inputs.map((input) => parse(input.value));
    values.forEach((value, i) => {
      // aria-invalid="" means false to assistive technology: write "true" or nothing.
      if (!Number.isFinite(value)) this.inputs[i]?.setAttribute('aria-invalid', 'true');
      else this.inputs[i]?.removeAttribute('aria-invalid');
    });
    // A message about the text typed before is stale now; the caller may still refuse the values.
    const bad = values.find((value) => !Number.isFinite(value));
    this.fail(bad === undefined ? null : refusal(bad));
    return bad === undefined ? values : null;
  }

  /** Renames the fields (visible label and accessible name). */
  setLabels(labels: readonly string[]): void {
    this.inputs.forEach((input, i) => {
      const label = labels[i] ?? '';
      input.setAttribute('aria-label', label);
      const span = input.parentElement?.querySelector('span');
      if (span) span.textContent = label;
    });
  }

  /**
   * Shows values; the field being typed in is left alone unless `force` (after a commit). Once every
   * field shows a value again, a message about earlier text is gone with it.
   */
  write(values: readonly number[], digits: number, force = false): void {
    let all = true;
    values.forEach((value, i) => {
      const input = this.inputs[i];
      if (input && (force || document.activeElement !== input)) {
        input.value = formatNumber(value, digits);
        this.shown[i] = input.value;
      } else all = false;
      input?.removeAttribute('aria-invalid');
    });
    if (all && this.errorText) this.fail(null);
  }

  fail(message: Bilingual | null, mark = false): void {
    this.errorText = message;
    if (mark) for (const input of this.inputs) input.setAttribute('aria-invalid', 'true');
    this.renderError();
  }

  private renderError(): void {
    this.error.textContent = this.errorText ? t(this.errorText) : '';
    this.error.hidden = !this.errorText;
  }
}
