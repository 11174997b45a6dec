/**
 * What the demos of sequences of turns share (slides "Comutatividade", "Equivalências" and "Ordem
 * das rotações"): the cue for the turn under way, the words for it, the model picker and the row
 * of presets.
 */
import type { vec3 } from 'gl-matrix';
import { turningAxis, type AxisFrame } from '../../math/sequence';
import { h } from '../shell/dom';
import type { ModelKind, TurnStage, TurnCue } from './turn-stage';
import { onPreferencesChange } from '../shell/preferences';
import type { DemoScope } from '../demo/runtime';
import type { Sequence } from '../demo/sequence-state';
import type { Field, Schema, Values } from '../demo/url-state';
import { t, type Bilingual } from '../shell/strings';
import { Choice } from '../widgets/controls';
import { compactAngle } from '../widgets/sequence-readout';
import { StepPlayer } from '../widgets/step-player';

export const MODEL_KINDS = ['cube', 'airplane'] as const;

/** The turn that is under way at `progress`, or about to start (none once all are done). */
export function currentTurn(steps: Sequence, progress: number): number | null {
  if (progress >= steps.length - 1e-9 || steps.length === 0) return null;
  return Math.max(0, Math.floor(progress + 1e-9));
}

/** The cue the stage draws for the turn under way (or about to start). */
export function turnCue(steps: Sequence, frame: AxisFrame, progress: number): TurnCue | null {
  const index = currentTurn(steps, progress);
  const step = index === null ? undefined : steps[index];
  if (index === null || !step) return null;
  const direction: vec3 = turningAxis(new Float64Array(3), steps, frame, index);
  const letter = 'xyz'[step.axis] as string;
  return {
    direction,
    axis: step.axis,
    sense: step.angleInRadians < 0 ? -1 : 1,
    label: frame === 'body' ? `${letter}′` : letter,
  };
}

/** "Ry(90°) about the world's y" / "… about the body's y′" for turn `index`. */
export function turnWords(steps: Sequence, frame: AxisFrame, index: number): string {
  const step = steps[index];
  if (!step) return '';
  const letter = 'xyz'[step.axis] as string;
  return t(
    frame === 'world'
      ? {
          pt: 'R{a}({angle}) em torno do eixo {a} do mundo',
          en: 'R{a}({angle}) about the world’s {a} axis',
        }
      : {
          pt: 'R{a}({angle}) em torno do eixo {a}′ do corpo',
          en: 'R{a}({angle}) about the body’s {a}′ axis',
        },
    { a: letter, angle: compactAngle(step.angleInRadians) },
  );
}

/** A demo with the URL's `model` (the model picker) and `t` (the step player's progress). */
type SequenceSchema = Schema & { readonly model: Field<ModelKind>; readonly t: Field<number> };

/** The model picker (the lettered cube or the airplane), bound to the URL's `model`. */
export function modelChoice<S extends SequenceSchema>(
  demo: DemoScope<S>,
  view: Pick<TurnStage, 'setModel'>,
): Choice<ModelKind> {
  // The stage follows the key, however it changes.
  demo.bind('model', { set: (kind: ModelKind) => view.setModel(kind), dispose: () => {} });
  return demo.control(
    'model',
    (value, input) =>
      new Choice<ModelKind>(
        { pt: 'Modelo', en: 'Model' },
        [
          {
            value: 'cube',
            label: { pt: 'Cubo com as faces nomeadas', en: 'Cube with named faces' },
          },
          { value: 'airplane', label: { pt: 'Avião', en: 'Airplane' } },
        ],
        value as ModelKind,
        input as (kind: ModelKind) => void,
      ),
  );
}

/**
 * The step player of a demo whose progress is the URL's `t`, bound to it: its moves are set
 * unsettled (nothing saved or announced mid-motion), and settled once it stops.
 */
export function stepPlayerFor<S extends SequenceSchema>(
  demo: DemoScope<S>,
  steps: number,
): StepPlayer {
  const player: StepPlayer = demo.bind(
    't',
    new StepPlayer({
      steps,
      value: demo.values.t as number,
      animate: (step) => demo.animate(step),
      onChange: (progress, settled) =>
        demo.set({ t: progress } as Partial<Values<S>>, { settled, from: player }),
    }),
  );
  return player;
}

export interface Preset {
  /** A plain string when it reads the same in both languages (a formula). */
  readonly label: Bilingual | string;
  readonly apply: () => void;
}

/** A labelled row of preset buttons. */
export function presetRow<S extends Schema>(
  demo: DemoScope<S>,
  caption: Bilingual,
  presets: readonly Preset[],
): HTMLElement {
  const title = h('span', { className: 'preset-caption' });
  const buttons = presets.map((preset) => {
    const button = h('button', { type: 'button', className: 'preset' });
    demo.listen(button, 'click', preset.apply);
    return { button, preset };
  });
  const row = h(
    'div',
    { className: 'preset-row', role: 'group' },
    title,
    h('div', { className: 'button-row' }, ...buttons.map((b) => b.button)),
  );
  const render = () => {
    title.textContent = t(caption);
    row.setAttribute('aria-label', t(caption));
    for (const { button, preset } of buttons)
      button.textContent = typeof preset.label === 'string' ? preset.label : t(preset.label);
  };
  render();
  demo.own(onPreferencesChange(render));
  return row;
}
