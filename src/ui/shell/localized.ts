/** Elements whose text follows the page's language. They live as long as the page. */
import { h } from './dom';
import { onPreferencesChange } from './preferences';
import { t, type Bilingual } from './strings';

function localized<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  text: Bilingual,
  className?: string,
): HTMLElementTagNameMap[K] {
  const element = h(tag, className ? { className } : {});
  const render = () => (element.textContent = t(text));
  render();
  onPreferencesChange(render);
  return element;
}

export const legend = (text: Bilingual) => localized('legend', text);
export const heading = (text: Bilingual) => localized('h2', text, 'readout-heading');
export const paragraph = (text: Bilingual, className?: string) => localized('p', text, className);

/** A button with a translated label that runs `action` when pressed. */
export function actionButton(label: Bilingual, action: () => void): HTMLButtonElement {
  const button = h('button', { type: 'button' });
  button.addEventListener('click', action);
  const render = () => (button.textContent = t(label));
  render();
  onPreferencesChange(render);
  return button;
}
