/**
 * "Gimbal lock": when the inner ring's axis lines up with the outer ring's, the two turn
 * the model about the same line and one degree of freedom is lost (for as long as the middle angle
 * stays there). The rig with its distance-to-lock meter, the slide's two cases as presets (Z-X-Z at
 * β = 0, X-Y-Z at β = π/2) with their matrices live beside the symbolic forms, and a check that at
 * the lock turning α or γ by the same amount (γ the other way where α − γ counts, compare.ts) ends
 * in the same orientation.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import type { mat3 } from 'gl-matrix';
import { lockSign } from '../../math/gimbal';
import { mat3FromQuat } from '../../math/quat';
import { wrapAngle } from '../../math/euler';
import type { AxisOrder } from '../../math/gimbal';
import { mountDemo } from '../../ui/demo/runtime';
import { h } from '../../ui/shell/dom';
import { formatAngle, formatNumber } from '../../ui/format/format';
import { GimbalDemo, gimbalFields } from '../../ui/scene/gimbal-demo';
import { heading, paragraph } from '../../ui/shell/localized';
import { getUnits } from '../../ui/shell/preferences';
import { t, type Bilingual } from '../../ui/shell/strings';
import { choice, defineState } from '../../ui/demo/url-state';
import { MatrixReadout } from '../../ui/widgets/readouts';
import { compareNudges } from './compare';

type PresetId = 'zxz' | 'xyz';

/** The slide's two cases: the sequence, the lock's β, and R there as a function of s = α + γ. */
const PRESETS: Readonly<
  Record<
    PresetId,
    {
      order: AxisOrder;
      beta: number;
      /** The button's text, with {lock} for the lock's β in the reader's units. */
      button: Bilingual;
      /** R at the lock, symbolically, with {lock} as above. */
      formula: string;
      /** R at the lock, column-major, from s = α + γ. */
      locked: (out: mat3, s: number) => mat3;
    }
  >
> = {
  zxz: {
    order: 'ZXZ',
    beta: 0,
    button: { pt: 'Z-X-Z com β = 0', en: 'Z-X-Z at β = 0' },
    formula: 'Rz(α) Rx(0) Rz(γ) = Rz(α + γ)',
    locked: (out, s) =>
      setRows(out, [Math.cos(s), -Math.sin(s), 0, Math.sin(s), Math.cos(s), 0, 0, 0, 1]),
  },
  xyz: {
    order: 'XYZ',
    beta: Math.PI / 2,
    button: { pt: 'X-Y-Z com β = {lock}', en: 'X-Y-Z at β = {lock}' },
    formula: 'Rx(α) Ry({lock}) Rz(γ)',
    locked: (out, s) =>
      setRows(out, [0, 0, 1, Math.sin(s), Math.cos(s), 0, -Math.cos(s), Math.sin(s), 0]),
  },
};

/** π/2 as the reader would write it: 90° or π/2. */
const quarterTurn = () => (getUnits() === 'deg' ? '90°' : 'π/2');

/** Writes a matrix given in reading order (rows) into column-major `out`. */
function setRows(out: mat3, rows: readonly number[]): mat3 {
  for (let r = 0; r < 3; r++)
    for (let c = 0; c < 3; c++) out[3 * c + r] = rows[3 * r + c] as number;
  return out;
}

const STATE = defineState({
  ...gimbalFields({ seq: 'XYZ', alpha: degToRad(30), beta: degToRad(90), gamma: degToRad(20) }),
  preset: choice(['zxz', 'xyz', 'none'] as const, 'xyz'),
});

/** How far the comparison line turns α, and γ (the other way where α − γ counts). */
const NUDGE = degToRad(20);

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  const m = new Float64Array(9);
  const formulaMatrix = new Float64Array(9);
  const live = demo.own(new MatrixReadout(3));
  const formula = demo.own(new MatrixReadout(3, { showChecks: false }));
  const caseLine = h('p', { className: 'readout-line formula-line' });
  const differenceLine = h('p', { className: 'readout-line lock-check' });
  const compareLine = h('p', { className: 'readout-line compare-line' });
  const formulaLabel = h('p', { className: 'matrix-label' });
  const formulaBox = h('div', { className: 'matrix-box' }, formulaLabel, formula.element);
  const comparison = { gammaNudge: 0, apart: 0 };

  /** The preset in force: the one chosen, as long as its sequence is the one mounted. */
  const preset = (): PresetId | null =>
    values.preset !== 'none' && PRESETS[values.preset].order === values.seq ? values.preset : null;

  const presetButtons = (Object.keys(PRESETS) as PresetId[]).map((id) => {
    const button = h('button', { type: 'button', className: 'preset' });
    demo.listen(button, 'click', () =>
      demo.set({ preset: id, seq: PRESETS[id].order, beta: PRESETS[id].beta }),
    );
    return { id, button };
  });

  const gimbal = new GimbalDemo(demo, {
    label: {
      pt: 'Um avião preso a um cardã de três anéis; no travamento, os dois anéis cujos eixos se alinham ficam contornados de amarelo.',
      en: 'An airplane held by a three-ring gimbal; at the lock, the two rings whose axes line up are outlined in yellow.',
    },
    view: { azimuth: degToRad(-72), elevation: degToRad(24) },
    onSequenceChosen: () => demo.set({ preset: 'none' }),
  });

  const presetsGroup = h(
    'div',
    { className: 'button-row preset-row', role: 'group', 'aria-labelledby': 'presets-label' },
    ...presetButtons.map((p) => p.button),
  );
  const presetsLabel = paragraph(
    { pt: 'Os casos do slide:', en: 'The slide’s cases:' },
    'presets-label',
  );
  presetsLabel.id = 'presets-label';

  context.controls.append(
    presetsLabel,
    presetsGroup,
    gimbal.sequenceControl,
    gimbal.ringControls,
    gimbal.buttons,
  );
  context.readouts.append(
    gimbal.lockReadout,
    h(
      'section',
      { className: 'lock-matrices' },
      heading({ pt: 'A matriz, ao vivo', en: 'The matrix, live' }),
      caseLine,
      h(
        'div',
        { className: 'matrix-pair' },
        h(
          'div',
          { className: 'matrix-box' },
          h('p', { className: 'matrix-label' }, 'R ='),
          live.element,
        ),
        formulaBox,
      ),
      differenceLine,
      compareLine,
    ),
    gimbal.orientationReadout,
  );

  return {
    render(info) {
      gimbal.render(info);
      for (const { id, button } of presetButtons) {
        button.textContent = t(PRESETS[id].button, { lock: quarterTurn() });
        button.setAttribute('aria-pressed', String(preset() === id));
      }
      mat3FromQuat(m, gimbal.orientation);
      live.set(m);
      const angles = gimbal.angles();
      const { gammaNudge, apart } = compareNudges(comparison, angles, values.seq, NUDGE);
      compareLine.textContent = t(
        {
          pt: 'Girar α em +{nudge} ou γ em {gammaNudge}: as duas orientações ficam a {apart} uma da outra{same}.',
          en: 'Turning α by +{nudge} or γ by {gammaNudge}: the two orientations end {apart} apart{same}.',
        },
        {
          nudge: formatAngle(NUDGE),
          gammaNudge: (gammaNudge < 0 ? '−' : '+') + formatAngle(Math.abs(gammaNudge)),
          apart: formatAngle(apart),
          same:
            apart < 1e-6 ? t({ pt: ' (a mesma orientação)', en: ' (the same orientation)' }) : '',
        },
      );
      compareLine.classList.toggle('locked', apart < 1e-6);
      const id = preset();
      formulaBox.hidden = id === null;
      if (id === null) {
        caseLine.textContent = t({
          pt: 'Escolha um dos casos do slide para comparar R com a sua forma travada.',
          en: 'Pick one of the slide’s cases to compare R with its locked form.',
        });
        differenceLine.textContent = '';
        return;
      }
      const chosen = PRESETS[id];
      const s = wrapAngle(angles[0] + angles[2]);
      chosen.locked(formulaMatrix, s);
      formula.set(formulaMatrix);
      caseLine.textContent = t(
        {
          pt: 'Caso do slide: R = {formula}, que depende só de α + γ = {s}.',
          en: 'The slide’s case: R = {formula}, which depends on α + γ = {s} alone.',
        },
        { formula: chosen.formula.replace('{lock}', quarterTurn()), s: formatAngle(s) },
      );
      formulaLabel.textContent = t(
        { pt: 'Forma travada, com α + γ = {s}:', en: 'Locked form, with α + γ = {s}:' },
        { s: formatAngle(s) },
      );
      let difference = 0;
      for (let i = 0; i < 9; i++)
        difference += ((m[i] as number) - (formulaMatrix[i] as number)) ** 2;
      difference = Math.sqrt(difference);
      const equal = difference < 1e-9;
      differenceLine.textContent = t(
        equal
          ? {
              pt: '‖R − forma travada‖ = {d}: iguais. Só α + γ importa.',
              en: '‖R − locked form‖ = {d}: equal. Only α + γ matters.',
            }
          : gimbal.rig.isLocked
            ? {
                pt: '‖R − forma travada‖ = {d}: diferentes. Em β = {beta} o cardã também trava, mas noutra forma: ali conta {combination}.',
                en: '‖R − locked form‖ = {d}: different. At β = {beta} the gimbal locks too, but in another form: there {combination} counts.',
              }
            : {
                pt: '‖R − forma travada‖ = {d}: diferentes. Com β = {beta}, fora do travamento, α e γ contam cada um por si.',
                en: '‖R − locked form‖ = {d}: different. With β = {beta}, away from the lock, α and γ count each on its own.',
              },
        {
          d: formatNumber(difference, 3),
          beta: formatAngle(angles[1]),
          combination: lockSign(angles, values.seq) > 0 ? 'α + γ' : 'α − γ',
        },
      );
      differenceLine.classList.toggle('locked', equal);
    },
  };
});
