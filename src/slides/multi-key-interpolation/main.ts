/**
 * "Interpolando mais que duas rotações": three to six keys the student sets (an arcball
 * drag on the view turns the selected key; times typed per key; keys added, removed, reordered),
 * the airplane flying through them by piecewise slerp or by SQUAD, the path of its nose on a
 * sphere for both, and |ω(t)| plotted for both with the key times marked: slerp's jumps at every
 * inner key, SQUAD's does not.
 *
 * Test hooks: each row of `.joint-table` is a `tr` with `data-key` (1-based), `data-time`, and
 * `data-slerp-before`, `data-slerp-after`, `data-squad-before`, `data-squad-after` (|ω| in rad/s a
 * moment before and after the key). The canvas has `data-ball-cx`, `data-ball-cy`, `data-ball-r`
 * (the arcball, in CSS pixels from its border-box corner).
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import type { mat4, quat, ReadonlyQuat } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import {
  createAirplane,
  createSphere,
  createTube,
  createWireSphere,
  type Color,
} from '../../gl/geometry';
import type { FrameInfo } from '../../gl/frame';
import { FIELD_OF_VIEW, MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { conjugate, rotateVec3 } from '../../math/quat';
import { sampleQuatSpline, type QuatSpline, type SplineKind } from '../../math/interpolate';
import { viewToWorldOf } from '../../math/arcball';
import type { ArcballControl, Ball } from '../../ui/pointer/arcball-control';
import type { ArcballOverlay } from '../../ui/pointer/arcball-overlay';
import { h, uid } from '../../ui/shell/dom';
import {
  formatAngle,
  formatNumber,
  formatQuaternionPair,
  parseTypedNumber,
} from '../../ui/format/format';
import { actionButton, fieldset, heading, legend, paragraph } from '../../ui/shell/localized';
import { getUnits } from '../../ui/shell/preferences';
import { HIGHLIGHT, scaled } from '../../ui/scene/sphere-scene';
import { clearStage, createStage, type StageLabel } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { angle, choice, defineState, integer, number } from '../../ui/demo/url-state';
import { mountDemo } from '../../ui/demo/runtime';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { choiceFor } from '../../ui/widgets/controls';
import { parameterPlayerFor } from '../../ui/widgets/parameter-player';
import { plotFor } from '../../ui/widgets/plot';
import { numberRefusal } from '../../ui/widgets/typed-input';
import {
  addKey,
  angularSpeed,
  DEFAULT_KEYS,
  joints,
  keysField,
  MAX_KEYS,
  MIN_KEYS,
  moveKey,
  removeKey,
  retimeKey,
  speedCurve,
  splineOf,
  timeRange,
  turnKey,
  type Joint,
  type Key,
} from './keys';

const KINDS = ['slerp', 'squad'] as const satisfies readonly SplineKind[];
const KIND_NAMES: Record<SplineKind, Bilingual> = {
  slerp: { pt: 'slerp por partes', en: 'piecewise slerp' },
  squad: { pt: 'SQUAD', en: 'SQUAD' },
};
const KIND_COLORS: Record<SplineKind, { css: string; gl: Color }> = {
  slerp: { css: '#b03a2e', gl: [0.72, 0.22, 0.17] },
  squad: { css: '#1f7a6d', gl: [0.1, 0.47, 0.42] },
};

const STATE = defineState({
  // The camera's turn about the vertical: dragging is the arcball's, so a slider turns the view.
  view: angle({ default: degToRad(-58), min: -Math.PI, max: Math.PI }),
  u: number({ min: 0, max: 1, default: 0.35, step: 0.001 }),
  keys: keysField,
  key: integer({ min: 1, max: MAX_KEYS, default: 2 }),
  kind: choice(KINDS, 'squad'),
});

const CAMERA = {
  azimuth: degToRad(-58),
  elevation: degToRad(24),
  distance: 7,
  target: [0, 0, 0] as const,
};
const RADIUS = 1.6;
const PLANE_SCALE = 0.72;
const NOSE_TIP = 1.2;
const GHOST_SCALE = 0.2;
const GHOST_AT = RADIUS + 0.38;
/**
 * Points along each nose path: a 5-sided tube of 120 segments, 1200 triangles a path (241 points
 * drew 2400 each for no visible gain, even at twice the pixels).
 */
const PATH_SAMPLES = 121;
const PLOT_SAMPLES = 400;
/** Turn of a button press on the selected key. */
const TURN_STEP = degToRad(15);
const NOSE: readonly [number, number, number] = [1, 0, 0];
const IDENTITY: ReadonlyQuat = [0, 0, 0, 1];

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  /** The selected key's index (a link may name one past the last key). */
  const selectedIndex = () => Math.min(values.key, values.keys.length) - 1;
  const selected = (): Key => values.keys[selectedIndex()] as Key;

  let spline: QuatSpline = splineOf(values.keys);
  const first = (keys = values.keys) => keys[0]?.time ?? 0;
  const last = (keys = values.keys) => keys[keys.length - 1]?.time ?? 1;
  const timeAt = (u: number) => first() + u * (last() - first());
  /** Where the animation's slider stands at key `index` (to its 0.001). */
  const uAt = (keys: readonly Key[], index: number) => {
    const key = keys[index];
    if (!key) return values.u;
    return Math.round(((key.time - first(keys)) / (last(keys) - first(keys))) * 1000) / 1000;
  };

  const pose: quat = new Float64Array(4);
  const other: quat = new Float64Array(4);
  const nose = new Float64Array(3);
  let slerpJoints: Joint[] = [];
  let squadJoints: Joint[] = [];
  let curves: Record<SplineKind, { times: number[]; speeds: number[] }> = {
    slerp: { times: [], speeds: [] },
    squad: { times: [], speeds: [] },
  };

  // ——— The 3D view ———
  let pathsStale = true;
  let viewToWorld = viewToWorldOf(values.view, CAMERA.elevation);
  const worldToView = new Float64Array(4);
  const worldAxesInView = [0, 1, 2].map(() => new Float64Array(3)) as [
    Float64Array,
    Float64Array,
    Float64Array,
  ];
  // The arcball (its control and overlay) loads beside the page, not in its first script: it is
  // needed at the first drag, not for the first frame.
  let control: ArcballControl | null = null;
  let overlay: ArcballOverlay | null = null;
  let ball: Ball = { cx: 0, cy: 0, r: 1 };

  function uploadPaths(gl: WebGL2RenderingContext, paths: Partial<Record<SplineKind, GpuMesh>>) {
    for (const kind of KINDS) {
      paths[kind]?.dispose();
      const points = new Float64Array(3 * PATH_SAMPLES);
      for (let i = 0; i < PATH_SAMPLES; i++) {
        sampleQuatSpline(other, spline, timeAt(i / (PATH_SAMPLES - 1)), kind);
        rotateVec3(nose, other, NOSE);
        points.set(scaled(nose, RADIUS * 1.004), 3 * i);
      }
      const width = kind === values.kind ? 0.03 : 0.018;
      paths[kind] = createGpuMesh(gl, createTube(points, width, KIND_COLORS[kind].gl, 5));
    }
    pathsStale = false;
  }

  const ballMesh = (gl: WebGL2RenderingContext, color: Color, size: number) =>
    createGpuMesh(gl, createSphere(size, color, 12, 6));
  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'O avião no centro voa pelas chaves; cada chave é um aviãozinho numerado fora da esfera, onde aponta o nariz. As linhas na esfera são os caminhos do nariz: vermelho para o slerp por partes, verde para o SQUAD. Arrastar sobre a esfera gira a chave selecionada; com o foco aqui, as setas giram 5°, Q e E no plano da tela, R volta a chave à identidade.',
        en: 'The airplane in the centre flies through the keys; each key is a small numbered airplane outside the sphere, where its nose points. The lines on the sphere are the nose’s paths: red for piecewise slerp, green for SQUAD. Dragging on the sphere turns the selected key; with focus here, the arrow keys turn it by 5°, Q and E in the screen’s plane, R puts the key back to the identity.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          plane: createGpuMesh(gl, createAirplane()),
          sphere: createGpuMesh(gl, createWireSphere(RADIUS, [0.8, 0.79, 0.76], 12, 5)),
          pointer: createGpuMesh(
            gl,
            createTube(
              [NOSE_TIP, 0, 0, RADIUS / PLANE_SCALE, 0, 0],
              0.012 / PLANE_SCALE,
              [0.3, 0.3, 0.3],
              5,
            ),
          ),
          keyBall: ballMesh(gl, [0.2, 0.2, 0.22], 0.06),
          selectedBall: ballMesh(gl, HIGHLIGHT, 0.085),
          noseBall: ballMesh(gl, [0.15, 0.15, 0.15], 0.05),
          paths: {} as Partial<Record<SplineKind, GpuMesh>>,
        }),
        (gl, r, _frame: FrameInfo, viewProjection: mat4) => {
          clearStage(gl);
          measure();
          if (pathsStale || !r.paths.squad) uploadPaths(gl, r.paths);
          const { renderer, plane } = r;
          renderer.begin(viewProjection, { ambient: 0.55 });
          renderer.draw(r.sphere);
          for (const mesh of Object.values(r.paths)) renderer.draw(mesh);
          values.keys.forEach((key, i) => {
            rotateVec3(nose, key.q, NOSE);
            const ball = i === selectedIndex() ? r.selectedBall : r.keyBall;
            renderer.draw(ball, IDENTITY, scaled(nose, RADIUS));
          });
          rotateVec3(nose, pose, NOSE);
          renderer.draw(r.noseBall, IDENTITY, scaled(nose, RADIUS));
          renderer.begin(viewProjection);
          renderer.draw(plane, pose, [0, 0, 0], PLANE_SCALE);
          renderer.draw(r.pointer, pose, [0, 0, 0], PLANE_SCALE);
          for (const key of values.keys) {
            rotateVec3(nose, key.q, NOSE);
            renderer.draw(plane, key.q, scaled(nose, GHOST_AT), GHOST_SCALE);
          }
          const view = control?.view();
          if (view && stage && overlay)
            overlay.render({
              ball,
              width: stage.canvas.offsetWidth,
              height: stage.canvas.offsetHeight,
              view,
              worldAxes: worldAxesInView,
              dragLabel: '',
            });
        },
      ),
      { ...CAMERA, azimuth: values.view, target: [...CAMERA.target] },
      {
        orbit: false,
        hint: {
          pt: 'Arraste sobre a esfera para girar a chave selecionada (o avião mostra essa chave enquanto você gira); com o foco no desenho, as setas, Q e E também a giram.',
          en: 'Drag on the sphere to turn the selected key (the airplane shows that key while you turn it); with the picture focused, the arrow keys, Q and E turn it too.',
        },
      },
    ),
  );
  const canvas = stage?.canvas;
  const frameElement = canvas?.parentElement;
  frameElement?.classList.add('arcball-frame');
  if (canvas) canvas.setAttribute('role', 'application');

  /** The ball: the sphere's outline on the canvas, a little larger to hold the ghosts. */
  function measure(): void {
    if (!canvas) return;
    const halfHeight = canvas.clientHeight / 2 || 1;
    const next = {
      cx: canvas.clientLeft + canvas.clientWidth / 2,
      cy: canvas.clientTop + canvas.clientHeight / 2,
      r: ((1.15 * RADIUS) / (CAMERA.distance * Math.tan(FIELD_OF_VIEW / 2))) * halfHeight || 1,
    };
    if (next.cx === ball.cx && next.cy === ball.cy && next.r === ball.r) return;
    ball = next;
    canvas.dataset.ballCx = String(ball.cx);
    canvas.dataset.ballCy = String(ball.cy);
    canvas.dataset.ballR = String(ball.r);
  }

  if (canvas)
    demo.load(
      Promise.all([
        import('../../ui/pointer/arcball-control'),
        import('../../ui/pointer/arcball-overlay'),
      ]),
      ([{ ArcballControl }, { ArcballOverlay }]) => {
        overlay = new ArcballOverlay();
        frameElement?.append(overlay.element);
        control = new ArcballControl({
          element: canvas,
          ball: () => ball,
          viewToWorld: () => viewToWorld,
          orientation: () => selected().q as unknown as ReadonlyQuat,
          constraint: () => 'none',
          onChange: (q, phase) => turnSelected(q, phase !== 'drag'),
          onReset: () => turnSelected([0, 0, 0, 1], true),
          onView: () => stage?.requestRender(),
        });
        canvas.dataset.arcball = 'ready';
        stage?.requestRender();
        return control;
      },
      // The chunk could not load (offline before any visit): the rest of the page works without it.
      () => {
        canvas.dataset.arcball = 'unavailable';
      },
    );

  const labels = (): StageLabel[] =>
    values.keys.map((key, i) => ({
      text: String(i + 1),
      className: i === selectedIndex() ? 'key-label selected' : 'key-label',
      at: () => {
        const n = rotateVec3(new Float64Array(3), key.q, NOSE);
        return scaled(n, GHOST_AT + 0.32);
      },
    }));

  // ——— Edits of the keys ———
  /** New keys; the selection stays on key `key` (or the last). */
  const setKeys = (keys: readonly Key[], key = values.key) =>
    demo.set({ keys, key: Math.min(key, keys.length) });

  /** The selected key turned to q; the animation shows that key meanwhile. */
  const turnSelected = (q: ArrayLike<number>, settled: boolean) =>
    demo.set(
      {
        u: uAt(values.keys, selectedIndex()),
        keys: turnKey(values.keys, selectedIndex(), q),
        key: selectedIndex() + 1,
      },
      { settled },
    );

  // ——— Controls ———
  const viewSlider = angleSliderFor(demo, 'view', {
    label: { pt: 'Girar a vista (em torno de Z)', en: 'Turn the view (about Z)' },
    axis: 'z',
  });
  const player = parameterPlayerFor(demo, 'u', {
    label: {
      pt: 'Animação (0 = primeira chave, 1 = última)',
      en: 'Animation (0 = first key, 1 = last key)',
    },
    durationMs: () => 1000 * (last() - first()),
  });
  const kindChoice = choiceFor(
    demo,
    'kind',
    { pt: 'O avião segue', en: 'The airplane follows' },
    KINDS.map((kind) => ({ value: kind, label: KIND_NAMES[kind] })),
  );

  interface KeyRow {
    readonly element: HTMLElement;
    readonly pick: HTMLButtonElement;
    readonly time: HTMLInputElement;
    readonly timeLabel: HTMLElement;
    readonly earlier: HTMLButtonElement;
    readonly later: HTMLButtonElement;
    readonly remove: HTMLButtonElement;
    readonly error: HTMLElement;
    message: Bilingual | null;
  }
  const rows: KeyRow[] = Array.from({ length: MAX_KEYS }, (_, index) => {
    const id = uid('key-time');
    const button = (text: string, action: () => void) => {
      const b = h('button', { type: 'button', className: 'key-button' }, text);
      b.addEventListener('click', action);
      return b;
    };
    const row: KeyRow = {
      element: h('li', { className: 'key-row' }),
      pick: button('', () => demo.set({ key: index + 1, u: uAt(values.keys, index) })),
      time: h('input', {
        type: 'text',
        id,
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        className: 'key-time',
        'aria-describedby': `${id}-error`,
      }),
      timeLabel: h('label', { for: id, className: 'key-time-label' }),
      earlier: button('▲', () => reorder(index, -1)),
      later: button('▼', () => reorder(index, 1)),
      remove: button('✕', () => {
        const keys = removeKey(values.keys, index);
        setKeys(
          keys,
          keys !== values.keys && index < selectedIndex() ? values.key - 1 : values.key,
        );
      }),
      error: h('span', { className: 'field-error', id: `${id}-error`, role: 'status' }),
      message: null,
    };
    row.time.addEventListener('change', () => retime(index));
    row.element.append(
      row.pick,
      row.timeLabel,
      row.time,
      row.earlier,
      row.later,
      row.remove,
      row.error,
    );
    return row;
  });

  function reorder(index: number, by: -1 | 1): void {
    // The selection follows the key it was on.
    const key = selectedIndex() + 1;
    const moved = key === index + 1 ? key + by : key === index + 1 + by ? index + 1 : key;
    setKeys(moveKey(values.keys, index, by), moved);
    rows[index + by]?.[by === -1 ? 'earlier' : 'later'].focus();
  }

  function retime(index: number): void {
    const row = rows[index] as KeyRow;
    const typed = parseTypedNumber(row.time.value);
    const { min, max } = timeRange(values.keys, index);
    const next = Number.isFinite(typed) ? retimeKey(values.keys, index, typed) : null;
    if (!next) {
      row.message = Number.isFinite(typed)
        ? {
            pt: `Entre ${formatNumber(min, 2, 'pt')} e ${formatNumber(max, 2, 'pt')} s (os tempos crescem, com 0,1 s entre vizinhas).`,
            en: `Between ${formatNumber(min, 2, 'en')} and ${formatNumber(max, 2, 'en')} s (times increase, 0.1 s apart).`,
          }
        : numberRefusal(typed, {
            pt: 'Digite um tempo em segundos, como 1,5.',
            en: 'Type a time in seconds, such as 1.5.',
          });
      row.time.setAttribute('aria-invalid', 'true');
      renderRows();
      return;
    }
    row.message = null;
    row.time.removeAttribute('aria-invalid');
    setKeys(next);
  }

  const keyList = h('ol', { className: 'key-list' }, ...rows.map((r) => r.element));
  const addButton = actionButton(
    { pt: '+ Chave depois da selecionada', en: '+ Key after the selected one' },
    () => {
      const keys = addKey(values.keys, selectedIndex(), values.kind);
      if (keys === values.keys) return;
      const key = Math.min(selectedIndex() + 2, keys.length);
      demo.set({ keys, key, u: uAt(keys, key - 1) });
    },
  );
  const resetButton = actionButton({ pt: 'Chaves do exemplo', en: 'Example keys' }, () =>
    setKeys(DEFAULT_KEYS),
  );
  const evenButton = actionButton(
    { pt: 'Tempos igualmente espaçados', en: 'Evenly spaced times' },
    () => {
      const n = values.keys.length;
      const total = last() - first();
      const start = first();
      const keys = values.keys.map((key, i) => ({
        time: Math.round((start + (total * i) / (n - 1)) * 100) / 100,
        q: key.q,
      }));
      setKeys(keys);
    },
  );
  const addNote = h('p', { className: 'readout-caption' });
  const turnButtons = (
    [
      ['←', 1, -1, { pt: 'Girar a chave para a esquerda', en: 'Turn the key left' }],
      ['→', 1, 1, { pt: 'Girar a chave para a direita', en: 'Turn the key right' }],
      ['↑', 0, -1, { pt: 'Girar a chave para cima', en: 'Turn the key up' }],
      ['↓', 0, 1, { pt: 'Girar a chave para baixo', en: 'Turn the key down' }],
      [
        '⟲',
        2,
        1,
        {
          pt: 'Girar a chave no plano da tela, anti-horário',
          en: 'Turn the key counter-clockwise in the screen’s plane',
        },
      ],
      [
        '⟳',
        2,
        -1,
        {
          pt: 'Girar a chave no plano da tela, horário',
          en: 'Turn the key clockwise in the screen’s plane',
        },
      ],
    ] as const
  ).map(([text, axis, sign, label]) => {
    const b = h('button', { type: 'button', className: 'key-button' }, text);
    b.addEventListener('click', () => control?.turn(axis, sign * TURN_STEP));
    return { button: b, label };
  });

  function renderRows(): void {
    const n = values.keys.length;
    rows.forEach((row, i) => {
      const key = values.keys[i];
      row.element.hidden = !key;
      if (!key) return;
      const number = i + 1;
      row.pick.textContent = t({ pt: `Chave ${number}`, en: `Key ${number}` });
      row.pick.setAttribute('aria-pressed', String(selectedIndex() === i));
      row.timeLabel.textContent = t({ pt: 't (s)', en: 't (s)' });
      row.time.setAttribute(
        'aria-label',
        t({
          pt: `Tempo da chave ${number}, em segundos`,
          en: `Time of key ${number}, in seconds`,
        }),
      );
      if (document.activeElement !== row.time || !row.message)
        row.time.value = formatNumber(key.time, 2);
      row.earlier.disabled = i === 0;
      row.later.disabled = i === n - 1;
      row.remove.disabled = n <= MIN_KEYS;
      row.earlier.setAttribute(
        'aria-label',
        t({
          pt: `Trocar a chave ${number} com a anterior`,
          en: `Swap key ${number} with the one before`,
        }),
      );
      row.later.setAttribute(
        'aria-label',
        t({
          pt: `Trocar a chave ${number} com a seguinte`,
          en: `Swap key ${number} with the one after`,
        }),
      );
      row.remove.setAttribute(
        'aria-label',
        t({ pt: `Remover a chave ${number}`, en: `Remove key ${number}` }),
      );
      row.error.textContent = row.message ? t(row.message) : '';
    });
    addButton.disabled = n >= MAX_KEYS;
    addNote.textContent = t({
      pt: `De ${MIN_KEYS} a ${MAX_KEYS} chaves. As setas ▲▼ trocam as orientações de lugar; os tempos ficam.`,
      en: `${MIN_KEYS} to ${MAX_KEYS} keys. The ▲▼ arrows swap the orientations; the times stay.`,
    });
    for (const { button, label } of turnButtons) button.setAttribute('aria-label', t(label));
  }

  context.controls.append(
    viewSlider.element,
    fieldset({ pt: 'Animação', en: 'Animation' }, player.element, kindChoice.element),
    h(
      'fieldset',
      { className: 'key-editor' },
      legend({ pt: 'Chaves', en: 'Keys' }),
      keyList,
      h('div', { className: 'button-row' }, addButton, resetButton, evenButton),
      addNote,
    ),
    fieldset(
      { pt: 'Girar a chave selecionada (15°)', en: 'Turn the selected key (15°)' },
      h('div', { className: 'button-row' }, ...turnButtons.map((b) => b.button)),
    ),
  );

  // ——— Readouts ———
  const nowLine = h('p', { className: 'readout-line' });
  const nowCells = KINDS.map((kind) => {
    const name = h('th', { scope: 'row' });
    name.style.color = KIND_COLORS[kind].css;
    const q = h('td', {});
    const speed = h('td', {});
    return { kind, row: h('tr', {}, name, q, speed), name, q, speed };
  });
  const nowHead = [h('th', { scope: 'col' }), h('th', { scope: 'col' }), h('th', { scope: 'col' })];
  const nowTable = h(
    'table',
    { className: 'race-table spline-now' },
    h('thead', {}, h('tr', {}, ...nowHead)),
    h('tbody', {}, ...nowCells.map((c) => c.row)),
  );
  const jointHead = [
    h('th', { scope: 'col' }),
    h('th', { scope: 'col' }),
    h('th', { scope: 'col' }),
  ];
  const jointBody = h('tbody', {});
  const jointTable = h(
    'table',
    { className: 'race-table joint-table' },
    h('thead', {}, h('tr', {}, ...jointHead)),
    jointBody,
  );
  const jointNote = h('p', { className: 'readout-caption' });

  const speedText = (radiansPerSecond: number) => `${formatAngle(radiansPerSecond)}/s`;
  const jumps = (j: Joint) =>
    Math.abs(j.after - j.before) > 0.01 * Math.max(j.before, j.after, 1e-9);

  context.readouts.append(
    heading({ pt: 'No tempo t', en: 'At time t' }),
    nowLine,
    nowTable,
    heading({ pt: 'Nas chaves internas', en: 'At the inner keys' }),
    jointTable,
    jointNote,
    paragraph(
      {
        pt: 'Cada segmento de slerp gira a velocidade constante, o ângulo entre suas chaves dividido pelo tempo entre elas; na chave o ritmo muda de uma vez. O SQUAD escolhe pontos de controle que dão a cada chave uma só velocidade angular, a mesma dos dois lados.',
        en: 'Each slerp segment turns at a constant speed, the angle between its keys over the time between them; at the key the pace changes at once. SQUAD picks control points that give each key one angular velocity, the same on both sides.',
      },
      'readout-caption',
    ),
  );

  // ——— The plot, in the wide row ———
  const plotHost = h('div', { className: 'spline-plot' });
  context.wide.append(plotHost);
  const toUnits = (list: readonly number[]) =>
    getUnits() === 'rad' ? list : list.map((r) => (r * 180) / Math.PI);
  const plot = plotFor(
    demo,
    plotHost,
    () => {
      const unit = getUnits() === 'rad' ? 'rad' : '°';
      return {
        title: {
          pt: 'Velocidade angular |ω(t)| ao longo da animação; as linhas tracejadas são as chaves',
          en: 'Angular speed |ω(t)| along the animation; the dashed lines are the keys',
        },
        x: { pt: 'tempo (s)', en: 'time (s)' },
        y: { pt: `|ω| (${unit}/s)`, en: `|ω| (${unit}/s)` },
        series: KINDS.map((kind) => ({ label: KIND_NAMES[kind], color: KIND_COLORS[kind].css })),
        marks: values.keys.map((k) => k.time),
        height: 220,
      };
    },
    () => ({
      x: curves.slerp.times,
      ys: [toUnits(curves.slerp.speeds), toUnits(curves.squad.speeds)],
    }),
  );

  let rowsShown = '';
  return {
    render({ cause, settled, changed }) {
      const keysChanged = changed.has('keys');
      if (keysChanged) {
        spline = splineOf(values.keys);
        curves = {
          slerp: speedCurve(spline, 'slerp', PLOT_SAMPLES),
          squad: speedCurve(spline, 'squad', PLOT_SAMPLES),
        };
        slerpJoints = joints(spline, 'slerp');
        squadJoints = joints(spline, 'squad');
      }
      if (keysChanged || changed.has('kind')) pathsStale = true;
      if (keysChanged || changed.has('key')) stage?.setLabels(labels());
      // The rows follow the times and the selection (not a turn: a time being typed stays).
      const rowsNow = `${selectedIndex()}:${values.keys.map((key) => key.time).join()}`;
      if (rowsNow !== rowsShown || cause === 'preferences') {
        rowsShown = rowsNow;
        renderRows();
      }
      if (keysChanged || cause === 'preferences') plot.show();
      if (changed.has('view')) {
        viewToWorld = viewToWorldOf(values.view, CAMERA.elevation);
        conjugate(worldToView, viewToWorld);
        worldAxesInView.forEach((axis, i) =>
          rotateVec3(axis, worldToView, [i === 0 ? 1 : 0, i === 1 ? 1 : 0, i === 2 ? 1 : 0]),
        );
        if (stage) stage.camera.azimuth = values.view;
      }
      const time = timeAt(values.u);
      sampleQuatSpline(pose, spline, time, values.kind);
      let segment = 0;
      while (segment < values.keys.length - 2 && time >= (values.keys[segment + 1] as Key).time)
        segment++;
      nowLine.textContent = t(
        {
          pt: 't = {time} s, entre as chaves {a} e {b}; o avião segue o {kind}.',
          en: 't = {time} s, between keys {a} and {b}; the airplane follows {kind}.',
        },
        {
          time: formatNumber(time, 2),
          a: segment + 1,
          b: segment + 2,
          kind: t(KIND_NAMES[values.kind]),
        },
      );
      const heads: Bilingual[] = [
        { pt: 'Método', en: 'Method' },
        { pt: 'q(t) = ⟨q0; (q1; q2; q3)⟩', en: 'q(t) = ⟨q0, (q1, q2, q3)⟩' },
        { pt: '|ω(t)|', en: '|ω(t)|' },
      ];
      nowHead.forEach((cell, i) => (cell.textContent = t(heads[i] as Bilingual)));
      for (const cell of nowCells) {
        sampleQuatSpline(other, spline, time, cell.kind);
        cell.name.textContent = `${cell.kind === values.kind ? '▶ ' : ''}${t(KIND_NAMES[cell.kind])}`;
        cell.q.textContent = formatQuaternionPair(other, 3);
        cell.speed.textContent = speedText(angularSpeed(spline, cell.kind, time));
      }
      const jointHeads: Bilingual[] = [
        { pt: 'Chave (t)', en: 'Key (t)' },
        { pt: 'slerp: |ω| antes → depois', en: 'slerp: |ω| before → after' },
        { pt: 'SQUAD: |ω| antes → depois', en: 'SQUAD: |ω| before → after' },
      ];
      jointHead.forEach((cell, i) => (cell.textContent = t(jointHeads[i] as Bilingual)));
      const jointRows = slerpJoints.map((s, i) => {
        const q = squadJoints[i] as Joint;
        const cell = (j: Joint) =>
          h(
            'td',
            { className: jumps(j) ? 'bad' : '' },
            `${speedText(j.before)} → ${speedText(j.after)}`,
          );
        const row = h(
          'tr',
          {},
          h('th', { scope: 'row' }, `${s.index + 1} (${formatNumber(s.time, 2)} s)`),
          cell(s),
          cell(q),
        );
        row.dataset.key = String(s.index + 1);
        row.dataset.time = String(s.time);
        row.dataset.slerpBefore = s.before.toFixed(6);
        row.dataset.slerpAfter = s.after.toFixed(6);
        row.dataset.squadBefore = q.before.toFixed(6);
        row.dataset.squadAfter = q.after.toFixed(6);
        return row;
      });
      jointBody.replaceChildren(...jointRows);
      const slerpJumps = slerpJoints.filter(jumps).length;
      const squadJumps = squadJoints.filter(jumps).length;
      jointNote.textContent = t(
        {
          pt: 'Em vermelho, um salto de mais de 1%. Slerp por partes: {s} de {n} chaves internas saltam. SQUAD: {q}.',
          en: 'In red, a jump of more than 1%. Piecewise slerp: {s} of {n} inner keys jump. SQUAD: {q}.',
        },
        { s: slerpJumps, n: slerpJoints.length, q: squadJumps },
      );
      if (settled && cause === 'state') context.announce(nowLine.textContent);
    },
  };
});
