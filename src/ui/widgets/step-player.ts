/**
 * Plays a sequence of turns step by step: a progress p in [0, n] (1.5 = the first turn done and
 * half of the second), with buttons for the start, the previous and next step, play/pause, and a
 * slider to scrub. It moves on the demo's animation, which runs frames only while something
 * moves; with reduced motion asked for, steps jump instead of turning, and play goes one step a
 * second.
 */
import type { Animation } from '../demo/runtime';
import { h } from '../shell/dom';
import { formatNumber } from '../format/format';
import { onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';
import { PlayPause, prefersReducedMotion } from './controls';

export interface StepPlayerOptions {
  /** How many turns there are (n). */
  readonly steps: number;
  readonly value: number;
  /** Called at every change; `settled` once the progress stops moving (time to save it). */
  readonly onChange: (progress: number, settled: boolean) => void;
  /** Seconds a turn takes while playing. */
  readonly secondsPerStep?: number;
  /** Runs `step(elapsed ms)` once a frame until it returns false or is stopped (`demo.animate`). */
  readonly animate: (step: (elapsed: number) => boolean) => Pick<Animation, 'stop'>;
}

/** Progress is kept to two decimals when it settles, as the address stores it. */
const round = (p: number) => Math.round(p * 100) / 100;

export class StepPlayer {
  readonly element: HTMLElement;
  private readonly play: PlayPause;
  private readonly range: HTMLInputElement;
  private readonly buttons: { element: HTMLButtonElement; label: Bilingual; text: Bilingual }[];
  private steps: number;
  private value: number;
  /** 'play' runs to the end; a number is the step a button asked to go to. */
  private motion: 'play' | number | null = null;
  private animation: Pick<Animation, 'stop'> | null = null;
  private held = 0;
  private readonly unsubscribe: () => void;

  constructor(private readonly options: StepPlayerOptions) {
    this.steps = options.steps;
    this.value = clamp(options.value, 0, this.steps);
    const button = (text: Bilingual, label: Bilingual, action: () => void) => {
      const element = h('button', { type: 'button', className: 'step-button' });
      element.addEventListener('click', action);
      return { element, label, text };
    };
    this.buttons = [
      button({ pt: '|◀', en: '|◀' }, { pt: 'Voltar ao início', en: 'Back to the start' }, () =>
        this.goTo(0, true),
      ),
      button({ pt: '◀ Passo', en: '◀ Step' }, { pt: 'Passo anterior', en: 'Previous step' }, () =>
        this.goTo(Math.ceil(this.value - 1e-6) - 1),
      ),
      button({ pt: 'Passo ▶', en: 'Step ▶' }, { pt: 'Próximo passo', en: 'Next step' }, () =>
        this.goTo(Math.floor(this.value + 1e-6) + 1),
      ),
      button({ pt: '▶|', en: '▶|' }, { pt: 'Ir ao fim', en: 'Go to the end' }, () =>
        this.goTo(this.steps, true),
      ),
    ];
    this.play = new PlayPause((playing) => {
      if (playing) {
        if (this.value >= this.steps - 1e-6) this.apply(0, false);
        this.start('play');
      } else this.stop();
    });
    this.range = h('input', { type: 'range', className: 'step-range', min: 0, step: 0.01 });
    this.range.addEventListener('input', () => {
      this.stop(false);
      this.apply(Number(this.range.value), false);
    });
    this.range.addEventListener('change', () => this.settle());
    const [first, previous, next, last] = this.buttons.map((b) => b.element);
    this.element = h(
      'div',
      { className: 'step-player', role: 'group' },
      h('div', { className: 'button-row' }, first, previous, this.play.element, next, last),
      h('label', { className: 'step-scrub' }, h('span', { className: 'label-text' }), this.range),
    );
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  get progress(): number {
    return this.value;
  }

  get isPlaying(): boolean {
    return this.motion === 'play';
  }

  /** Changes the number of turns (the progress is kept, clamped). */
  setSteps(steps: number): void {
    this.steps = steps;
    if (this.value > steps) this.value = steps;
    this.render();
  }

  /** Jumps to a progress (no animation, no callback). */
  set(progress: number): void {
    this.stop(false);
    this.value = clamp(progress, 0, this.steps);
    this.render();
  }

  dispose(): void {
    this.animation?.stop();
    this.play.dispose();
    this.unsubscribe();
  }

  private goTo(target: number, jump = false): void {
    const to = clamp(target, 0, this.steps);
    if (jump || prefersReducedMotion()) {
      this.stop(false);
      this.apply(to, false);
      this.settle();
      return;
    }
    this.start(to);
  }

  private start(motion: 'play' | number): void {
    this.motion = motion;
    this.play.set(motion === 'play');
    this.held = 0;
    this.animation?.stop();
    let last = 0;
    this.animation = this.options.animate((elapsed) => {
      const seconds = Math.min(0.25, (elapsed - last) / 1000);
      last = elapsed;
      return this.tick(seconds);
    });
  }

  /** Stops moving; `settle` reports the final progress (rounded, as saved). */
  private stop(settle = true): void {
    const moving = this.motion !== null;
    this.animation?.stop();
    this.animation = null;
    this.motion = null;
    this.play.set(false);
    if (moving && settle) this.settle();
  }

  private settle(): void {
    this.value = round(this.value);
    this.render();
    this.options.onChange(this.value, true);
  }

  private apply(progress: number, settled: boolean): void {
    this.value = clamp(progress, 0, this.steps);
    this.render();
    this.options.onChange(this.value, settled);
  }

  /** One frame's move, `seconds` after the last; false once the motion has ended. */
  private tick(seconds: number): boolean {
    const perStep = this.options.secondsPerStep ?? 1.6;
    let next = this.value;
    if (this.motion === 'play') {
      if (prefersReducedMotion()) {
        // One step a second, each shown whole.
        this.held += seconds;
        if (this.held >= 1) {
          this.held = 0;
          next = Math.floor(next + 1e-6) + 1;
        }
      } else next += seconds / perStep;
      if (next >= this.steps) {
        this.value = this.steps;
        this.stop();
        return false;
      }
    } else if (typeof this.motion === 'number') {
      const target = this.motion;
      const delta = (seconds / perStep) * 1.6;
      next = Math.abs(target - next) <= delta ? target : next + Math.sign(target - next) * delta;
      if (next === target) {
        this.value = target;
        this.stop();
        return false;
      }
    }
    this.apply(next, false);
    return true;
  }

  private render(): void {
    this.element.setAttribute('aria-label', t({ pt: 'Passos', en: 'Steps' }));
    for (const { element, label, text } of this.buttons) {
      element.textContent = t(text);
      element.title = t(label);
      // Symbols alone need a name; a button with words is named by them.
      if (/\p{L}/u.test(t(text))) element.removeAttribute('aria-label');
      else element.setAttribute('aria-label', t(label));
    }
    this.range.max = String(this.steps);
    this.range.value = String(this.value);
    const text = t(
      { pt: 'passo {p} de {n}', en: 'step {p} of {n}' },
      { p: formatNumber(this.value, 2), n: this.steps },
    );
    this.range.setAttribute('aria-valuetext', text);
    const caption = this.element.querySelector('.step-scrub .label-text');
    if (caption) caption.textContent = t({ pt: 'Progresso', en: 'Progress' });
    const [first, previous, next, last] = this.buttons.map((b) => b.element);
    const atStart = this.value <= 1e-6;
    const atEnd = this.value >= this.steps - 1e-6;
    // aria-disabled rather than disabled, so a button pressed to the end keeps the focus.
    first?.setAttribute('aria-disabled', String(atStart));
    previous?.setAttribute('aria-disabled', String(atStart));
    next?.setAttribute('aria-disabled', String(atEnd));
    last?.setAttribute('aria-disabled', String(atEnd));
  }
}

function clamp(value: number, min: number, max: number): number {
  return Number.isFinite(value) ? (value < min ? min : value > max ? max : value) : min;
}
