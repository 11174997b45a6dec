/**
 * A 3×3 matrix drawn between brackets, as on paper: entries are given row by row as text, so the
 * same grid shows numbers (MatrixReadout) and formulas (the symbolic Euler products).
 */
import { h } from '../shell/dom';

export class MatrixGrid {
  readonly element: HTMLElement;
  private readonly cells: HTMLElement[] = [];

  /** `label` names the matrix for screen readers (its entries are read as a table). */
  constructor({ className = '', label = '' } = {}) {
    const grid = h('div', { className: 'matrix-grid', role: 'table' });
    if (label) grid.setAttribute('aria-label', label);
    for (let r = 0; r < 3; r++) {
      const row = h('div', { role: 'row', className: 'matrix-row' });
      for (let c = 0; c < 3; c++) {
        const cell = h('span', { role: 'cell', className: 'value' });
        this.cells.push(cell);
        row.append(cell);
      }
      grid.append(row);
    }
    this.element = h('div', { className: `matrix-brackets ${className}`.trim() }, grid);
  }

  /** Nine entries, row by row. */
  set(entries: readonly string[]): void {
    this.cells.forEach((cell, i) => {
      const text = entries[i] ?? '';
      if (cell.textContent !== text) cell.textContent = text;
    });
  }

  /** Names the matrix for screen readers. */
  setLabel(label: string): void {
    this.element.firstElementChild?.setAttribute('aria-label', label);
  }
}
