/**
 * The world/body switch: two buttons (aria-pressed) that say about which axes a sequence of turns
 * is read, the fixed world axes (extrinsic) or the body's moving axes (intrinsic).
 */
import type { AxisFrame } from '../../math/sequence';
import { h } from '../shell/dom';
import { onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';

const LABELS: Record<AxisFrame, Bilingual> = {
  world: { pt: 'Eixos do mundo (fixos)', en: 'World axes (fixed)' },
  body: { pt: 'Eixos do corpo (móveis)', en: 'Body axes (moving)' },
};

export class FrameSwitch {
  readonly element: HTMLElement;
  private readonly buttons: Record<AxisFrame, HTMLButtonElement>;
  private readonly caption: HTMLElement;
  private frame: AxisFrame;
  private readonly unsubscribe: () => void;

  constructor(
    private readonly label: Bilingual,
    initial: AxisFrame,
    private readonly onChange: (frame: AxisFrame) => void,
  ) {
    this.frame = initial;
    const button = (frame: AxisFrame) => {
      const element = h('button', { type: 'button', className: `frame-${frame}` });
      element.addEventListener('click', () => {
        if (this.frame === frame) return;
        this.set(frame);
        this.onChange(frame);
      });
      return element;
    };
    this.buttons = { world: button('world'), body: button('body') };
    this.caption = h('span', { className: 'group-label' });
    this.element = h(
      'div',
      { className: 'frame-switch', role: 'group' },
      this.caption,
      h('div', { className: 'button-row' }, this.buttons.world, this.buttons.body),
    );
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  get value(): AxisFrame {
    return this.frame;
  }

  set(frame: AxisFrame): void {
    this.frame = frame;
    this.render();
  }

  dispose(): void {
    this.unsubscribe();
  }

  private render(): void {
    this.caption.textContent = t(this.label);
    this.element.setAttribute('aria-label', t(this.label));
    for (const frame of ['world', 'body'] as const) {
      this.buttons[frame].textContent = t(LABELS[frame]);
      this.buttons[frame].setAttribute('aria-pressed', String(this.frame === frame));
    }
  }
}
