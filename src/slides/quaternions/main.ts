/**
 * "Quatérnios": Hamilton's four units 1, i, j, k and their multiplication table (row ×
 * column), each product explained by the rule that gives it (i² = j² = k² = ijk = −1, ij = k = −ji,
 * …). Beside the algebra, the geometry it will stand for: each of i, j, k as a rotation is a half
 * turn about x, y, z, and a product a·b turns by b first, then by a; the cube shows both turns.
 */
import 'katex/dist/katex.min.css';
import {
  formatUnitProduct,
  UNIT_INDICES,
  UNIT_NAMES,
  unitProduct,
  type UnitIndex,
} from '../../math/quat-algebra';
import { hamilton, quatFromAxisAngle } from '../../math/quat';
import { h } from '../../ui/shell/dom';
import { formatAngle } from '../../ui/format/format';
import { fieldset, heading, paragraph } from '../../ui/shell/localized';
import { createModelStage } from '../../ui/scene/model-stage';
import { formatQuaternion } from '../../ui/format/quaternion-text';
import { t, type Bilingual } from '../../ui/shell/strings';
import { angle, choice, defineState } from '../../ui/demo/url-state';
import { mountDemo } from '../../ui/demo/runtime';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { QuaternionReadout } from '../../ui/widgets/readouts';

const UNITS = ['1', 'i', 'j', 'k'] as const;
type Unit = (typeof UNITS)[number];
const AXIS_LETTER = ['', 'x', 'y', 'z'] as const;

const STATE = defineState({
  row: choice(UNITS, 'i'),
  col: choice(UNITS, 'j'),
  // How far each half turn has gone, 0 to 180°: the column's (first), then the row's.
  first: angle({ default: Math.PI, min: 0, max: Math.PI }),
  second: angle({ default: Math.PI, min: 0, max: Math.PI }),
});

const indexOf = (unit: Unit) => UNITS.indexOf(unit) as UnitIndex;

/** Why a·b is what it is, in words, from Hamilton's rules. */
function explanation(a: UnitIndex, b: UnitIndex): Bilingual {
  const A = UNIT_NAMES[a],
    B = UNIT_NAMES[b];
  const result = formatUnitProduct(unitProduct(a, b));
  if (a === 0 && b === 0)
    return { pt: '1 · 1 = 1: o 1 real de sempre.', en: '1 · 1 = 1: the usual real 1.' };
  if (a === 0)
    return {
      pt: `1 · ${B} = ${B}: multiplicar por 1 não muda nada (1 é o elemento neutro).`,
      en: `1 · ${B} = ${B}: multiplying by 1 changes nothing (1 is the identity).`,
    };
  if (b === 0)
    return {
      pt: `${A} · 1 = ${A}: multiplicar por 1 não muda nada, de nenhum dos lados.`,
      en: `${A} · 1 = ${A}: multiplying by 1 changes nothing, on either side.`,
    };
  if (a === b)
    return {
      pt: `${A}² = −1: cada unidade imaginária ao quadrado dá −1, como i em ℂ (regra de Hamilton: i² = j² = k² = ijk = −1).`,
      en: `${A}² = −1: each imaginary unit squares to −1, like i in ℂ (Hamilton’s rule: i² = j² = k² = ijk = −1).`,
    };
  const forward = (b - a + 3) % 3 === 1;
  if (forward) {
    // ij = k, jk = i, ki = j: along the cycle i → j → k → i.
    const derivation: Record<string, Bilingual> = {
      ij: {
        pt: 'De ijk = −1, multiplique os dois lados por k à direita: ij·k² = −k, isto é, −ij = −k.',
        en: 'From ijk = −1, multiply both sides by k on the right: ij·k² = −k, that is, −ij = −k.',
      },
      jk: {
        pt: 'De ijk = −1, multiplique por i à esquerda: i²·jk = −i, isto é, −jk = −i.',
        en: 'From ijk = −1, multiply by i on the left: i²·jk = −i, that is, −jk = −i.',
      },
      ki: {
        pt: 'De ij = k, multiplique por i à esquerda: i²j = ik, então ik = −j; trocando a ordem o sinal troca, ki = j.',
        en: 'From ij = k, multiply by i on the left: i²j = ik, so ik = −j; swapping the order flips the sign, ki = j.',
      },
    };
    const why = derivation[`${A}${B}`] as Bilingual;
    return {
      pt: `${A}${B} = ${result}: na ordem do ciclo i → j → k → i o sinal é +. ${why.pt}`,
      en: `${A}${B} = ${result}: along the cycle i → j → k → i the sign is +. ${why.en}`,
    };
  }
  return {
    pt: `${A}${B} = ${result}: contra o ciclo i → j → k → i o sinal troca, ${A}${B} = −${B}${A} = ${result}. A ordem dos fatores importa: o produto não é comutativo.`,
    en: `${A}${B} = ${result}: against the cycle i → j → k → i the sign flips, ${A}${B} = −${B}${A} = ${result}. The order of the factors matters: the product does not commute.`,
  };
}

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  // ——— The rotation: the column's half turn first, then the row's ———
  const firstTurn = new Float64Array(4);
  const secondTurn = new Float64Array(4);
  const pose = new Float64Array(4);
  const unitAxis = (unit: UnitIndex): [number, number, number] =>
    [1, 2, 3].map((i) => (i === unit ? 1 : 0)) as [number, number, number];
  const update = () => {
    const a = indexOf(values.row),
      b = indexOf(values.col);
    // The unit quaternion e = ⟨0, e⟩ is the half turn ⟨cos 90°, e sin 90°⟩; 1 turns nothing.
    quatFromAxisAngle(firstTurn, unitAxis(b), b === 0 ? 0 : values.first);
    quatFromAxisAngle(secondTurn, unitAxis(a), a === 0 ? 0 : values.second);
    hamilton(pose, secondTurn, firstTurn);
  };
  const product = () => unitProduct(indexOf(values.row), indexOf(values.col));
  /** Whether each half turn the product makes has gone all the way. */
  const bothDone = () =>
    (values.row === '1' || values.second === Math.PI) &&
    (values.col === '1' || values.first === Math.PI);
  /**
   * The axis drawn: the one being turned about now (the column's, then the row's) and, once both
   * turns are done, the axis of the one half turn they add up to (k's z for i j), as the readout
   * says; none when the product is ±1.
   */
  const currentAxis = (): [number, number, number] | null => {
    const a = indexOf(values.row),
      b = indexOf(values.col);
    if (bothDone()) {
      const { unit } = product();
      return unit === 0 ? null : unitAxis(unit);
    }
    if (b !== 0 && values.first < Math.PI) return unitAxis(b);
    return a === 0 ? null : unitAxis(a);
  };

  demo.view(
    createModelStage(
      context.stage,
      {
        pt: 'Um cubo com faces marcadas, girado pelo produto escolhido na tabela: primeiro a meia-volta da coluna, depois a da linha. A seta mostra o eixo do giro em curso e, com os dois feitos, o eixo da única meia-volta que eles somam.',
        en: 'A cube with lettered faces, turned by the product chosen in the table: first the column’s half turn, then the row’s. The arrow shows the axis of the turn under way and, once both are done, the axis of the one half turn they add up to.',
      },
      [
        {
          mesh: 'cube',
          rotation: () => pose,
          label: () => `${values.row} · ${values.col} = ${formatUnitProduct(product())}`,
          axis: currentAxis,
        },
      ],
      { axisLength: 1.3, camera: { distance: 7.4, azimuth: (-50 * Math.PI) / 180 } },
    ),
  );

  // ——— The table ———
  const caption = h('caption', {});
  const corner = h('th', { scope: 'col' }, '×');
  const cells: HTMLButtonElement[][] = [];
  const table = h(
    'table',
    { className: 'unit-table', 'data-keys': 'own' },
    caption,
    h('thead', {}, h('tr', {}, corner, ...UNITS.map((u) => h('th', { scope: 'col' }, u)))),
    h(
      'tbody',
      {},
      ...UNIT_INDICES.map((a) => {
        const row: HTMLButtonElement[] = [];
        cells.push(row);
        return h(
          'tr',
          {},
          h('th', { scope: 'row' }, UNITS[a] as string),
          ...UNIT_INDICES.map((b) => {
            const text = formatUnitProduct(unitProduct(a, b));
            const button = h(
              'button',
              {
                type: 'button',
                className: `unit-cell${text.startsWith('−') ? ' negative' : ''}`,
                'data-row': UNITS[a],
                'data-col': UNITS[b],
              },
              text,
            );
            button.addEventListener('click', () => choose(a, b));
            button.addEventListener('focus', () => {
              if (indexOf(values.row) !== a || indexOf(values.col) !== b) choose(a, b);
            });
            row.push(button);
            return h('td', {}, button);
          }),
        );
      }),
    ),
  );
  // Arrow keys move between cells (one Tab stop for the whole table).
  table.addEventListener('keydown', (event) => {
    const moves: Record<string, [number, number]> = {
      ArrowUp: [-1, 0],
      ArrowDown: [1, 0],
      ArrowLeft: [0, -1],
      ArrowRight: [0, 1],
    };
    const move = moves[event.key];
    if (!move) return;
    event.preventDefault();
    const a = (indexOf(values.row) + move[0] + 4) % 4;
    const b = (indexOf(values.col) + move[1] + 4) % 4;
    choose(a as UnitIndex, b as UnitIndex);
    cells[a]?.[b]?.focus();
  });
  function choose(a: UnitIndex, b: UnitIndex): void {
    // A new product starts with both turns done: the table's answer first.
    demo.set({ row: UNITS[a] as Unit, col: UNITS[b] as Unit, first: Math.PI, second: Math.PI });
  }
  const explain = h('p', { className: 'unit-explanation', 'aria-live': 'polite' });

  // ——— The two half turns ———
  const sliders = [
    angleSliderFor(demo, 'first', { label: { pt: '', en: '' } }),
    angleSliderFor(demo, 'second', { label: { pt: '', en: '' } }),
  ];
  const noTurn = paragraph(
    {
      pt: 'O 1 não gira nada: como rotação, é a identidade.',
      en: 'The 1 turns nothing: as a rotation, it is the identity.',
    },
    'readout-line',
  );

  // ——— Readouts ———
  const result = h('p', { className: 'readout-line big-readout' });
  const asRotation = h('p', { className: 'readout-line' });
  const quaternion = demo.own(new QuaternionReadout(4));
  const signNote = h('p', { className: 'readout-line formula-note' });

  function render(): void {
    update();
    const a = indexOf(values.row),
      b = indexOf(values.col);
    caption.textContent = t({
      pt: 'Linha × coluna: clique num produto',
      en: 'Row × column: click a product',
    });
    cells.forEach((row, r) =>
      row.forEach((cell, c) => {
        const selected = r === a && c === b;
        cell.setAttribute('aria-pressed', String(selected));
        cell.tabIndex = selected ? 0 : -1;
        cell.setAttribute(
          'aria-label',
          `${UNITS[r]} × ${UNITS[c]} = ${formatUnitProduct(unitProduct(r as UnitIndex, c as UnitIndex))}`,
        );
      }),
    );
    explain.textContent = t(explanation(a, b));
    const turnLabel = (unit: UnitIndex, order: Bilingual): Bilingual => ({
      pt: `${order.pt}: ${UNIT_NAMES[unit]}, meia-volta em torno de ${AXIS_LETTER[unit]}`,
      en: `${order.en}: ${UNIT_NAMES[unit]}, half turn about ${AXIS_LETTER[unit]}`,
    });
    sliders[0]?.setLabel(
      turnLabel(b, { pt: '1º, a coluna', en: '1st, the column' }),
      b === 0 ? undefined : (AXIS_LETTER[b] as 'x' | 'y' | 'z'),
    );
    sliders[1]?.setLabel(
      turnLabel(a, { pt: '2º, a linha', en: '2nd, the row' }),
      a === 0 ? undefined : (AXIS_LETTER[a] as 'x' | 'y' | 'z'),
    );
    sliders[0]?.element.toggleAttribute('hidden', b === 0);
    sliders[1]?.element.toggleAttribute('hidden', a === 0);
    noTurn.hidden = a !== 0 && b !== 0;
    const done = bothDone();
    result.textContent = `${values.row} · ${values.col} = ${formatUnitProduct(product())}`;
    quaternion.set(pose);
    asRotation.textContent = done
      ? t(rotationWords(product()))
      : t(
          {
            pt: 'A caminho: q = {q} (os giros ainda não chegaram a 180°).',
            en: 'On the way: q = {q} (the turns have not reached 180° yet).',
          },
          { q: formatQuaternion(pose, 3) },
        );
    signNote.textContent =
      product().unit === 0
        ? t({
            pt: '+1 e −1 são a mesma rotação: nenhuma. O sinal é só da álgebra.',
            en: '+1 and −1 are the same rotation: none at all. The sign belongs to the algebra alone.',
          })
        : t({
            pt: 'Como rotações, {u} e −{u} são a mesma meia-volta: o sinal da tabela não aparece no cubo (q e −q giram igual).',
            en: 'As rotations, {u} and −{u} are the same half turn: the table’s sign does not show on the cube (q and −q turn alike).',
          }).replace(/\{u\}/g, UNIT_NAMES[product().unit]);
    context.announce(`${result.textContent}. ${explain.textContent}`);
  }

  /** A unit product as a rotation, in words. */
  function rotationWords(p: { sign: 1 | -1; unit: UnitIndex }): Bilingual {
    if (p.unit === 0)
      return {
        pt: `Como rotação: nenhuma (${p.sign < 0 ? '−1' : '1'} não gira).`,
        en: `As a rotation: none (${p.sign < 0 ? '−1' : '1'} does not turn).`,
      };
    const axis = AXIS_LETTER[p.unit];
    const half = formatAngle(Math.PI);
    return {
      pt: `Como rotação: ${half} em torno de ${axis} (a seta), a mesma que ${UNIT_NAMES[p.unit]} sozinho.`,
      en: `As a rotation: ${half} about ${axis} (the arrow), the same as ${UNIT_NAMES[p.unit]} alone.`,
    };
  }

  context.controls.append(
    h(
      'section',
      { className: 'unit-table-section' },
      heading({ pt: 'A tabela de multiplicação', en: 'The multiplication table' }),
      table,
      explain,
    ),
    fieldset(
      {
        pt: 'Como rotações: cada unidade é uma meia-volta',
        en: 'As rotations: each unit is a half turn',
      },
      ...sliders.map((s) => s.element),
      noTurn,
    ),
  );
  context.readouts.append(
    heading({ pt: 'O produto escolhido', en: 'The chosen product' }),
    result,
    quaternion.element,
    asRotation,
    signNote,
  );
  return { render };
});
