/**
 * Plays one of a demo's number keys from 0 up to its max (a turn's progress) with a play/pause
 * button, on the demo's animation: frames run only while playing, and it never starts by itself
 * (a reader who asked for less motion gets none unless they press play).
 */
import type { Animation, DemoScope, NumberKey } from '../demo/runtime';
import type { Schema, Values } from '../demo/url-state';
import { PlayPause } from './controls';
import { ProgressSlider, type ProgressSliderOptions } from './progress-slider';

/** A demo's player of one number key (see `progressPlayerFor`). */
export interface KeyPlayer {
  readonly element: HTMLButtonElement;
  /** Starts playing, as a press of the button would (from 0 if at the end). */
  start(): void;
  /** Stops playing (a person moved the value), leaving the value where it is. */
  stop(): void;
}

/**
 * The player of one of a demo's number or angle keys, from 0 to the key's max in `seconds`, run
 * by the demo's animation (settled, and the address written, once it stops). `settle` gives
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
