/**
 * Elements whose text follows the page's language. One preference listener serves them all; an
 * element no longer in the document when the language changes is dropped (its demo was disposed).
 */
import { h } from './dom';
import { onPreferencesChange } from './preferences';
import { t, type Bilingual } from './strings';

const live = new Map<HTMLElement, Bilingual>();
let unsubscribe: (() => void) | null = null;

function follow(element: HTMLElement, text: Bilingual): void {
  element.textContent = t(text);
  live.set(element, text);
  unsubscribe ??= onPreferencesChange(() => {
    for (const [target, words] of live) {
      if (target.isConnected) target.textContent = t(words);
      else live.delete(target);
    }
  });
}

function localized<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  text: Bilingual,
  className?: string,
): HTMLElementTagNameMap[K] {
  const element = h(tag, className ? { className } : {});
  follow(element, text);
  return element;
}

export const legend = (text: Bilingual) => localized('legend', text);
/** A group of controls under its caption. */
export const fieldset = (caption: Bilingual, ...children: Node[]) =>
  h('fieldset', {}, legend(caption), ...children);
export const heading = (text: Bilingual) => localized('h2', text, 'readout-heading');
export const paragraph = (text: Bilingual, className?: string) => localized('p', text, className);

/** A button with a translated label that runs `action` when pressed. */
export function actionButton(
  label: Bilingual,
  action: () => void,
  className?: string,
): HTMLButtonElement {
  const button = h('button', { type: 'button', className });
  button.addEventListener('click', action);
  follow(button, label);
  return button;
}
