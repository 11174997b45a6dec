/** Toggles and the play/pause button, as real buttons with aria-pressed. */
import { EULER_SEQUENCES, isIntrinsic, type EulerSequence } from '../../math/euler';
import { h } from '../shell/dom';
import { onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';
import type { DemoScope } from '../demo/runtime';
import type { Schema, Values } from '../demo/url-state';

export class Toggle {
  readonly element: HTMLButtonElement;
  private pressed: boolean;
  private readonly unsubscribe: () => void;

  constructor(
    private readonly label: Bilingual,
    initial: boolean,
    private readonly onChange: (pressed: boolean) => void,
  ) {
    this.pressed = initial;
    this.element = h('button', { type: 'button', className: 'toggle' });
    this.element.addEventListener('click', () => this.set(!this.pressed, true));
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  get value(): boolean {
    return this.pressed;
  }

  set(pressed: boolean, notify = false): void {
    this.pressed = pressed;
    this.render();
    if (notify) this.onChange(pressed);
  }

  dispose(): void {
    this.unsubscribe();
  }

  private render(): void {
    this.element.textContent = t(this.label);
    this.element.setAttribute('aria-pressed', String(this.pressed));
  }
}

/** The demo's boolean keys. */
type BooleanKey<S extends Schema> = {
  [K in keyof S]: Values<S>[K] extends boolean ? K : never;
}[keyof S] &
  string;

/** A Toggle for one of a demo's boolean keys, bound to it. */
export function toggleFor<S extends Schema>(
  demo: DemoScope<S>,
  key: BooleanKey<S>,
  label: Bilingual,
): Toggle {
  return demo.control(
    key,
    (value, input) => new Toggle(label, value as boolean, input as (pressed: boolean) => void),
  );
}

/** Whether the reader asked the system for less motion (then nothing plays by itself). */
export function prefersReducedMotion(): boolean {
  return (
    typeof matchMedia !== 'undefined' && matchMedia('(prefers-reduced-motion: reduce)').matches
  );
}

export class PlayPause {
  readonly element: HTMLButtonElement;
  private playing = false;
  private readonly unsubscribe: () => void;

  constructor(private readonly onChange: (playing: boolean) => void) {
    this.element = h('button', { type: 'button', className: 'play-pause' });
    this.element.addEventListener('click', () => this.set(!this.playing, true));
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  get isPlaying(): boolean {
    return this.playing;
  }

  set(playing: boolean, notify = false): void {
    this.playing = playing;
    this.render();
    if (notify) this.onChange(playing);
  }

  dispose(): void {
    this.unsubscribe();
  }

  private render(): void {
    this.element.textContent = this.playing ? `❚❚ ${t('pause')}` : `▶ ${t('play')}`;
    this.element.setAttribute('aria-pressed', String(this.playing));
  }
}

/** A labelled select, its options in both languages. */
export class Choice<T extends string> {
  readonly element: HTMLElement;
  readonly select: HTMLSelectElement;
  private readonly labelText: HTMLElement;
  private readonly unsubscribe: () => void;

  constructor(
    private readonly label: Bilingual,
    private readonly options: readonly { value: T; label: Bilingual | string }[],
    initial: T,
    private readonly onChange: (value: T) => void,
  ) {
    this.select = h('select', {});
    for (const option of options) this.select.append(h('option', { value: option.value }));
    this.select.value = initial;
    this.labelText = h('span', { className: 'label-text' });
    this.element = h('label', { className: 'choice' }, this.labelText, this.select);
    this.select.addEventListener('change', () => this.onChange(this.select.value as T));
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  get value(): T {
    return this.select.value as T;
  }

  set(value: T): void {
    this.select.value = value;
  }

  dispose(): void {
    this.unsubscribe();
  }

  private render(): void {
    this.labelText.textContent = t(this.label);
    this.options.forEach((option, i) => {
      const element = this.select.options[i];
      if (element)
        element.textContent = typeof option.label === 'string' ? option.label : t(option.label);
    });
  }
}

/** The demo's keys that hold one of a few words (`choice` fields). */
type ChoiceKey<S extends Schema> = {
  [K in keyof S]: Values<S>[K] extends string ? K : never;
}[keyof S] &
  string;

/** A Choice for one of a demo's choice keys, bound to it. */
export function choiceFor<S extends Schema, K extends ChoiceKey<S>>(
  demo: DemoScope<S>,
  key: K,
  label: Bilingual,
  options: readonly { value: Values<S>[K] & string; label: Bilingual | string }[],
): Choice<Values<S>[K] & string> {
  type T = Values<S>[K] & string;
  return demo.control(
    key,
    (value, input) => new Choice<T>(label, options, value as T, input as (value: T) => void),
  );
}

/**
 * The 24 Euler conventions as a select, each named with its reading: "XYZ (intrínseca)",
 * "xyz (extrínseca)".
 */
export function conventionChoice(
  initial: EulerSequence,
  onChange: (seq: EulerSequence) => void,
): Choice<EulerSequence> {
  return new Choice<EulerSequence>(
    { pt: 'Convenção', en: 'Convention' },
    EULER_SEQUENCES.map((seq) => ({
      value: seq,
      label: {
        pt: `${seq} (${isIntrinsic(seq) ? 'intrínseca' : 'extrínseca'})`,
        en: `${seq} (${isIntrinsic(seq) ? 'intrinsic' : 'extrinsic'})`,
      },
    })),
    initial,
    onChange,
  );
}
