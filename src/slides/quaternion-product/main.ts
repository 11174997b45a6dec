/**
 * "Produto entre quatérnios": a calculator. The reader types p and q (scalar first, as
 * the lecture writes them) and sees (p0 + p1 i + p2 j + p3 k)(q0 + q1 i + q2 j + q3 k) expanded into
 * its sixteen terms, each term's product of units resolved by Hamilton's rules (with erratum 4:
 * the term p1q3 carries ik, not jk), the terms regrouped by unit, and the compact form
 * ⟨p0q0 − p·q, p0q + q0p + p × q⟩, all with live numbers; qp beside it, and the library's
 * `hamilton` as a check.
 */
import 'katex/dist/katex.min.css';
import { vec3 } from 'gl-matrix';
import {
  formatUnitProduct,
  lectureComponent,
  productTerms,
  sumTerms,
  UNIT_INDICES,
  UNIT_NAMES,
  type ProductTerm,
  type UnitIndex,
} from '../../math/quat-algebra';
import { hamilton } from '../../math/quat';
import { h, readoutLine } from '../../ui/shell/dom';
import { formatNumber } from '../../ui/format/format';
import { heading, paragraph } from '../../ui/shell/localized';
import { createModelStage } from '../../ui/scene/model-stage';
import { formatQuaternion, formatVector } from '../../ui/format/quaternion-text';
import { t } from '../../ui/shell/strings';
import { defineState, quaternion } from '../../ui/demo/url-state';
import { mountDemo } from '../../ui/demo/runtime';
import { quaternionFieldset } from '../../ui/widgets/quaternion-fields';
import { QuaternionReadout } from '../../ui/widgets/readouts';

const LIMIT = 1000;
const SUB = ['₀', '₁', '₂', '₃'] as const;

// p = 2 + i − j + 3k and q = 1 + 2i + 0.5j − k, in gl-matrix order [x, y, z, w].
const STATE = defineState({
  p: quaternion({ default: [1, -1, 3, 2], unit: false, min: -LIMIT, max: LIMIT }),
  q: quaternion({ default: [2, 0.5, -1, 1], unit: false, min: -LIMIT, max: LIMIT }),
});

/** The units a term multiplies, as the lecture writes them: '', 'i', 'ij', 'i²', … */
function unitsWritten(a: UnitIndex, b: UnitIndex): string {
  if (a === 0) return b === 0 ? '' : UNIT_NAMES[b];
  if (b === 0) return UNIT_NAMES[a];
  return a === b ? `${UNIT_NAMES[a]}²` : `${UNIT_NAMES[a]}${UNIT_NAMES[b]}`;
}

/** p₁q₃ */
const coefficientName = (term: ProductTerm) => `p${SUB[term.a]}q${SUB[term.b]}`;

/** "+ 1,500" / "− 1,500": a signed number for a sum written out. */
function signed(value: number, first: boolean, digits = 3): string {
  const text = formatNumber(Math.abs(value), digits);
  const negative = formatNumber(value, digits).startsWith('−');
  if (first) return negative ? `−${text}` : text;
  return negative ? ` − ${text}` : ` + ${text}`;
}

/** A number in parentheses when negative, for products written out: 2·(−1). */
const factor = (value: number) => {
  const text = formatNumber(value, 3);
  return text.startsWith('−') ? `(${text})` : text;
};

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  const p = new Float64Array(4),
    q = new Float64Array(4);
  const pq = new Float64Array(4),
    qp = new Float64Array(4),
    library = new Float64Array(4);
  let terms: ProductTerm[] = [];

  demo.view(
    createModelStage(
      context.stage,
      {
        pt: 'Dois aviões: à esquerda girado por pq, à direita por qp (normalizados, como rotações).',
        en: 'Two airplanes: on the left turned by pq, on the right by qp (normalized, as rotations).',
      },
      [
        { mesh: 'airplane', rotation: () => pq, label: () => 'pq' },
        { mesh: 'airplane', rotation: () => qp, label: () => 'qp' },
      ],
    ),
  );

  // ——— Controls ———
  const swap = h('button', { type: 'button' });
  demo.listen(swap, 'click', () => demo.set({ p: values.q, q: values.p }));

  // ——— The expansion (wide) ———
  const grid = h('div', { className: 'term-grid', role: 'table' });
  const regrouped = h('div', { className: 'regrouped' });
  const compact = h('div', { className: 'compact-form' });
  const erratum = h('p', { className: 'formula-note erratum-note' });

  // ——— Readouts ———
  const result = demo.own(new QuaternionReadout(4));
  const resultLine = h('p', { className: 'readout-line product-result' });
  const reversed = h('p', { className: 'readout-line reversed-result' });
  const check = h('p', { className: 'readout-line library-check' });

  function renderGrid(): void {
    const header = (text: string) =>
      h('span', { role: 'columnheader', className: 'term-header' }, text);
    const rows = [
      h(
        'div',
        { role: 'row', className: 'term-row' },
        header('×'),
        ...UNIT_INDICES.map((b) => header(b === 0 ? `q${SUB[b]}` : `q${SUB[b]} ${UNIT_NAMES[b]}`)),
      ),
      ...UNIT_INDICES.map((a) =>
        h(
          'div',
          { role: 'row', className: 'term-row' },
          h(
            'span',
            { role: 'rowheader', className: 'term-header' },
            a === 0 ? `p${SUB[a]}` : `p${SUB[a]} ${UNIT_NAMES[a]}`,
          ),
          ...terms.filter((term) => term.a === a).map(termCell),
        ),
      ),
    ];
    grid.setAttribute(
      'aria-label',
      t({ pt: 'Os dezesseis termos de pq', en: 'The sixteen terms of pq' }),
    );
    grid.replaceChildren(...rows);
  }

  function termCell(term: ProductTerm): HTMLElement {
    const written = unitsWritten(term.a, term.b);
    const lands = UNIT_NAMES[term.product.unit];
    const resolved = formatUnitProduct(term.product);
    const isErratum = term.a === 1 && term.b === 3;
    const value = formatNumber(term.value, 3);
    return h(
      'span',
      {
        role: 'cell',
        className: `term-cell lands-${term.product.unit}${isErratum ? ' erratum' : ''}`,
        'data-term': `p${term.a}q${term.b}`,
      },
      h('span', { className: 'term-symbolic' }, `${coefficientName(term)} ${written}`.trim()),
      written.length > 1 || written.endsWith('²')
        ? h('span', { className: 'term-rule' }, `${written} = ${resolved}`)
        : null,
      h(
        'span',
        { className: 'term-value' },
        `${term.product.sign < 0 ? '−' : ''}${factor(lectureComponent(p, term.a))}·${factor(lectureComponent(q, term.b))} = ${value}`,
        h('span', { className: 'term-unit' }, lands === '1' ? '' : ` ${lands}`),
      ),
      isErratum
        ? h('span', { className: 'erratum-tag' }, t({ pt: 'aula: jk ✗', en: 'lecture: jk ✗' }))
        : null,
    );
  }

  function renderRegrouped(): void {
    regrouped.replaceChildren(
      ...UNIT_INDICES.map((unit) => {
        const mine = terms.filter((term) => term.product.unit === unit);
        const symbolic = mine
          .map((term, i) => {
            const name = coefficientName(term);
            if (i === 0) return term.product.sign < 0 ? `−${name}` : name;
            return term.product.sign < 0 ? ` − ${name}` : ` + ${name}`;
          })
          .join('');
        const numeric = mine.map((term, i) => signed(term.value, i === 0)).join('');
        const total = lectureComponent(pq, unit);
        return h(
          'p',
          { className: `regrouped-line lands-${unit}` },
          h('span', { className: 'regrouped-unit' }, unit === 0 ? '1:' : `${UNIT_NAMES[unit]}:`),
          ' ',
          h('span', { className: 'regrouped-symbolic' }, symbolic),
          h(
            'span',
            { className: 'regrouped-numeric' },
            ` = ${numeric} = `,
            h('strong', {}, formatNumber(total, 3)),
          ),
        );
      }),
    );
  }

  function renderCompact(): void {
    const pv = Float64Array.of(p[0] as number, p[1] as number, p[2] as number);
    const qv = Float64Array.of(q[0] as number, q[1] as number, q[2] as number);
    const p0 = p[3] as number,
      q0 = q[3] as number;
    const dot = vec3.dot(pv, qv);
    const cross = vec3.cross(new Float64Array(3), pv, qv);
    const p0q = vec3.scale(new Float64Array(3), qv, p0);
    const q0p = vec3.scale(new Float64Array(3), pv, q0);
    compact.replaceChildren(
      readoutLine('p₀q₀ =', formatNumber(p0 * q0, 3)),
      readoutLine('p · q =', formatNumber(dot, 3)),
      readoutLine(
        t({ pt: 'escalar: p₀q₀ − p · q =', en: 'scalar: p₀q₀ − p · q =' }),
        formatNumber(p0 * q0 - dot, 3),
      ),
      readoutLine('p₀q =', formatVector(p0q)),
      readoutLine('q₀p =', formatVector(q0p)),
      readoutLine('p × q =', formatVector(cross)),
      readoutLine(
        t({ pt: 'vetor: p₀q + q₀p + p × q =', en: 'vector: p₀q + q₀p + p × q =' }),
        formatVector([pq[0] as number, pq[1] as number, pq[2] as number]),
      ),
      readoutLine(
        t({ pt: 'e qp troca só o sinal de p × q:', en: 'and qp flips only the sign of p × q:' }),
        `⟨${formatNumber(p0 * q0 - dot, 3)}${t({ pt: '; ', en: ', ' })}${formatVector([qp[0] as number, qp[1] as number, qp[2] as number])}⟩`,
      ),
    );
  }

  context.controls.append(
    quaternionFieldset(
      demo,
      ['p', 'q'],
      {
        limit: LIMIT,
        legend: { pt: 'Os fatores (escalar primeiro)', en: 'The factors (scalar first)' },
        caption: {
          pt: 'p = p₀ + p₁i + p₂j + p₃k e q = q₀ + q₁i + q₂j + q₃k, na ordem da aula.',
          en: 'p = p₀ + p₁i + p₂j + p₃k and q = q₀ + q₁i + q₂j + q₃k, in the lecture’s order.',
        },
      },
      h('div', { className: 'button-row' }, swap),
    ),
  );
  context.readouts.append(
    heading({ pt: 'O produto pq', en: 'The product pq' }),
    result.element,
    resultLine,
    reversed,
    check,
  );
  context.wide.append(
    h(
      'section',
      { className: 'formula-panel' },
      heading({
        pt: '1. Os dezesseis termos: cada componente de p vezes cada uma de q, e o produto das unidades',
        en: '1. The sixteen terms: each component of p times each of q, and the product of their units',
      }),
      grid,
      erratum,
      heading({ pt: '2. Agrupados por unidade', en: '2. Grouped by unit' }),
      regrouped,
      heading({ pt: '3. Na forma escalar e vetor', en: '3. As scalar and vector' }),
      paragraph(
        {
          pt: 'pq = ⟨p₀q₀ − p · q, p₀q + q₀p + p × q⟩, com p e q aqui as partes vetoriais:',
          en: 'pq = ⟨p₀q₀ − p · q, p₀q + q₀p + p × q⟩, with p and q here the vector parts:',
        },
        'formula-legend',
      ),
      compact,
    ),
  );

  return {
    render({ settled }) {
      p.set(values.p);
      q.set(values.q);
      terms = productTerms(p, q);
      sumTerms(pq, terms);
      hamilton(library, p, q);
      hamilton(qp, q, p);
      swap.textContent = t({ pt: 'Trocar p e q', en: 'Swap p and q' });
      renderGrid();
      renderRegrouped();
      renderCompact();
      erratum.textContent = t({
        pt: 'Correção (erro 4 da aula): na segunda linha da expansão o slide escreve “p₁q₃ jk”; o termo certo é p₁q₃ ik = −p₁q₃ j (destacado acima).',
        en: 'Correction (lecture erratum 4): in the second row of the expansion the slide writes “p₁q₃ jk”; the right term is p₁q₃ ik = −p₁q₃ j (highlighted above).',
      });
      result.set(pq);
      resultLine.textContent = `pq = ${formatQuaternion(pq, 4)}`;
      reversed.textContent = `qp = ${formatQuaternion(qp, 4)}`;
      const difference = Math.hypot(...pq.map((c, i) => c - (library[i] as number)));
      const size = Math.max(1, Math.hypot(...library));
      check.classList.toggle('bad', difference > 1e-12 * size);
      check.textContent =
        difference <= 1e-12 * size
          ? t({
              pt: '✓ Igual ao produto da biblioteca (hamilton em src/math).',
              en: '✓ Equal to the library’s product (hamilton in src/math).',
            })
          : t(
              { pt: '✗ Difere da biblioteca por {d}.', en: '✗ Differs from the library by {d}.' },
              { d: formatNumber(difference, 6) },
            );
      if (settled) context.announce(resultLine.textContent);
    },
  };
});
