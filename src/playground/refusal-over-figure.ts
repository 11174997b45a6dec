/**
 * The playground's figure fills the screen, so the arcball demo's file status, written under it,
 * is below the fold: a dropped file that is refused would seem to do nothing. This shows the
 * demo's refusal over the figure, where the file was dropped, until it is dismissed or the next
 * file is read. The status line stays the one live region (the screen reader hears it once); the
 * box repeats its words, in the language it is shown in.
 */
import { h } from '../ui/shell/dom';
import { onPreferencesChange } from '../ui/shell/preferences';
import { t } from '../ui/shell/strings';

export function showRefusalsOverFigure(stage: HTMLElement): { dispose(): void } {
  const status = stage.querySelector<HTMLElement>('.obj-status');
  const fileInput = stage.querySelector<HTMLInputElement>('input[type="file"]');
  if (!status) return { dispose() {} };
  const frame = stage.querySelector<HTMLElement>('.arcball-frame') ?? stage;

  const text = h('p', { className: 'figure-refusal-text' });
  const close = h('button', { type: 'button', className: 'figure-refusal-close' });
  const box = h('div', { className: 'figure-refusal', hidden: true }, text, close);
  frame.append(box);

  /** Only a file the reader just dropped or chose: not the notice the page opened with. */
  let armed = false;
  const render = () => {
    close.textContent = t({ pt: 'Fechar', en: 'Close' });
    const refused = armed && status.classList.contains('bad');
    if (refused) text.textContent = status.textContent;
    box.hidden = !refused;
  };
  const arm = () => {
    armed = true;
  };
  const dismiss = () => {
    armed = false;
    render();
    frame.querySelector('canvas')?.focus();
  };
  // Capture: the demo's own handlers then write the status, which the observer follows.
  stage.addEventListener('drop', arm, true);
  fileInput?.addEventListener('change', arm, true);
  close.addEventListener('click', dismiss);
  const observer = new MutationObserver(render);
  observer.observe(status, {
    attributes: true,
    attributeFilter: ['class'],
    childList: true,
    characterData: true,
    subtree: true,
  });
  const unlisten = onPreferencesChange(render);
  render();
  return {
    dispose() {
      observer.disconnect();
      unlisten();
      stage.removeEventListener('drop', arm, true);
      fileInput?.removeEventListener('change', arm, true);
      close.removeEventListener('click', dismiss);
      box.remove();
    },
  };
}
