/**
 * The interpolation parameter t in [0, 1] with a play button: the slider and typed field of
 * NumberSlider, and ▶ that runs t from 0 to 1, rests a moment at 1 and starts again. It never plays
 * by itself (a reader who asked for less motion gets none unless they press play), and it runs a
 * requestAnimationFrame loop only while playing.
 */
import { h } from '../shell/dom';
import type { Bilingual } from '../shell/strings';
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
}

export class ParameterPlayer {
  readonly element: HTMLElement;
  private readonly slider: NumberSlider;
  private readonly play: PlayPause;
  private frame = 0;
  private startedAt = 0;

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
          cancelAnimationFrame(this.frame);
          this.play.set(false);
        }
        options.onInput(t, true);
      },
    });
    const step = (time: number) => {
      const duration = durationOf();
      if (!this.startedAt) this.startedAt = time - this.slider.value * duration;
      const t = Math.min(1, ((time - this.startedAt) % (duration + rest)) / duration);
      this.slider.set(t);
      options.onInput(t, false);
      this.frame = requestAnimationFrame(step);
    };
    this.play = new PlayPause((playing) => {
      cancelAnimationFrame(this.frame);
      if (playing) {
        if (this.slider.value >= 1) this.slider.set(0);
        this.startedAt = 0;
        this.frame = requestAnimationFrame(step);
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
    cancelAnimationFrame(this.frame);
    this.slider.dispose();
    this.play.dispose();
  }
}
