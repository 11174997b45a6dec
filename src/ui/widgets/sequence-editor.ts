/**
 * An editor for a sequence of elementary rotations: one row per turn, in the order the turns are
 * applied, each an axis (x, y, z, or none when rows may be left empty) and an angle slider with its
 * typed field. Empty rows are skipped, so a three-row editor holds zero to three turns.
 */
import type { AxisIndex } from '../../math/euler';
import type { ElementaryRotation } from '../../math/sequence';
import { h, uid } from '../shell/dom';
import { onPreferencesChange } from '../shell/preferences';
import type { Sequence } from '../demo/sequence-state';
import { t, type Bilingual } from '../shell/strings';
import { AngleSlider } from './angle-slider';

export interface SequenceEditorOptions {
  readonly rows: number;
  /** Whether a row may hold no turn (an option "—"). */
  readonly allowEmpty: boolean;
  readonly steps: Sequence;
  readonly maxRadians: number;
  /** The name of row i (0-based), e.g. "1st turn". */
  readonly rowLabel: (index: number) => Bilingual;
  readonly onChange: (steps: Sequence) => void;
}

interface Row {
  axis: AxisIndex | null;
  readonly select: HTMLSelectElement;
  readonly tag: HTMLElement;
  readonly slider: AngleSlider;
  readonly title: HTMLElement;
  readonly axisLabel: HTMLElement;
}

const NONE = '-';

export class SequenceEditor {
  readonly element: HTMLElement;
  private readonly rows: Row[] = [];
  private readonly unsubscribe: () => void;

  constructor(private readonly options: SequenceEditorOptions) {
    this.element = h('div', { className: 'sequence-editor' });
    for (let i = 0; i < options.rows; i++) {
      const id = uid('axis');
      const select = h('select', { id, className: 'axis-select' });
      if (options.allowEmpty) select.append(h('option', { value: NONE }, '—'));
      for (const letter of ['x', 'y', 'z']) select.append(h('option', { value: letter }, letter));
      const tag = h('span', { className: 'axis-tag', 'aria-hidden': 'true' });
      const title = h('span', { className: 'sequence-row-title' });
      const axisLabel = h('label', { for: id, className: 'axis-label' });
      const name = options.rowLabel(i);
      const slider = new AngleSlider({
        // Its own label is for screen readers (site.css hides it): the row's title shows the name.
        label: { pt: `${name.pt}: ângulo`, en: `${name.en}: angle` },
        minRadians: -options.maxRadians,
        maxRadians: options.maxRadians,
        valueRadians: 0,
        onInput: () => this.changed(),
      });
      const row: Row = { axis: null, select, tag, slider, title, axisLabel };
      select.addEventListener('change', () => {
        row.axis = select.value === NONE ? null : ((select.value.charCodeAt(0) - 120) as AxisIndex);
        this.renderRow(row);
        this.changed();
      });
      this.rows.push(row);
      this.element.append(
        h(
          'div',
          { className: 'sequence-row' },
          title,
          h('div', { className: 'axis-pick' }, axisLabel, tag, select),
          slider.element,
        ),
      );
    }
    this.set(options.steps);
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  /** The turns of the non-empty rows, in order. */
  get steps(): Sequence {
    const steps: ElementaryRotation[] = [];
    for (const row of this.rows) {
      if (row.axis !== null) steps.push({ axis: row.axis, angleInRadians: row.slider.radians });
    }
    return steps;
  }

  /** Shows a sequence (rows beyond it are left empty, or at 0° about x when they cannot be). */
  set(steps: Sequence): void {
    this.rows.forEach((row, i) => {
      const step = steps[i];
      row.axis = step ? step.axis : this.options.allowEmpty ? null : 0;
      row.slider.set(step ? step.angleInRadians : 0);
      this.renderRow(row);
    });
  }

  dispose(): void {
    this.unsubscribe();
    for (const row of this.rows) row.slider.dispose();
  }

  private changed(): void {
    this.options.onChange(this.steps);
  }

  private renderRow(row: Row): void {
    const letter = row.axis === null ? null : ('xyz'[row.axis] as string);
    row.select.value = letter ?? NONE;
    row.tag.className = letter ? `axis-tag axis-${letter}` : 'axis-tag axis-none';
    row.tag.textContent = letter ? letter.toUpperCase() : '·';
    for (const input of row.slider.element.querySelectorAll('input')) input.disabled = !letter;
  }

  private render(): void {
    this.rows.forEach((row, i) => {
      const name = t(this.options.rowLabel(i));
      row.title.textContent = name;
      row.axisLabel.textContent = t({ pt: 'eixo', en: 'axis' });
      row.select.setAttribute('aria-label', `${name}: ${t({ pt: 'eixo', en: 'axis' })}`);
    });
  }
}
