/**
 * "Representando orientações": one orientation shown at once as Euler angles (any of the 24
 * conventions), axis–angle, a rotation matrix and a quaternion (in either component order). Every
 * field is editable, and the others follow; a paste box reads 3, 4, 9 or 16 numbers.
 */
import 'katex/dist/katex.min.css';
import type { quat } from 'gl-matrix';
import { createGpuMesh } from '../../gl/buffers';
import { createAirplane, createAxes } from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import {
  axisAngleFromQuat,
  canonical,
  mat3FromQuat,
  normalizeQuat,
  quatFromAxisAngle,
  quatFromMat3,
  quatFromRotationVector,
} from '../../math/quat';
import {
  determinant,
  orthogonalityError,
  reorthonormalize,
  ROTATION_TOLERANCE,
} from '../../math/matrix';
import {
  EULER_SEQUENCES,
  eulerFromQuat,
  gimbalLockDistance,
  quatFromEuler,
} from '../../math/euler';
import { h, uid } from '../../ui/shell/dom';
import { formatAngle, formatNumber, radiansToUnits, unitsToRadians } from '../../ui/format/format';
import { heading } from '../../ui/shell/localized';
import { getUnits } from '../../ui/shell/preferences';
import { parseRotationText } from '../../ui/format/paste-parse';
import { mountDemo } from '../../ui/demo/runtime';
import { axisLabels, clearStage, createStage } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { choice, defineState, quaternion } from '../../ui/demo/url-state';
import { Choice, conventionChoice } from '../../ui/widgets/controls';
import { NumberFields } from '../../ui/widgets/number-fields';
import { MatrixReadout } from '../../ui/widgets/readouts';

type QuatOrder = 'wxyz' | 'xyzw';
/** A message for one editor's fields. */
interface Note {
  readonly fields: NumberFields;
  readonly message: Bilingual;
}

const STATE = defineState({
  q: quaternion({ default: [0.1830127, 0.3415064, 0.1830127, 0.9034532] }),
  seq: choice(EULER_SEQUENCES, 'ZYX'),
  order: choice(['wxyz', 'xyzw'] as const, 'wxyz'),
});

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  /**
   * The orientation at full precision (the address keeps q to 6 decimals): an editor's commit
   * sets it, a q from elsewhere (a link, setState) replaces it.
   */
  const orientation: quat = new Float64Array(4);
  /**
   * The last commit, until the render it asked for: where the focus was (a field committed with
   * Enter is rewritten too if it keeps the focus), and a note shown once the views are written.
   */
  let committed: { focused: Element | null; note?: Note } | null = null;

  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'Um avião na orientação descrita pelos campos ao lado.',
        en: 'An airplane in the orientation the fields describe.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          plane: createGpuMesh(gl, createAirplane()),
          axes: createGpuMesh(gl, createAxes(1.6)),
        }),
        (gl, { renderer, plane, axes }, _frame, viewProjection) => {
          clearStage(gl);
          renderer.begin(viewProjection);
          renderer.draw(axes);
          renderer.draw(plane, orientation, [0, 0, 0], 1.1);
        },
      ),
      {
        azimuth: (-50 * Math.PI) / 180,
        elevation: (22 * Math.PI) / 180,
        distance: 7,
        target: [0, 0, 0],
      },
    ),
  );

  stage?.setLabels(axisLabels(1.6));

  // Euler angles.
  const sequence = demo.control('seq', (seq, input) => conventionChoice(seq, input));
  const euler = new NumberFields(['α', 'β', 'γ'], 'euler-fields', () => {
    const read = euler.readAngles();
    if (!read) return;
    quatFromEuler(orientation, read, values.seq);
    commit();
  });
  const lockNote = h('p', { className: 'lock-note', role: 'status' });
  const rotationVector = h('p', { className: 'readout-line' });

  // Axis–angle.
  const axis = new NumberFields(['x', 'y', 'z'], 'axis-fields', () => commitAxisAngle());
  const angle = new NumberFields(['θ'], 'angle-field', () => commitAxisAngle());
  function commitAxisAngle(): void {
    const a = axis.read();
    const theta = angle.readAngles();
    if (!a || !theta) return;
    if (Math.hypot(a[0] as number, a[1] as number, a[2] as number) === 0) {
      axis.fail(
        { pt: 'O eixo não pode ser o vetor nulo.', en: 'The axis cannot be the zero vector.' },
        true,
      );
      return;
    }
    quatFromAxisAngle(orientation, a, theta[0] as number);
    commit();
  }

  // Matrix.
  const matrix = new NumberFields(
    ['r11', 'r12', 'r13', 'r21', 'r22', 'r23', 'r31', 'r32', 'r33'],
    'matrix-fields',
    () => {
      const rows = matrix.read();
      if (!rows) return;
      const m = rowsToColumnMajor(rows);
      const error = orthogonalityError(m);
      const det = determinant(m);
      // Within the rounding of the 4 decimals shown (as the paste box allows), the nearest rotation.
      if (error > ROTATION_TOLERANCE || Math.abs(det - 1) > ROTATION_TOLERANCE) {
        pendingMatrix = m;
        matrixChecks.set(m);
        nearest.hidden = false;
        matrix.fail(
          {
            pt: `Não é uma rotação: ‖R Rᵀ − I‖ = ${formatNumber(error, 4, 'pt')}, det R = ${formatNumber(det, 4, 'pt')}. Os outros campos continuam na última rotação válida.`,
            en: `Not a rotation: ‖R Rᵀ − I‖ = ${formatNumber(error, 4, 'en')}, det R = ${formatNumber(det, 4, 'en')}. The other fields keep the last valid rotation.`,
          },
          true,
        );
        return;
      }
      quatFromMat3(orientation, reorthonormalize(m, m));
      commit();
    },
  );
  let pendingMatrix: Float64Array | null = null;
  const nearest = h('button', { type: 'button', className: 'nearest', hidden: true });
  demo.listen(nearest, 'click', () => {
    if (!pendingMatrix) return;
    quatFromMat3(orientation, reorthonormalize(new Float64Array(9), pendingMatrix));
    commit();
  });
  const matrixChecks = demo.own(new MatrixReadout(3, { showEntries: false }));

  // Quaternion, in either order.
  const quaternionOrder = demo.control(
    'order',
    (order, input) =>
      new Choice<QuatOrder>(
        { pt: 'Ordem das componentes', en: 'Component order' },
        [
          {
            value: 'wxyz',
            label: {
              pt: 'q0, q1, q2, q3 (escalar primeiro, como na aula)',
              en: 'q0, q1, q2, q3 (scalar first, as in the lecture)',
            },
          },
          {
            value: 'xyzw',
            label: {
              pt: 'x, y, z, w (escalar por último, gl-matrix e GLSL)',
              en: 'x, y, z, w (scalar last, gl-matrix and GLSL)',
            },
          },
        ],
        order,
        input,
      ),
  );
  const quaternionFields = new NumberFields(['', '', '', ''], 'quaternion-fields', () => {
    const read = quaternionFields.read();
    if (!read) return;
    const q =
      values.order === 'wxyz'
        ? [read[1] as number, read[2] as number, read[3] as number, read[0] as number]
        : read;
    const length = Math.hypot(...q);
    if (!(length > 0)) {
      quaternionFields.fail(
        {
          pt: 'O quatérnio nulo não representa uma rotação.',
          en: 'The zero quaternion is not a rotation.',
        },
        true,
      );
      return;
    }
    normalizeQuat(orientation, q);
    commit(
      Math.abs(length - 1) > 1e-9
        ? {
            fields: quaternionFields,
            message: {
              pt: `|q| era ${formatNumber(length, 4, 'pt')}; foi normalizado para 1.`,
              en: `|q| was ${formatNumber(length, 4, 'en')}; it was normalized to 1.`,
            },
          }
        : undefined,
    );
  });

  const editors = [euler, axis, angle, matrix, quaternionFields];
  for (const fields of editors) demo.own(fields);

  // Paste box.
  const pasteId = uid('paste');
  const paste = h('textarea', {
    id: pasteId,
    rows: 3,
    className: 'paste-box',
    spellcheck: 'false',
  });
  const pasteButton = h('button', { type: 'button' });
  const pasteResult = h('p', { className: 'paste-result', role: 'status' });
  let pasteMessage: Bilingual | null = null;
  demo.listen(pasteButton, 'click', () => {
    const result = parseRotationText(paste.value);
    switch (result.kind) {
      case 'error':
        paste.setAttribute('aria-invalid', 'true');
        pasteMessage = result.message;
        break;
      case 'euler-or-rotation-vector': {
        paste.removeAttribute('aria-invalid');
        const [a, b, c] = result.values as [number, number, number];
        // Labelled x, y, z or named so: a vector (the rotation vector θa, in radians), not three
        // Euler angles.
        if (result.rotationVector) {
          quatFromRotationVector(orientation, [a, b, c]);
          pasteMessage = {
            pt: 'Li 3 números: um vetor de rotação θ a, em radianos.',
            en: 'Read 3 numbers: a rotation vector θ a, in radians.',
          };
          commit();
          break;
        }
        // In the units and convention the text names ("ZYX(90°; −30°; 45°)"), else the page's.
        const units = result.units ?? getUnits();
        const seq = result.sequence ?? values.seq;
        quatFromEuler(
          orientation,
          [unitsToRadians(a, units), unitsToRadians(b, units), unitsToRadians(c, units)],
          seq,
        );
        pasteMessage = {
          pt: `Li 3 números: ângulos de Euler na convenção ${seq}${result.sequence ? ' (a do texto)' : ''}, em ${units === 'deg' ? 'graus' : 'radianos'}.`,
          en: `Read 3 numbers: Euler angles in the ${seq} convention${result.sequence ? ' (the text’s)' : ''}, in ${units === 'deg' ? 'degrees' : 'radians'}.`,
        };
        commit();
        break;
      }
      case 'axis-angle': {
        if (!(Math.hypot(...result.axis) > 0)) {
          paste.setAttribute('aria-invalid', 'true');
          pasteMessage = {
            pt: 'O eixo não pode ser o vetor nulo.',
            en: 'The axis cannot be the zero vector.',
          };
          break;
        }
        paste.removeAttribute('aria-invalid');
        quatFromAxisAngle(orientation, result.axis, unitsToRadians(result.angle, result.units));
        pasteMessage = {
          pt: `Li 4 números: um ângulo (em ${result.units === 'deg' ? 'graus' : 'radianos'}) e um eixo.`,
          en: `Read 4 numbers: an angle (in ${result.units === 'deg' ? 'degrees' : 'radians'}) and an axis.`,
        };
        commit();
        break;
      }
      case 'quaternion': {
        paste.removeAttribute('aria-invalid');
        // What gl-matrix prints (a Float32Array or Float64Array) is always x, y, z, w.
        const typed = /Float(32|64)Array/.test(paste.value);
        const order: QuatOrder =
          result.order === 'ambiguous' ? (typed ? 'xyzw' : values.order) : result.order;
        const [a, b, c, d] = result.values as [number, number, number, number];
        const q = order === 'wxyz' ? [b, c, d, a] : [a, b, c, d];
        if (!(Math.hypot(...q) > 0)) {
          paste.setAttribute('aria-invalid', 'true');
          pasteMessage = {
            pt: 'O quatérnio nulo não representa uma rotação.',
            en: 'The zero quaternion is not a rotation.',
          };
          break;
        }
        normalizeQuat(orientation, q);
        pasteMessage = {
          pt: `Li 4 números: um quatérnio na ordem ${order === 'wxyz' ? 'q0, q1, q2, q3 (escalar primeiro)' : 'x, y, z, w (escalar por último)'}${result.order === 'ambiguous' ? (typed ? ', a ordem do gl-matrix' : ', a ordem escolhida acima') : ''}.`,
          en: `Read 4 numbers: a quaternion in the order ${order === 'wxyz' ? 'q0, q1, q2, q3 (scalar first)' : 'x, y, z, w (scalar last)'}${result.order === 'ambiguous' ? (typed ? ', gl-matrix’s order' : ', the order chosen above') : ''}.`,
        };
        commit();
        break;
      }
      case 'matrix3':
      case 'matrix4': {
        const info = result.kind === 'matrix3' ? result : result.rotation;
        const m = Float64Array.from(info.columnMajor);
        const fixed = !info.isRotation;
        quatFromMat3(orientation, fixed ? reorthonormalize(new Float64Array(9), m) : m);
        paste.removeAttribute('aria-invalid');
        // A 4×4: say how it was read (its layout note) and what was left out (the translation).
        const extra =
          result.kind === 'matrix4'
            ? {
                pt: `${result.note ? ` ${result.note.pt}` : ''}${result.hasTranslation ? ` A translação (${result.translation.map((v) => formatNumber(v, 3, 'pt')).join('; ')}) não entra na orientação.` : ''}`,
                en: `${result.note ? ` ${result.note.en}` : ''}${result.hasTranslation ? ` The translation (${result.translation.map((v) => formatNumber(v, 3, 'en')).join(', ')}) is not part of the orientation.` : ''}`,
              }
            : { pt: '', en: '' };
        pasteMessage = {
          pt: `Li ${result.kind === 'matrix3' ? '9 números: uma matriz 3×3' : '16 números: uma matriz 4×4, da qual usei o bloco 3×3 de rotação'}${fixed ? '; ela não era uma rotação, então usei a rotação mais próxima' : ''}.${extra.pt}`,
          en: `Read ${result.kind === 'matrix3' ? '9 numbers: a 3×3 matrix' : '16 numbers: a 4×4 matrix, of which I used the 3×3 rotation block'}${fixed ? '; it was not a rotation, so I used the nearest rotation' : ''}.${extra.en}`,
        };
        commit();
        break;
      }
    }
    renderPaste();
  });
  function renderPaste(): void {
    pasteButton.textContent = t({ pt: 'Ler', en: 'Read' });
    pasteResult.textContent = pasteMessage ? t(pasteMessage) : '';
  }

  /** A new orientation from one editor: every other view follows. */
  function commit(note?: Note): void {
    canonical(orientation, normalizeQuat(orientation, orientation));
    for (const fields of editors) fields.fail(null);
    nearest.hidden = true;
    pendingMatrix = null;
    committed = { focused: document.activeElement, note };
    const [x = 0, y = 0, z = 0, w = 1] = orientation;
    demo.set({ q: [x, y, z, w] });
  }

  /** Writes every view of the orientation; `force` rewrites the field just typed in as well. */
  function renderViews(force: boolean): void {
    const degrees = getUnits() === 'deg';
    const angles = eulerFromQuat(new Float64Array(3), orientation, values.seq);
    // Each angle says which axis it turns about, in this convention: "α · Z" for ZYX.
    euler.setLabels(['α', 'β', 'γ'].map((name, i) => `${name} · ${values.seq[i] ?? ''}`));
    euler.write(
      Array.from(angles, (a) => radiansToUnits(a)),
      degrees ? 2 : 4,
      force,
    );
    const distance = gimbalLockDistance(angles, values.seq);
    lockNote.textContent =
      // The same threshold the conversion uses to call it a lock (|sin β| ≈ |β| ≤ 1e-7).
      distance <= 1e-7
        ? t({
            pt: 'Gimbal lock: nesta convenção só a soma (ou a diferença) do primeiro e do terceiro ângulo está definida; o terceiro foi posto em 0.',
            en: 'Gimbal lock: in this convention only the sum (or difference) of the first and third angles is defined; the third was set to 0.',
          })
        : '';
    const unitAxis = new Float64Array(3);
    const theta = axisAngleFromQuat(unitAxis, orientation);
    axis.write(Array.from(unitAxis), 4, force);
    rotationVector.textContent = t(
      {
        pt: 'Vetor de rotação θ a = ({x}; {y}; {z}) rad',
        en: 'Rotation vector θ a = ({x}, {y}, {z}) rad',
      },
      {
        x: formatNumber(theta * (unitAxis[0] as number), 4),
        y: formatNumber(theta * (unitAxis[1] as number), 4),
        z: formatNumber(theta * (unitAxis[2] as number), 4),
      },
    );
    angle.write([radiansToUnits(theta)], degrees ? 2 : 4, force);
    const m = mat3FromQuat(new Float64Array(9), orientation);
    matrix.write(
      [0, 1, 2].flatMap((r) => [m[r] as number, m[3 + r] as number, m[6 + r] as number]),
      4,
      force,
    );
    matrixChecks.set(m);
    const [x, y, z, w] = [
      orientation[0] as number,
      orientation[1] as number,
      orientation[2] as number,
      orientation[3] as number,
    ];
    const shown = values.order === 'wxyz' ? [w, x, y, z] : [x, y, z, w];
    const names = values.order === 'wxyz' ? ['q0', 'q1', 'q2', 'q3'] : ['x', 'y', 'z', 'w'];
    quaternionFields.setLabels(names);
    quaternionFields.write(shown, 4, force);
    nearest.textContent = t({
      pt: 'Usar a rotação mais próxima',
      en: 'Use the nearest rotation',
    });
    renderPaste();
    context.announce(
      t(
        {
          pt: 'Rotação de {angle} em torno de ({x}; {y}; {z})',
          en: 'Rotation by {angle} about ({x}, {y}, {z})',
        },
        {
          angle: formatAngle(theta),
          x: formatNumber(unitAxis[0] as number, 3),
          y: formatNumber(unitAxis[1] as number, 3),
          z: formatNumber(unitAxis[2] as number, 3),
        },
      ),
    );
  }

  const section = (title: Bilingual, ...children: (Node | null)[]) =>
    h(
      'section',
      { className: 'representation' },
      heading(title),
      ...children.filter((c): c is Node => c !== null),
    );
  const angleUnitsNote = h('p', { className: 'units-note' });
  const pasteLabel = h('label', { for: pasteId });

  context.controls.append(
    section(
      { pt: 'Ângulos de Euler', en: 'Euler angles' },
      sequence.element,
      euler.element,
      angleUnitsNote,
      lockNote,
    ),
    section({ pt: 'Eixo–ângulo', en: 'Axis–angle' }, axis.element, angle.element, rotationVector),
    section(
      { pt: 'Quatérnio', en: 'Quaternion' },
      quaternionOrder.element,
      quaternionFields.element,
    ),
  );
  context.readouts.append(
    section(
      { pt: 'Matriz de rotação', en: 'Rotation matrix' },
      matrix.element,
      nearest,
      matrixChecks.element,
    ),
    h('div', { className: 'paste' }, pasteLabel, paste, pasteButton, pasteResult),
  );

  return {
    render({ changed }) {
      if (!committed && changed.has('q'))
        canonical(orientation, normalizeQuat(orientation, values.q));
      const last = committed;
      committed = null;
      angleUnitsNote.textContent = t(
        { pt: 'Ângulos em {units}.', en: 'Angles in {units}.' },
        { units: getUnits() === 'deg' ? t('degrees') : t('radians') },
      );
      pasteLabel.textContent = t({
        pt: 'Colar números (3 ângulos de Euler, 4 de um quatérnio, 9 de uma matriz 3×3 ou 16 de uma 4×4):',
        en: 'Paste numbers (3 Euler angles, 4 quaternion components, 9 of a 3×3 matrix or 16 of a 4×4):',
      });
      renderViews(last !== null && document.activeElement === last.focused);
      last?.note?.fields.fail(last.note.message);
    },
  };
});

/** Nine numbers in reading order (rows) as a column-major mat3. */
function rowsToColumnMajor(rows: readonly number[]): Float64Array {
  const m = new Float64Array(9);
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) m[3 * c + r] = rows[3 * r + c] as number;
  return m;
}
