/**
 * Pieces of the complex-number readouts: names in their point's colour, formulas written with live
 * numbers (HTML: there is no KaTeX at run time), and angle sums that say when they wrapped.
 */
import { wrapAngle } from '../../math/euler';
import type { Complex } from '../format/complex-text';
import { formatComplex } from '../format/complex-text';
import { h } from '../shell/dom';
import { formatAngle, formatNumber } from '../format/format';
import { getUnits } from '../shell/preferences';
import { t } from '../shell/strings';

type Part = Node | string;

/**
 * A name (z, w, zw) in its colour, bold, so colour is never the only cue. Function names (cos φ)
 * are `upright`, as formulas write them.
 */
export function toneName(text: string, tone: string, upright = false): HTMLElement {
  return h(
    'span',
    { className: upright ? 'cx-name upright' : 'cx-name', style: `--tone: ${tone}` },
    text,
  );
}

/** One line of a formula. */
export function formula(...parts: Part[]): HTMLElement {
  return h('p', { className: 'readout-line cx-formula' }, ...parts);
}

/** A continuation line, indented under the one before (starts with =). */
export function continued(...parts: Part[]): HTMLElement {
  return h('p', { className: 'readout-line cx-formula cx-continued' }, ...parts);
}

/** Room between two statements on one line (a space, widened). */
export function gap(): HTMLElement {
  return h('span', { className: 'cx-gap' }, ' ');
}

/** A superscript. */
export function sup(...parts: Part[]): HTMLElement {
  return h('sup', {}, ...parts);
}

/** A number as shown in the readouts (2 decimals unless said). */
export function num(x: number, digits = 2): string {
  return formatNumber(x, digits);
}

/** A factor in a product: negative numbers in parentheses, 1,50·(−0,50). */
export function factor(x: number, digits = 2): string {
  return bracketed(num(x, digits));
}

/** a + bi. */
export function complexText(z: Complex, digits = 2): string {
  return formatComplex(z, digits);
}

/** r·e^{iφ}, with the angle in the reader's units. */
export function polar(r: number, angle: number, digits = 2): HTMLElement {
  return h(
    'span',
    { className: 'cx-polar-value' },
    `${num(r, digits)} e`,
    sup('i·', bracketed(formatAngle(angle))),
  );
}

/** Text for a factor: in parentheses when negative, i·(−45°). */
function bracketed(text: string): string {
  return text.startsWith('−') ? `(${text})` : text;
}

/**
 * "a + b = s", where s = a + b may be outside (−180°, 180°]: then "≡ s′" follows, s′ the argument
 * the product really reports, and the returned flag says so.
 */
export function angleSum(
  a: number,
  b: number,
): { readonly parts: Part[]; readonly wrapped: boolean } {
  const sum = a + b;
  const wrapped = Math.abs(wrapAngle(sum) - sum) > 1e-9;
  const parts: Part[] = [`${formatAngle(a)} + ${formatAngle(b)}`];
  if (b < 0) parts[0] = `${formatAngle(a)} + (${formatAngle(b)})`;
  parts.push(` = ${formatAngle(sum)}`);
  if (wrapped) {
    parts.push(
      h(
        'span',
        { className: 'cx-wrap' },
        ` ≡ ${formatAngle(wrapAngle(sum))}`,
        h(
          'span',
          { className: 'cx-wrap-note' },
          ` (${t({ pt: 'uma volta de diferença', en: 'one full turn apart' })})`,
        ),
      ),
    );
  }
  return { parts, wrapped };
}

/** Text with `^(…)` written as superscripts: 'z = r e^(iφ)' gives 'z = r e' and a <sup>iφ</sup>. */
export function withSuperscripts(text: string): Part[] {
  const parts: Part[] = [];
  let rest = text;
  for (let match = /\^\(([^)]*)\)/.exec(rest); match; match = /\^\(([^)]*)\)/.exec(rest)) {
    if (match.index > 0) parts.push(rest.slice(0, match.index));
    parts.push(sup(match[1] ?? ''));
    rest = rest.slice(match.index + match[0].length);
  }
  if (rest) parts.push(rest);
  return parts;
}

/** A notable angle in the reader's units, as people write it: 90° or π/2 (`radians` is that text). */
export function notableAngle(degrees: number, radians: string): string {
  return getUnits() === 'deg' ? `${String(degrees).replace('-', '−')}°` : radians;
}
