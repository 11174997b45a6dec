/**
 * Live readouts: a quaternion in the lecture's order (q0 first, the scalar), and a 3×3 matrix with
 * its rotation checks, R Rᵀ = I and det R = 1, which turn red when they fail.
 */
import type { ReadonlyMat3, ReadonlyQuat } from 'gl-matrix';
import { determinant, orthogonalityError } from '../../math/matrix';
import { h } from '../shell/dom';
import { formatNumber, formatSmall } from '../format/format';
import { onPreferencesChange } from '../shell/preferences';
import { t } from '../shell/strings';
import { MatrixGrid } from './matrix-grid';

/** q = q0 + q1 i + q2 j + q3 k, shown with the scalar first and saying so. */
export class QuaternionReadout {
  readonly element: HTMLElement;
  private readonly cells: HTMLElement[];
  private readonly caption: HTMLElement;
  private value: ReadonlyQuat = [0, 0, 0, 1];
  private readonly unsubscribe: () => void;

  /** `name` is the quaternion's letter in the component names (q0 … q3, p0 … p3). */
  constructor(
    private readonly digits = 4,
    private readonly name = 'q',
  ) {
    const names = [0, 1, 2, 3].map((i) => `${name}${i}`);
    const units = ['', 'i', 'j', 'k'];
    this.cells = names.map(() => h('span', { className: 'value' }));
    this.caption = h('span', { className: 'readout-caption' });
    this.element = h(
      'figure',
      { className: 'readout quaternion-readout' },
      h(
        'div',
        { className: 'quaternion-terms' },
        ...names.map((name, i) =>
          h(
            'span',
            { className: 'term' },
            h('span', { className: 'name' }, name),
            this.cells[i] as HTMLElement,
            units[i] ? h('span', { className: 'unit' }, units[i] as string) : null,
          ),
        ),
      ),
      h('figcaption', {}, this.caption),
    );
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  /** Takes gl-matrix order [x, y, z, w]; shows w first. */
  set(q: ReadonlyQuat): void {
    this.value = q;
    this.render();
  }

  /** The text a screen reader would hear, for the demo's polite summary. */
  summary(): string {
    const [x, y, z, w] = [this.value[0], this.value[1], this.value[2], this.value[3]];
    return `${this.name} = ${[w, x, y, z].map((c) => formatNumber(c, 3)).join('; ')}`;
  }

  dispose(): void {
    this.unsubscribe();
  }

  private render(): void {
    const order = [this.value[3], this.value[0], this.value[1], this.value[2]];
    order.forEach((c, i) => {
      (this.cells[i] as HTMLElement).textContent = formatNumber(c, this.digits);
    });
    this.caption.textContent = t('quaternionOrder');
  }
}

/** A 3×3 matrix (column-major in memory, shown in rows) with live rotation checks. */
export class MatrixReadout {
  readonly element: HTMLElement;
  private readonly grid = new MatrixGrid();
  private readonly orthogonality: HTMLElement;
  private readonly det: HTMLElement;
  private readonly verdict: HTMLElement;
  private value: ReadonlyMat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  private readonly unsubscribe: () => void;

  /**
   * `showEntries: false` keeps only the checks (when the entries are shown elsewhere);
   * `showChecks: false` only the entries (for a matrix known to be a rotation, shown beside one).
   * `rounding`, for a matrix made from typed, rounded values: off a rotation by less than this it
   * reads "≈ a rotation, up to rounding" instead of failing (ROTATION_TOLERANCE).
   */
  private readonly tolerance: number;

  constructor(
    private readonly digits = 3,
    { showEntries = true, showChecks = true, rounding = 0 } = {},
  ) {
    this.tolerance = Math.max(1e-6, rounding);
    this.orthogonality = h('span', { className: 'check' });
    this.det = h('span', { className: 'check' });
    this.verdict = h('span', { className: 'verdict' });
    this.element = h(
      'figure',
      { className: 'readout matrix-readout' },
      showEntries ? this.grid.element : null,
      showChecks ? h('figcaption', {}, this.orthogonality, this.det, this.verdict) : null,
    );
    this.unsubscribe = onPreferencesChange(() => this.render());
    this.render();
  }

  set(m: ReadonlyMat3): void {
    this.value = m;
    this.render();
  }

  dispose(): void {
    this.unsubscribe();
  }

  private render(): void {
    // Stored column-major, shown row by row.
    this.grid.set(
      [0, 1, 2].flatMap((r) =>
        [0, 1, 2].map((c) => formatNumber(this.value[3 * c + r] as number, this.digits)),
      ),
    );
    const error = orthogonalityError(this.value);
    const det = determinant(this.value);
    const detError = Math.abs(det - 1);
    const exact = error < 1e-6 && detError < 1e-6;
    const tolerance = this.tolerance;
    const close = error < tolerance && detError < tolerance;
    // Below 1e-12 the error is rounding, and its digits change with every edit: say just that.
    this.orthogonality.textContent =
      error < 1e-12 ? '‖R Rᵀ − I‖ < 10⁻¹²' : t('orthogonalityError', { value: formatSmall(error) });
    this.orthogonality.classList.toggle('bad', !(error < tolerance));
    this.det.textContent = t('determinant', { value: formatNumber(det, 4) });
    this.det.classList.toggle('bad', !(detError < tolerance));
    this.verdict.textContent = exact
      ? `✓ ${t('isRotation')}`
      : close
        ? `≈ ${t('roundedRotation')}`
        : `✗ ${t('notRotation')}`;
    this.verdict.classList.toggle('bad', !close);
  }
}
