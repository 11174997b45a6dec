/**
 * "Rotações em 3D": a rotation matrix is orthogonal with determinant 1, and its columns
 * are the rotated basis. The reader edits any entry and sees the properties break (the checks turn
 * red, the cube shears or stretches), then repairs it with the nearest rotation.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { mat4 } from 'gl-matrix';
import type { FrameInfo } from '../../gl/frame';
import { createGpuMesh } from '../../gl/buffers';
import { AXIS_COLORS, createArrow, createAxisLines, createCube } from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { determinant, reorthonormalize } from '../../math/matrix';
import { greatCircleRotation } from '../../math/sphere';
import { mat3FromEuler } from '../../math/euler';
import { mat3FromQuat } from '../../math/quat';
import { randomUnitQuat, seededRandom } from '../../math/random';
import { mountDemo } from '../../ui/demo/runtime';
import { h } from '../../ui/shell/dom';
import { formatNumber } from '../../ui/format/format';
import { actionButton, heading } from '../../ui/shell/localized';
import { axisLabels, clearStage, createStage, type StageLabel } from '../../ui/scene/stage';
import { t } from '../../ui/shell/strings';
import { defineState, vector3 } from '../../ui/demo/url-state';
import { NumberFields } from '../../ui/widgets/number-fields';
import { MatrixReadout } from '../../ui/widgets/readouts';

const START = mat3FromEuler(
  new Float64Array(9),
  [degToRad(35), degToRad(-20), degToRad(15)],
  'ZYX',
);
const column = (m: ArrayLike<number>, c: number) =>
  [m[3 * c] as number, m[3 * c + 1] as number, m[3 * c + 2] as number] as const;
const LIMIT = { min: -100, max: 100 };
/** Column arrows are drawn this many times the column's length, to reach out of the unit cube. */
const ARROW = 1.6;
const WORLD_AXIS = 2.4;

const STATE = defineState({
  c1: vector3({ default: column(START, 0), ...LIMIT }),
  c2: vector3({ default: column(START, 1), ...LIMIT }),
  c3: vector3({ default: column(START, 2), ...LIMIT }),
});

mountDemo({
  state: STATE,
  setup(demo) {
    const { context, values } = demo;
    /** The matrix shown (column-major), possibly not a rotation: the state's three columns. */
    const m = new Float64Array(9);
    /** Writes `m`, changed in place, to the state. */
    const save = () => demo.set({ c1: column(m, 0), c2: column(m, 1), c3: column(m, 2) });

    const model = mat4.create();
    const stage = demo.view(
      createStage(
        context.stage,
        {
          pt: 'Um cubo transformado pela matriz, com as três colunas desenhadas como setas a partir da origem.',
          en: 'A cube transformed by the matrix, with its three columns drawn as arrows from the origin.',
        },
        withResources(
          (gl) => ({
            rotated: new MeshRenderer(gl, 'quaternion'),
            matrixRoute: new MeshRenderer(gl, 'matrix'),
            cube: createGpuMesh(gl, createCube(1)),
            axes: createGpuMesh(gl, createAxisLines(WORLD_AXIS)),
            arrows: AXIS_COLORS.map((color) =>
              createGpuMesh(
                gl,
                createArrow(1, color, { shaftRadius: 0.035, headRadius: 0.09, headLength: 0.22 }),
              ),
            ),
          }),
          (
            gl,
            { rotated, matrixRoute, cube, axes, arrows },
            _frame: FrameInfo,
            viewProjection: mat4,
          ) => {
            clearStage(gl);
            // The cube through the matrix itself (any matrix: the matrix route).
            for (let c = 0; c < 3; c++)
              for (let r = 0; r < 3; r++) model[4 * c + r] = m[3 * c + r] as number;
            matrixRoute.begin(viewProjection);
            matrixRoute.drawWithMatrix(cube, model);
            // The world axes, thin and faint, and each column as an arrow of its own length.
            rotated.begin(viewProjection, { ambient: 0.6 });
            rotated.draw(axes, [0, 0, 0, 1], [0, 0, 0], 1);
            arrows.forEach((arrow, i) => {
              const c = column(m, i);
              const length = Math.hypot(...c);
              if (length < 1e-9) return;
              rotated.draw(
                arrow,
                greatCircleRotation(new Float64Array(4), [0, 0, 1], c),
                [0, 0, 0],
                ARROW * length,
              );
            });
          },
        ),
        { azimuth: degToRad(-40), elevation: degToRad(24), distance: 7.5, target: [0, 0, 0] },
      ),
    );
    const columnLabels: StageLabel[] = [0, 1, 2].map((i) => ({
      text: `c${'₁₂₃'[i]}`,
      className: `axis-${'xyz'[i]}`,
      at: () => {
        const c = column(m, i);
        const reach = ARROW * 1.1;
        return [c[0] * reach, c[1] * reach, c[2] * reach];
      },
    }));
    stage?.setLabels([
      ...axisLabels(WORLD_AXIS / 1.12).map((l) => ({ ...l, className: `${l.className} faint` })),
      ...columnLabels,
    ]);

    const fields: NumberFields = demo.own(
      new NumberFields(
        ['r11', 'r12', 'r13', 'r21', 'r22', 'r23', 'r31', 'r32', 'r33'],
        'matrix-fields',
        () => {
          const rows = fields.read();
          if (!rows) return;
          if (rows.some((v) => Math.abs(v) > LIMIT.max)) {
            fields.fail(
              { pt: 'Use entradas entre −100 e 100.', en: 'Use entries between −100 and 100.' },
              true,
            );
            return;
          }
          for (let r = 0; r < 3; r++)
            for (let c = 0; c < 3; c++) m[3 * c + r] = rows[3 * r + c] as number;
          save();
        },
      ),
    );
    const checks = demo.own(new MatrixReadout(3, { showEntries: false }));
    const columnsInfo = h('div', { className: 'column-checks' });
    const reflection = h('p', { className: 'readout-line' });

    const repair = actionButton({ pt: 'Rotação mais próxima', en: 'Nearest rotation' }, () => {
      reorthonormalize(m, m);
      save();
    });
    const identity = actionButton({ pt: 'Identidade', en: 'Identity' }, () => {
      m.set([1, 0, 0, 0, 1, 0, 0, 0, 1]);
      save();
    });
    let seed = Date.now() >>> 0;
    const random = actionButton({ pt: 'Rotação ao acaso', en: 'Random rotation' }, () => {
      seed = (seed + 0x9e3779b9) >>> 0;
      mat3FromQuat(m, randomUnitQuat(new Float64Array(4), seededRandom(seed)));
      save();
    });

    context.controls.append(
      h(
        'section',
        { className: 'representation' },
        heading({ pt: 'A matriz R (edite qualquer entrada)', en: 'The matrix R (edit any entry)' }),
        fields.element,
      ),
      h('div', { className: 'button-row' }, repair, identity, random),
    );
    context.readouts.append(
      heading({ pt: 'Propriedades', en: 'Properties' }),
      checks.element,
      columnsInfo,
      reflection,
    );
    return {
      render() {
        [values.c1, values.c2, values.c3].forEach((c, i) => m.set(c, 3 * i));
        fields.write(
          [0, 1, 2].flatMap((r) => [m[r] as number, m[3 + r] as number, m[6 + r] as number]),
          4,
        );
        checks.set(m);
        const c = [column(m, 0), column(m, 1), column(m, 2)] as const;
        const dot = (a: readonly [number, number, number], b: readonly [number, number, number]) =>
          a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        const row = (text: string, value: number, target: number) =>
          h(
            'span',
            { className: Math.abs(value - target) < 1e-6 ? 'check' : 'check bad' },
            `${text} = ${formatNumber(value, 3)}`,
          );
        columnsInfo.replaceChildren(
          h(
            'p',
            { className: 'readout-line' },
            t({ pt: 'Colunas unitárias:', en: 'Unit columns:' }),
            ' ',
            ...c.flatMap((v, i) => [row(`|c${'₁₂₃'[i]}|`, Math.hypot(...v), 1), ' ']),
          ),
          h(
            'p',
            { className: 'readout-line' },
            t({ pt: 'Colunas perpendiculares:', en: 'Perpendicular columns:' }),
            ' ',
            row('c₁·c₂', dot(c[0], c[1]), 0),
            ' ',
            row('c₁·c₃', dot(c[0], c[2]), 0),
            ' ',
            row('c₂·c₃', dot(c[1], c[2]), 0),
          ),
        );
        const det = determinant(m);
        reflection.textContent =
          det < 0
            ? t({
                pt: 'det R < 0: é uma reflexão, não uma rotação (o cubo aparece espelhado).',
                en: 'det R < 0: a reflection, not a rotation (the cube is mirrored).',
              })
            : '';
        context.announce(checks.element.textContent ?? '');
      },
    };
  },
});
