/**
 * Plays a value from 0 up to `max` (a turn's progress) with a play/pause button: a
 * requestAnimationFrame loop that runs only while playing, never started by itself (so a reader
 * who asked for less motion gets none unless they press play).
 */
import type { Animation, DemoScope, NumberKey } from '../demo/runtime';
import type { Schema, Values } from '../demo/url-state';
import { PlayPause } from './controls';
import { ProgressSlider, type ProgressSliderOptions } from './progress-slider';

export interface ProgressPlayerOptions {
  readonly max: number;
  /** Seconds to go from 0 to max. */
  readonly seconds: number;
  readonly get: () => number;
  readonly set: (value: number) => void;
  /** After each frame's step (redraw; no URL write). */
  readonly frame: () => void;
  /** When playing stops (the end reached or pause): save the state. */
  readonly stopped: () => void;
}

export class ProgressPlayer {
  private readonly button: PlayPause;
  private animation = 0;
  private last = 0;

  constructor(private readonly options: ProgressPlayerOptions) {
    this.button = new PlayPause((playing) => {
      cancelAnimationFrame(this.animation);
      if (!playing) {
        options.stopped();
        return;
      }
      if (options.get() >= options.max) options.set(0);
      this.last = 0;
      this.animation = requestAnimationFrame(this.tick);
    });
  }

  get element(): HTMLButtonElement {
    return this.button.element;
  }

  /** Starts playing, as a press of the button would (from 0 if at the end). */
  start(): void {
    if (!this.button.isPlaying) this.button.set(true, true);
  }

  /** Stops playing (a person moved the slider), without calling `stopped`. */
  stop(): void {
    if (!this.button.isPlaying) return;
    cancelAnimationFrame(this.animation);
    this.button.set(false);
  }

  dispose(): void {
    cancelAnimationFrame(this.animation);
    this.button.dispose();
  }

  private readonly tick = (time: number) => {
    const { max, seconds } = this.options;
    const elapsed = this.last ? (time - this.last) / 1000 : 0;
    this.last = time;
    // Rounded so that the state written at the end is a short, exact URL value.
    const next = Math.min(
      max,
      Math.round((this.options.get() + (elapsed * max) / seconds) * 1000) / 1000,
    );
    this.options.set(next);
    if (next >= max) {
      this.button.set(false);
      this.options.stopped();
      return;
    }
    this.options.frame();
    this.animation = requestAnimationFrame(this.tick);
  };
}

/** A demo's player of one number key (see `progressPlayerFor`). */
export interface KeyPlayer {
  readonly element: HTMLButtonElement;
  /** Starts playing, as a press of the button would (from 0 if at the end). */
  start(): void;
  /** Stops playing (a person moved the value), leaving the value where it is. */
  stop(): void;
}

/**
 * A ProgressPlayer of one of a demo's number or angle keys, from 0 to the key's max in `seconds`,
 * run by the demo's animation (settled, and the address written, once it stops). `settle` gives
 * the value kept when playing stops (pause or end), e.g. rounded for a short link.
 */
export function progressPlayerFor<S extends Schema>(
  demo: DemoScope<S>,
  key: NumberKey<S>,
  { seconds, settle = (value) => value }: { seconds: number; settle?: (value: number) => number },
): KeyPlayer {
  const { max } = demo.range(key);
  const value = () => demo.values[key] as number;
  const set = (next: number, settled: boolean) =>
    demo.set({ [key]: next } as Partial<Values<S>>, { settled });
  let animation: Animation | null = null;
  const stopped = () => {
    animation?.stop();
    set(settle(value()), true);
  };
  const button = demo.own(
    new PlayPause((playing) => {
      animation?.stop();
      if (!playing) return stopped();
      if (value() >= max) set(0, false);
      const from = value();
      animation = demo.animate((elapsed) => {
        // Rounded so that the state written at the end is a short, exact URL value.
        const next = Math.min(
          max,
          Math.round((from + (elapsed * max) / seconds / 1000) * 1000) / 1000,
        );
        set(next, false);
        if (next < max) return true;
        button.set(false);
        stopped();
        return false;
      });
    }),
  );
  return {
    element: button.element,
    start: () => {
      if (!button.isPlaying) button.set(true, true);
    },
    stop() {
      if (!button.isPlaying) return;
      animation?.stop();
      button.set(false);
    },
  };
}

/**
 * A ProgressSlider for one of a demo's number keys (0 to the key's max), bound to it; moving it
 * stops `player`.
 */
export function progressSliderFor<S extends Schema>(
  demo: DemoScope<S>,
  key: NumberKey<S>,
  player: Pick<KeyPlayer, 'stop'> | null,
  options: Pick<ProgressSliderOptions, 'label' | 'step' | 'describe'>,
): ProgressSlider {
  return demo.control(
    key,
    (value, input) =>
      new ProgressSlider({
        ...options,
        max: demo.range(key).max,
        value: value as number,
        onInput: (next) => {
          player?.stop();
          (input as (value: number) => void)(next);
        },
      }),
  );
}
