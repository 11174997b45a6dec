/**
 * "Propriedades": the quaternion product is not commutative, but it is associative and
 * distributive, real scalars commute with everything, every non-zero q has the inverse
 * q⁻¹ = ⟨q0, −v⟩/|q|², lengths multiply and conjugation reverses a product. Three quaternions p, q, r
 * (rolled at random from a seed, or typed) and a scalar α; every identity is checked live with the
 * numbers of both sides. The stage shows pq and qp as rotations: not the same.
 */
import 'katex/dist/katex.min.css';
import { quat, type ReadonlyQuat } from 'gl-matrix';
import { conjugate, hamilton, inverse, quatLength } from '../../math/quat';
import { seededRandom } from '../../math/random';
import { h } from '../../ui/shell/dom';
import { formatNumber } from '../../ui/format/format';
import { fieldset, heading } from '../../ui/shell/localized';
import { createModelStage } from '../../ui/scene/model-stage';
import { formatQuaternion, formatVector } from '../../ui/format/quaternion-text';
import { mountDemo } from '../../ui/demo/runtime';
import { t, type Bilingual } from '../../ui/shell/strings';
import { defineState, integer, number, quaternion, type QuatTuple } from '../../ui/demo/url-state';
import { NumberFields } from '../../ui/widgets/number-fields';
import { quaternionFieldset } from '../../ui/widgets/quaternion-fields';

const LIMIT = 100;
const FIRST_SEED = 1843;

/**
 * Three quaternions from a seed: components with one decimal in [−2, 2], so the products can be
 * checked by hand. Returned in gl-matrix order [x, y, z, w].
 */
function rollTriple(seed: number): [QuatTuple, QuatTuple, QuatTuple] {
  const random = seededRandom(seed);
  const one = (): QuatTuple => {
    const c = () => Math.round((random() * 4 - 2) * 10) / 10 + 0;
    return [c(), c(), c(), c()];
  };
  return [one(), one(), one()];
}

const [P, Q, R] = rollTriple(FIRST_SEED);
const STATE = defineState({
  p: quaternion({ default: P, unit: false, min: -LIMIT, max: LIMIT }),
  q: quaternion({ default: Q, unit: false, min: -LIMIT, max: LIMIT }),
  r: quaternion({ default: R, unit: false, min: -LIMIT, max: LIMIT }),
  s: number({ default: 2, min: -LIMIT, max: LIMIT }),
  seed: integer({ default: FIRST_SEED, min: 0, max: 2 ** 31 - 1 }),
});

type Q4 = Float64Array;
const q4 = (): Q4 => new Float64Array(4);
const mul = (a: ReadonlyQuat, b: ReadonlyQuat): Q4 => hamilton(q4(), a, b) as Q4;
const add = (a: ReadonlyQuat, b: ReadonlyQuat): Q4 => quat.add(q4(), a, b) as Q4;
const scale = (a: ReadonlyQuat, s: number): Q4 => quat.scale(q4(), a, s) as Q4;
const scalar = (s: number): Q4 => Float64Array.of(0, 0, 0, s);

/** One identity: a formula, its two sides (any number of them) and whether they should agree. */
interface Check {
  readonly formula: string;
  readonly name: Bilingual;
  readonly sides: readonly { label: string; value: ReadonlyQuat | number }[];
  /** false for pq ≠ qp, which is shown differing. */
  readonly holds: boolean;
  readonly note?: Bilingual;
}

/** Whether every side equals the first, to rounding (relative to the sides' size). */
function agree(sides: Check['sides']): { same: boolean; difference: number } {
  const first = sides[0]?.value ?? 0;
  let difference = 0;
  let size = 1;
  for (const side of sides) {
    const a = typeof first === 'number' ? [first] : Array.from(first);
    const b = typeof side.value === 'number' ? [side.value] : Array.from(side.value);
    const d = Math.hypot(...a.map((x, i) => x - (b[i] as number)));
    difference = Math.max(difference, d);
    size = Math.max(size, Math.hypot(...a), Math.hypot(...b));
  }
  return { same: difference <= 1e-12 * size, difference };
}

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  // ——— The checks, from the state ———
  let checks: Check[] = [];
  const pq = q4(),
    qp = q4();
  const update = () => {
    const p = Float64Array.from(values.p),
      q = Float64Array.from(values.q),
      r = Float64Array.from(values.r);
    const a = values.s;
    hamilton(pq, p, q);
    hamilton(qp, q, p);
    const length = quatLength(q);
    const qInverse = length > 0 ? (inverse(q4(), q) as Q4) : null;
    const cross = [
      (p[1] as number) * (q[2] as number) - (p[2] as number) * (q[1] as number),
      (p[2] as number) * (q[0] as number) - (p[0] as number) * (q[2] as number),
      (p[0] as number) * (q[1] as number) - (p[1] as number) * (q[0] as number),
    ];
    const twice = cross.map((c) => 2 * c);
    const direct = mul(conjugate(q4(), p), conjugate(q4(), q));
    const commute = Math.hypot(...cross) <= 1e-12 * Math.max(1, quatLength(p) * length);
    checks = [
      {
        formula: 'pq ≠ qp',
        name: { pt: 'Não comutativo', en: 'Not commutative' },
        sides: [
          { label: 'pq', value: pq },
          { label: 'qp', value: qp },
        ],
        holds: false,
        note: commute
          ? {
              pt: 'Aqui eles comutam: as partes vetoriais de p e q são paralelas (p × q = 0).',
              en: 'Here they commute: the vector parts of p and q are parallel (p × q = 0).',
            }
          : {
              pt: `Diferem por pq − qp = ⟨0, 2 p × q⟩ = ⟨0, ${formatVector(twice, 4, 'pt')}⟩.`,
              en: `They differ by pq − qp = ⟨0, 2 p × q⟩ = ⟨0, ${formatVector(twice, 4, 'en')}⟩.`,
            },
      },
      {
        formula: '(pq)r = p(qr)',
        name: { pt: 'Associativo', en: 'Associative' },
        sides: [
          { label: '(pq)r', value: mul(pq, r) },
          { label: 'p(qr)', value: mul(p, mul(q, r)) },
        ],
        holds: true,
      },
      {
        formula: 'p(q + r) = pq + pr',
        name: { pt: 'Distributivo (à esquerda)', en: 'Distributive (on the left)' },
        sides: [
          { label: 'p(q + r)', value: mul(p, add(q, r)) },
          { label: 'pq + pr', value: add(pq, mul(p, r)) },
        ],
        holds: true,
      },
      {
        formula: '(p + q)r = pr + qr',
        name: { pt: 'Distributivo (à direita)', en: 'Distributive (on the right)' },
        sides: [
          { label: '(p + q)r', value: mul(add(p, q), r) },
          { label: 'pr + qr', value: add(mul(p, r), mul(q, r)) },
        ],
        holds: true,
      },
      {
        formula: 'α(p + q) = αp + αq',
        name: { pt: 'Escalar distribui', en: 'A scalar distributes' },
        sides: [
          { label: 'α(p + q)', value: scale(add(p, q), a) },
          { label: 'αp + αq', value: add(scale(p, a), scale(q, a)) },
        ],
        holds: true,
      },
      {
        formula: 'αq = qα',
        name: { pt: 'Escalares comutam', en: 'Scalars commute' },
        sides: [
          { label: '⟨α, 0⟩ q', value: mul(scalar(a), q) },
          { label: 'q ⟨α, 0⟩', value: mul(q, scalar(a)) },
        ],
        holds: true,
      },
      {
        formula: '(αp)q = α(pq) = p(αq)',
        name: { pt: 'O escalar sai do produto', en: 'The scalar comes out of the product' },
        sides: [
          { label: '(αp)q', value: mul(scale(p, a), q) },
          { label: 'α(pq)', value: scale(pq, a) },
          { label: 'p(αq)', value: mul(p, scale(q, a)) },
        ],
        holds: true,
      },
      {
        formula: 'q q⁻¹ = q⁻¹ q = 1',
        name: { pt: 'Inversa', en: 'Inverse' },
        sides: qInverse
          ? [
              { label: 'q q⁻¹', value: mul(q, qInverse) },
              { label: 'q⁻¹ q', value: mul(qInverse, q) },
              { label: '1', value: scalar(1) },
            ]
          : [],
        holds: true,
        note: qInverse
          ? {
              pt: `q⁻¹ = ⟨q₀, −v⟩ / |q|² = ${formatQuaternion(qInverse, 4, 'pt')}`,
              en: `q⁻¹ = ⟨q₀, −v⟩ / |q|² = ${formatQuaternion(qInverse, 4, 'en')}`,
            }
          : {
              pt: 'q = 0 não tem inversa (|q|² = 0).',
              en: 'q = 0 has no inverse (|q|² = 0).',
            },
      },
      {
        formula: '|pq| = |p| |q|',
        name: { pt: 'O comprimento multiplica', en: 'Lengths multiply' },
        sides: [
          { label: '|pq|', value: quatLength(pq) },
          { label: '|p| |q|', value: quatLength(p) * length },
        ],
        holds: true,
      },
      {
        formula: '(pq)* = q* p*',
        name: { pt: 'Conjugado inverte a ordem', en: 'The conjugate reverses the order' },
        sides: [
          { label: '(pq)*', value: conjugate(q4(), pq) },
          { label: 'q* p*', value: mul(conjugate(q4(), q), conjugate(q4(), p)) },
        ],
        holds: true,
        note: {
          pt: `Na ordem direta não: p* q* = ${formatQuaternion(direct, 4, 'pt')}.`,
          en: `Not in the same order: p* q* = ${formatQuaternion(direct, 4, 'en')}.`,
        },
      },
    ];
  };

  demo.view(
    createModelStage(
      context.stage,
      {
        pt: 'Dois aviões: à esquerda girado por pq, à direita por qp (normalizados). Em geral não ficam iguais.',
        en: 'Two airplanes: on the left turned by pq, on the right by qp (normalized). In general they differ.',
      },
      [
        { mesh: 'airplane', rotation: () => pq, label: () => 'pq' },
        { mesh: 'airplane', rotation: () => qp, label: () => 'qp' },
      ],
    ),
  );

  // ——— Controls ———
  const alpha = new NumberFields(['α'], 'angle-field', () => {
    const typed = alpha.read();
    if (!typed) return;
    const value = typed[0] as number;
    if (Math.abs(value) > LIMIT) {
      alpha.fail(
        {
          pt: `Use um número entre −${LIMIT} e ${LIMIT}.`,
          en: `Use a number between −${LIMIT} and ${LIMIT}.`,
        },
        true,
      );
      return;
    }
    alpha.fail(null);
    demo.set({ s: value });
  });
  demo.own(alpha);
  const roll = h('button', { type: 'button' });
  const seedText = h('span', { className: 'seed-text' });
  demo.listen(roll, 'click', () => {
    const seed = (values.seed + 1) % 2 ** 31;
    const [p, q, r] = rollTriple(seed);
    demo.set({ seed, p, q, r });
  });

  // ——— Readouts ———
  const products = h('div', {});
  const summary = h('p', { className: 'readout-line big-readout' });
  const rows = h('tbody', {});
  const table = h(
    'table',
    { className: 'identity-table' },
    h('caption', { className: 'visually-hidden' }),
    h(
      'thead',
      {},
      h('tr', {}, h('th', { scope: 'col' }), h('th', { scope: 'col' }), h('th', { scope: 'col' })),
    ),
    rows,
  );

  function render(): void {
    update();
    alpha.write([values.s], 3);
    roll.textContent = t({ pt: 'Sortear outros p, q, r', en: 'Roll new p, q, r' });
    seedText.textContent = t({ pt: 'semente {seed}', en: 'seed {seed}' }, { seed: values.seed });
    const headers = table.querySelectorAll('thead th');
    const headerTexts: Bilingual[] = [
      { pt: 'Propriedade', en: 'Property' },
      { pt: 'Os dois lados', en: 'Both sides' },
      { pt: 'Confere?', en: 'Checks?' },
    ];
    headers.forEach((th, i) => (th.textContent = t(headerTexts[i] as Bilingual)));
    (table.querySelector('caption') as HTMLElement).textContent = t({
      pt: 'Cada propriedade com os valores dos dois lados',
      en: 'Each property with the values of both sides',
    });
    let holding = 0;
    rows.replaceChildren(
      ...checks.map((check) => {
        const { same, difference } = agree(check.sides);
        const expected = check.sides.length === 0 ? true : same === check.holds;
        if (check.holds && same && check.sides.length > 0) holding += 1;
        const verdict =
          check.sides.length === 0
            ? '—'
            : same
              ? `= ✓`
              : check.holds
                ? `≠ ✗ (${formatNumber(difference, 6)})`
                : t({ pt: '≠ diferem', en: '≠ they differ' });
        return h(
          'tr',
          { className: expected ? 'identity ok' : 'identity bad', 'data-formula': check.formula },
          h(
            'th',
            { scope: 'row' },
            h('span', { className: 'identity-formula' }, check.formula),
            h('span', { className: 'identity-name' }, t(check.name)),
          ),
          h(
            'td',
            {},
            ...check.sides.map((side) =>
              h(
                'span',
                { className: 'identity-side' },
                h('span', { className: 'readout-label' }, `${side.label} =`),
                ' ',
                typeof side.value === 'number'
                  ? formatNumber(side.value, 4)
                  : formatQuaternion(side.value, 4),
              ),
            ),
            check.note ? h('span', { className: 'identity-note' }, t(check.note)) : null,
          ),
          h('td', { className: 'identity-verdict' }, verdict),
        );
      }),
    );
    const commuted = agree(checks[0]?.sides ?? []).same;
    summary.textContent = t(
      {
        pt: '{differ}; {count} de {total} identidades valem',
        en: '{differ}; {count} of {total} identities hold',
      },
      {
        differ: commuted ? 'pq = qp' : 'pq ≠ qp',
        count: holding,
        total: checks.length - 1,
      },
    );
    products.replaceChildren(
      h(
        'p',
        { className: 'readout-line' },
        h('span', { className: 'readout-label' }, 'pq ='),
        ' ',
        formatQuaternion(pq),
      ),
      h(
        'p',
        { className: 'readout-line' },
        h('span', { className: 'readout-label' }, 'qp ='),
        ' ',
        formatQuaternion(qp),
      ),
    );
    context.announce(summary.textContent);
  }

  context.controls.append(
    quaternionFieldset(demo, ['p', 'q', 'r'], {
      limit: LIMIT,
      legend: {
        pt: 'Três quatérnios (escalar primeiro)',
        en: 'Three quaternions (scalar first)',
      },
      caption: {
        pt: 'Cada um é x₀ + x₁i + x₂j + x₃k, na ordem da aula.',
        en: 'Each is x₀ + x₁i + x₂j + x₃k, in the lecture’s order.',
      },
    }),
    fieldset({ pt: 'Um escalar real', en: 'A real scalar' }, alpha.element),
    h('div', { className: 'button-row' }, roll, seedText),
  );
  context.readouts.append(heading({ pt: 'O que vale', en: 'What holds' }), summary, products);
  context.wide.append(
    h(
      'section',
      { className: 'formula-panel' },
      heading({ pt: 'As propriedades, conferidas', en: 'The properties, checked' }),
      table,
    ),
  );
  return { render };
});
