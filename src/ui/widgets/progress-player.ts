/**
 * Plays a value from 0 up to `max` (a turn's progress) with a play/pause button: a
 * requestAnimationFrame loop that runs only while playing, never started by itself (so a reader
 * who asked for less motion gets none unless they press play).
 */
import { PlayPause } from './controls';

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
