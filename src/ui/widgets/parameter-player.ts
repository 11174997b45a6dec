/**
 * The interpolation parameter t in [0, 1] with a play button: the slider and typed field of
 * NumberSlider, and ▶ that runs t from 0 to 1, rests a moment at 1 and starts again. It never plays
 * by itself (a reader who asked for less motion gets none unless they press play), and it runs
 * the demo's frames (`parameterPlayerFor`) only while playing.
 */
import { h } from '../shell/dom';
import type { Bilingual } from '../shell/strings';
import type { Animation, DemoScope, NumberKey } from '../demo/runtime';
import type { Schema, Values } from '../demo/url-state';
import { PlayPause } from './controls';
import { NumberSlider } from './number-slider';

export interface ParameterPlayerOptions {
  readonly label: Bilingual;
  readonly value: number;
  /** One pass from 0 to 1, in milliseconds; a function when it follows the demo (key times). */
  readonly durationMs?: number | (() => number);
  /** The pause at 1 before starting again. */
  readonly restMs?: number;
  /**
   * A new t. `settled` is false for the frames of an animation (redraw, but don't save or speak),
   * true for a person's change and when play stops (t is then rounded to the slider's 0.001).
   */
  readonly onInput: (t: number, settled: boolean) => void;
  /** Runs `step(elapsed)` once a frame until stopped (the demo's `animate`). */
  readonly animate: (step: (elapsed: number) => void) => Pick<Animation, 'stop'>;
}

export class ParameterPlayer {
  readonly element: HTMLElement;
  private readonly slider: NumberSlider;
  private readonly play: PlayPause;
  private animation: Pick<Animation, 'stop'> | null = null;

  constructor(private readonly options: ParameterPlayerOptions) {
    const given = options.durationMs ?? 4000;
    const durationOf = typeof given === 'number' ? () => given : given;
    const rest = options.restMs ?? 700;
    this.slider = new NumberSlider({
      label: options.label,
      min: 0,
      max: 1,
      step: 0.001,
      digits: 3,
      value: options.value,
      onInput: (t) => {
        // A person's change stops the animation where they put it.
        if (this.play.isPlaying) {
          this.stop();
          this.play.set(false);
        }
        options.onInput(t, true);
      },
    });
    this.play = new PlayPause((playing) => {
      this.stop();
      if (playing) {
        if (this.slider.value >= 1) this.slider.set(0);
        const startedAt = -this.slider.value * durationOf();
        this.animation = options.animate((elapsed) => {
          const duration = durationOf();
          const t = Math.min(1, ((elapsed - startedAt) % (duration + rest)) / duration);
          this.slider.set(t);
          options.onInput(t, false);
        });
      } else {
        this.slider.set(Math.round(this.slider.value * 1000) / 1000);
        options.onInput(this.slider.value, true);
      }
    });
    this.element = h(
      'div',
      { className: 'parameter-player' },
      this.slider.element,
      h('div', { className: 'button-row' }, this.play.element),
    );
  }

  get value(): number {
    return this.slider.value;
  }

  /** Shows a new t without calling onInput (the demo moved it: to a key, say). */
  set(value: number): void {
    this.slider.set(value);
  }

  dispose(): void {
    this.stop();
    this.slider.dispose();
    this.play.dispose();
  }

  private stop(): void {
    this.animation?.stop();
    this.animation = null;
  }
}

/**
 * A ParameterPlayer for one of a demo's keys in [0, 1]: it starts at the key's value, plays through
 * the demo's animation (the address written and the readouts spoken when it stops), and is bound
 * to the key.
 */
export function parameterPlayerFor<S extends Schema>(
  demo: DemoScope<S>,
  key: NumberKey<S>,
  options: Pick<ParameterPlayerOptions, 'label' | 'durationMs' | 'restMs'>,
): ParameterPlayer {
  const player: ParameterPlayer = new ParameterPlayer({
    ...options,
    value: demo.values[key] as number,
    animate: (step) => demo.animate(step),
    onInput: (t, settled) =>
      demo.set({ [key]: t } as Partial<Values<S>>, { settled, from: player }),
  });
  return demo.bind(key, player);
}
