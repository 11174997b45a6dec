/**
 * The arcball demo, shared by the slide "Quatérnios como rotações?" and the playground page: a
 * model inside Shoemake's ball; dragging on the ball turns it by q = p1 p0*, freely or about one
 * axis of the camera's, the object's or the world's frame; the orientation read as a quaternion,
 * as axis–angle and as Euler angles in any of the 24 conventions (whose sliders are there to try,
 * and to feel why they are a poor way to turn things). The model is the lettered cube, the
 * airplane, or the student's own OBJ file (read by obj-file.ts, loaded when a file comes).
 */
import { degToRad } from '../../math/angle';
import type { mat4, ReadonlyQuat } from 'gl-matrix';
import { createGpuMesh } from '../../gl/buffers';
import type { FrameInfo } from '../../gl/frame';
import {
  createAirplane,
  createAxes,
  createAxisLines,
  createCube,
  OBJ_MAX_TRIANGLES,
  type Mesh,
} from '../../gl/geometry';
import { FIELD_OF_VIEW, MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { axisAngleFromQuat, conjugate, rotateVec3 } from '../../math/quat';
import {
  EULER_SEQUENCES,
  eulerFromQuat,
  gimbalLockDistance,
  isProperEuler,
  quatFromEuler,
} from '../../math/euler';
import { viewToWorldOf } from '../../math/arcball';
import {
  ArcballControl,
  FINE_KEY_STEP,
  KEY_STEP,
  type Ball,
} from '../../ui/pointer/arcball-control';
import { ArcballOverlay, axisName } from '../../ui/pointer/arcball-overlay';
import { h } from '../../ui/shell/dom';
import { formatAngle, formatCount, formatNumber } from '../../ui/format/format';
import { heading, legend, paragraph } from '../../ui/shell/localized';
import { getLanguage, type Language } from '../../ui/shell/preferences';
import { clearStage, createStage } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { choice, defineState, quaternion, type QuatTuple } from '../../ui/demo/url-state';
import type { DemoScope, DemoView } from '../../ui/demo/runtime';
import { AngleSlider } from '../../ui/widgets/angle-slider';
import { conventionChoice } from '../../ui/widgets/controls';
import { RadioButtons } from '../../ui/widgets/radio-buttons';
import { QuaternionReadout } from '../../ui/widgets/readouts';

const MODELS = ['cube', 'airplane', 'obj'] as const;
type Model = (typeof MODELS)[number];
const FRAMES = ['none', 'camera', 'body', 'world'] as const;
type Frame = (typeof FRAMES)[number];

export const STATE = defineState({
  // 9 decimals: a copied link gives back the orientation to about 1e-9.
  q: quaternion({ default: [0, 0, 0, 1], decimals: 9 }),
  model: choice(MODELS, 'cube'),
  axes: choice(FRAMES, 'none'),
  seq: choice(EULER_SEQUENCES, 'ZYX'),
});

/** The camera: fixed, looking down a little at the model, so the world's axes sit at a slant. */
const CAMERA = {
  azimuth: degToRad(40),
  elevation: degToRad(20),
  distance: 8,
  target: [0, 0, 0] as const,
};
/** The ball's radius, as a fraction of half the view's smaller side. */
const BALL_FRACTION = 0.88;
/** The model's bounding sphere, as a fraction of the ball (a little room to see the ball around it). */
const MODEL_FRACTION = 0.8;

const FRAME_TEXT: Record<Frame, Bilingual> = {
  none: { pt: 'Livre', en: 'Free' },
  camera: { pt: 'Eixos da câmera (Shift)', en: 'Camera axes (Shift)' },
  body: { pt: 'Eixos do objeto (Ctrl)', en: 'Object axes (Ctrl)' },
  world: { pt: 'Eixos do mundo (Alt)', en: 'World axes (Alt)' },
};

const FRAME_NAME: Record<Exclude<Frame, 'none'>, Bilingual> = {
  camera: { pt: 'da câmera', en: 'camera' },
  body: { pt: 'do objeto', en: 'object' },
  world: { pt: 'do mundo', en: 'world' },
};

/** The turn buttons: 5° about a screen axis (1° with Shift), as the arrow keys and Q, E. */
const TURNS: readonly { text: string; label: Bilingual; axis: 0 | 1 | 2; sign: 1 | -1 }[] = [
  {
    text: '←',
    label: { pt: 'Girar 5° para a esquerda', en: 'Turn 5° to the left' },
    axis: 1,
    sign: -1,
  },
  {
    text: '→',
    label: { pt: 'Girar 5° para a direita', en: 'Turn 5° to the right' },
    axis: 1,
    sign: 1,
  },
  { text: '↑', label: { pt: 'Girar 5° para cima', en: 'Turn 5° upward' }, axis: 0, sign: -1 },
  { text: '↓', label: { pt: 'Girar 5° para baixo', en: 'Turn 5° downward' }, axis: 0, sign: 1 },
  {
    text: '⟲',
    label: { pt: 'Girar 5° no sentido anti-horário (Q)', en: 'Turn 5° counterclockwise (Q)' },
    axis: 2,
    sign: 1,
  },
  {
    text: '⟳',
    label: { pt: 'Girar 5° no sentido horário (E)', en: 'Turn 5° clockwise (E)' },
    axis: 2,
    sign: -1,
  },
];

/** How far the mesh reaches from its origin (the point it turns about). */
function reach(mesh: Mesh): number {
  let most = 0;
  for (let i = 0; i < mesh.positions.length; i += 3)
    most = Math.max(
      most,
      Math.hypot(
        mesh.positions[i] as number,
        mesh.positions[i + 1] as number,
        mesh.positions[i + 2] as number,
      ),
    );
  return most || 1;
}

export interface ArcballDemoOptions {
  /** The playground shows the demo at full size and links back to the slide instead. */
  readonly page: 'slide' | 'playground';
}

/** Builds the demo (the slide's or the playground's) on the runtime: see `mountDemo`. */
export function setupArcball(
  demo: DemoScope<typeof STATE.schema>,
  options: ArcballDemoOptions,
): DemoView {
  const { context, values } = demo;
  context.stage.closest('.demo')?.classList.add('arcball-demo');
  const viewToWorld = viewToWorldOf(CAMERA.azimuth, CAMERA.elevation);
  const worldToView = conjugate(new Float64Array(4), viewToWorld);
  const worldAxesInView = [0, 1, 2].map((i) =>
    rotateVec3(new Float64Array(3), worldToView, [
      i === 0 ? 1 : 0,
      i === 1 ? 1 : 0,
      i === 2 ? 1 : 0,
    ]),
  ) as [Float64Array, Float64Array, Float64Array];

  // ——— The student's OBJ model ———
  let objMesh: Mesh | null = null;
  /** Counts the files read: the one on the GPU is sent again when it is behind. */
  let objVersion = 0;
  /** The link asked for the student's file, which a link cannot carry: say so, show the cube. */
  const objLost = values.model === 'obj';
  if (objLost) demo.set({ model: 'cube' });

  // ——— The 3D view ———
  const cube = createCube(1);
  const airplane = createAirplane();
  const fit = (gl: WebGL2RenderingContext, mesh: Mesh) => ({
    gpu: createGpuMesh(gl, mesh),
    reach: reach(mesh),
  });

  const overlay = new ArcballOverlay();
  let ball: Ball = { cx: 0, cy: 0, r: 1 };
  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'Um modelo dentro de uma esfera de rotação (arcball). Arraste sobre a esfera para girá-lo; com o foco aqui, as setas giram 5° (1° com Shift), Q e E giram no plano da tela e R recomeça.',
        en: 'A model inside a rotation sphere (arcball). Drag on the sphere to turn it; with focus here, the arrow keys turn it by 5° (1° with Shift), Q and E turn it in the screen’s plane and R resets.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          models: { cube: fit(gl, cube), airplane: fit(gl, airplane) } as Partial<
            Record<Model, ReturnType<typeof fit>>
          >,
          /** The student's file on the GPU (after a context loss, none: it is sent again). */
          objVersion: 0,
          bodyAxes: createGpuMesh(gl, createAxes(1)),
          worldAxes: createGpuMesh(gl, createAxisLines(1)),
        }),
        (gl, gpu, _frame: FrameInfo, viewProjection: mat4) => {
          clearStage(gl);
          measure();
          if (objMesh && gpu.objVersion !== objVersion) {
            gpu.models.obj?.gpu.dispose();
            gpu.models.obj = fit(gl, objMesh);
            gpu.objVersion = objVersion;
          }
          const { renderer, bodyAxes, worldAxes } = gpu;
          const model = gpu.models[values.model] ?? gpu.models.cube;
          if (!model || !stage) return;
          // The model's bounding sphere fills MODEL_FRACTION of the ball, whatever the view's shape.
          const halfHeight = stage.canvas.clientHeight / 2 || 1;
          const radius =
            MODEL_FRACTION * (ball.r / halfHeight) * CAMERA.distance * Math.tan(FIELD_OF_VIEW / 2);
          const view = control?.view();
          // A little more ambient light than the lesson's default: the model turns every way, and
          // the faces turned from the light must stay readable.
          renderer.begin(viewProjection, { ambient: 0.52 });
          // A student's file may wind its faces either way: draw both sides.
          if (values.model === 'obj') gl.disable(gl.CULL_FACE);
          renderer.draw(model.gpu, values.q, CAMERA.target, radius / model.reach);
          gl.enable(gl.CULL_FACE);
          if (view?.frame === 'body')
            renderer.draw(bodyAxes, values.q, CAMERA.target, 1.3 * radius);
          if (view?.frame === 'world') {
            renderer.begin(viewProjection, { ambient: 0.6 });
            renderer.draw(worldAxes, [0, 0, 0, 1], CAMERA.target, 1.25 * radius);
          }
          if (view)
            overlay.render({
              ball,
              width: stage.canvas.offsetWidth,
              height: stage.canvas.offsetHeight,
              view,
              worldAxes: worldAxesInView,
              dragLabel: view.from && view.to ? dragText(view.from, view.to) : '',
            });
        },
      ),
      { ...CAMERA, target: [...CAMERA.target] },
      {
        orbit: false,
        // Modifier keys only where there is a mouse (and so, most likely, a keyboard).
        hint:
          typeof matchMedia === 'function' && !matchMedia('(any-pointer: fine)').matches
            ? {
                pt: 'Arraste sobre a esfera para girar o modelo. Os botões “Restringir a um eixo” limitam o giro a um eixo da câmera, do objeto ou do mundo.',
                en: 'Drag on the sphere to turn the model. The “Constrain to an axis” buttons limit the turn to one axis of the camera, the object or the world.',
              }
            : {
                pt: 'Arraste sobre a esfera para girar o modelo. Segure Shift, Ctrl ou Alt para girar só em torno de um eixo da câmera, do objeto ou do mundo.',
                en: 'Drag on the sphere to turn the model. Hold Shift, Ctrl or Alt to turn only about one axis of the camera, the object or the world.',
              },
      },
    ),
  );
  const canvas = stage?.canvas;
  const frameElement = canvas?.parentElement;
  frameElement?.append(overlay.element);
  frameElement?.classList.add('arcball-frame');
  if (canvas) {
    // A widget that takes keys: "application" tells screen readers to pass them through.
    canvas.setAttribute('role', 'application');
    canvas.dataset.camera = Array.from(viewToWorld).join(',');
  }

  /** The ball on the canvas, in CSS pixels from its border-box corner; published for tests. */
  function measure(): void {
    if (!canvas) return;
    const width = canvas.clientWidth,
      height = canvas.clientHeight;
    const next = {
      cx: canvas.clientLeft + width / 2,
      cy: canvas.clientTop + height / 2,
      r: (BALL_FRACTION * Math.min(width, height)) / 2 || 1,
    };
    if (next.cx === ball.cx && next.cy === ball.cy && next.r === ball.r) return;
    ball = next;
    canvas.dataset.ballCx = String(ball.cx);
    canvas.dataset.ballCy = String(ball.cy);
    canvas.dataset.ballR = String(ball.r);
  }
  measure();

  /** "arc 30.0° → turn 60.0°": a drag of arc θ turns the model by 2θ. */
  function dragText(from: ArrayLike<number>, to: ArrayLike<number>): string {
    const cos =
      (from[0] as number) * (to[0] as number) +
      (from[1] as number) * (to[1] as number) +
      (from[2] as number) * (to[2] as number);
    const arc = Math.acos(Math.min(1, Math.max(-1, cos)));
    return t(
      { pt: 'arco {arc} → giro {turn}', en: 'arc {arc} → turn {turn}' },
      { arc: formatAngle(arc), turn: formatAngle(2 * arc) },
    );
  }

  // ——— Orientation: every change goes through here ———
  /** Where the orientation goes (rounded as the URL keeps it, so a copied link shows the same). */
  function setOrientation(q: ReadonlyQuat, settled: boolean): void {
    demo.set({ q: Array.from(q) as unknown as QuatTuple }, { settled });
    // Published at once (tests read it after each key); the readouts follow at the next frame.
    if (canvas) canvas.dataset.quaternion = Array.from(values.q).join(',');
  }

  const control = canvas
    ? demo.own(
        new ArcballControl({
          element: canvas,
          ball: () => ball,
          viewToWorld: () => viewToWorld,
          orientation: () => values.q,
          constraint: () => values.axes,
          onChange: (q, phase) => {
            setOrientation(q, phase !== 'drag');
            if (phase !== 'drag') publishConstraint();
          },
          onReset: reset,
          onView: () => {
            publishConstraint();
            renderFrameLine();
            // A hover or a held key: the overlay is redrawn, the state is the same.
            stage?.requestRender();
          },
        }),
      )
    : null;
  /** The constraint in effect, a held Shift, Ctrl or Alt included (it outranks the buttons). */
  function renderFrameLine(): void {
    const frame = control?.view().frame ?? values.axes;
    const held =
      frame === values.axes ? '' : t({ pt: ' (pela tecla segurada)', en: ' (by the key held)' });
    frameLine.textContent =
      frame === 'none'
        ? t({
            pt: 'Arrasto livre: o eixo é perpendicular ao arco arrastado.',
            en: 'Free drag: the axis is perpendicular to the arc dragged.',
          })
        : t(
            {
              pt: 'Arrasto restrito aos eixos {frame}{held}: {axes}; vale o mais próximo do ponto onde o arrasto começa.',
              en: 'Drag constrained to the {frame} axes{held}: {axes}; the one nearest where the drag starts is used.',
            },
            {
              frame: t(FRAME_NAME[frame]),
              held,
              axes: ([0, 1, 2] as const).map((i) => axisName(frame, i)).join(', '),
            },
          );
  }

  /** The frame and axis of the drag under way, or of the last one: `world:z`, or '' when free. */
  let lastConstraint = '';
  function publishConstraint(): void {
    const drag = control?.dragConstraint;
    if (drag) lastConstraint = drag.axis === null ? '' : `${drag.frame}:${'xyz'[drag.axis]}`;
    if (canvas) canvas.dataset.constraint = lastConstraint;
  }

  function reset(): void {
    setOrientation([0, 0, 0, 1], true);
  }

  // ——— Under the view: the model, and the student's own file ———
  const models = demo.control(
    'model',
    (value, input) =>
      new RadioButtons<Model>(
        { pt: 'Modelo', en: 'Model' },
        [
          {
            label: { pt: 'dentro da esfera', en: 'inside the sphere' },
            options: [
              { value: 'cube', label: { pt: 'Cubo', en: 'Cube' } },
              { value: 'airplane', label: { pt: 'Avião', en: 'Airplane' } },
              { value: 'obj', label: { pt: 'Seu arquivo OBJ', en: 'Your OBJ file' } },
            ],
          },
        ],
        value,
        input,
      ),
  );
  models.element.classList.add('model-choice');
  const objRadio = models.element.querySelector<HTMLInputElement>('input[value="obj"]');
  if (objRadio) objRadio.disabled = true;
  const fileInput = h('input', {
    type: 'file',
    accept: '.obj,model/obj,text/plain',
    className: 'visually-hidden file-input',
  });
  const fileText = h('span', {});
  const fileButton = h('label', { className: 'file-button' }, fileInput, fileText);
  const status = h('p', { className: 'obj-status', 'aria-live': 'polite' });
  let statusText: Bilingual | null = objLost
    ? {
        pt: 'Este link mostrava um arquivo OBJ, e arquivos não viajam em links: abra-o de novo (por enquanto, o cubo).',
        en: 'This link showed an OBJ file, and files do not travel in links: open it again (the cube, meanwhile).',
      }
    : null;
  let statusBad = objLost;
  const renderStatus = () => {
    fileText.textContent = t({ pt: 'Abrir arquivo OBJ…', en: 'Open an OBJ file…' });
    status.textContent = statusText
      ? t(statusText)
      : t({
          pt: `Ou solte um arquivo .obj sobre a figura (até 10 MB e ${OBJ_MAX_TRIANGLES / 1000} mil triângulos).`,
          en: `Or drop an .obj file on the picture (up to 10 MB and ${formatCount(OBJ_MAX_TRIANGLES, 'en')} triangles).`,
        });
    status.classList.toggle('bad', statusBad);
  };
  const say = (text: Bilingual, bad: boolean) => {
    statusText = text;
    statusBad = bad;
    renderStatus();
  };

  let loading = 0;
  async function load(file: File): Promise<void> {
    const ticket = ++loading;
    const { readObjFile } = await import('./obj-file');
    const mesh = await readObjFile(file, (text, bad) => {
      if (ticket === loading) say(text, bad);
    });
    if (!mesh || ticket !== loading) return;
    objMesh = mesh;
    objVersion++;
    if (objRadio) objRadio.disabled = false;
    demo.set({ model: 'obj' });
  }
  const onFile = () => {
    const file = fileInput.files?.[0];
    if (file) void load(file);
    fileInput.value = '';
  };
  demo.listen(fileInput, 'change', onFile);

  // Dropping a file on the view (or anywhere near it) loads it; elsewhere it must not open the
  // file in the tab, which would leave the lesson.
  const hasFiles = (event: DragEvent) => event.dataTransfer?.types.includes('Files') ?? false;
  const onDragOver = (event: DragEvent) => {
    if (!hasFiles(event)) return;
    event.preventDefault();
    if (event.dataTransfer) event.dataTransfer.dropEffect = 'copy';
    frameElement?.classList.add('dropping');
  };
  const onDragLeave = (event: DragEvent) => {
    if (event.relatedTarget instanceof Node && context.stage.contains(event.relatedTarget)) return;
    frameElement?.classList.remove('dropping');
  };
  const onDrop = (event: DragEvent) => {
    if (!hasFiles(event)) return;
    event.preventDefault();
    frameElement?.classList.remove('dropping');
    const file = event.dataTransfer?.files[0];
    if (file) void load(file);
  };
  const onWindowDrag = (event: DragEvent) => {
    if (hasFiles(event)) event.preventDefault();
  };
  demo.listen(context.stage, 'dragover', onDragOver);
  demo.listen(context.stage, 'dragleave', onDragLeave);
  demo.listen(context.stage, 'drop', onDrop);
  demo.listen(window, 'dragover', onWindowDrag);
  demo.listen(window, 'drop', onWindowDrag);
  context.stage.append(h('div', { className: 'model-row' }, models.element, fileButton), status);

  // ——— Controls: the constraint, turns by buttons, Euler angles ———
  const frames = demo.control(
    'axes',
    (value, input) =>
      new RadioButtons<Frame>(
        { pt: 'Restringir a um eixo', en: 'Constrain to an axis' },
        [
          {
            label: {
              pt: 'o eixo mais próximo do início do arrasto',
              en: 'the axis nearest where the drag starts',
            },
            options: FRAMES.map((frame) => ({ value: frame, label: FRAME_TEXT[frame] })),
          },
        ],
        value,
        input,
      ),
  );

  const turnButton = ({ text, axis, sign }: (typeof TURNS)[number]): HTMLButtonElement => {
    const button = h('button', { type: 'button', className: 'turn-button' }, text);
    demo.listen<MouseEvent>(button, 'click', (event) =>
      control?.turn(axis, sign * (event.shiftKey ? FINE_KEY_STEP : KEY_STEP)),
    );
    return button;
  };
  const turnButtons = TURNS.map(turnButton);
  const turns = h('div', { className: 'turn-pad' }, ...turnButtons);
  const resetButton = h('button', { type: 'button', className: 'reset-button' });
  demo.listen(resetButton, 'click', reset);

  const sequence = demo.control('seq', conventionChoice);
  const angles = new Float64Array(3);
  const next = new Float64Array(4);
  let sliders: AngleSlider[] = [];
  demo.own(() => sliders.forEach((slider) => slider.dispose()));
  const sliderBox = h('div', { className: 'euler-sliders' });
  /** The three sliders of the convention: outer angles over a full turn, the middle one half. */
  function buildSliders(): void {
    for (const slider of sliders) slider.dispose();
    const seq = values.seq;
    const letters = seq.split('');
    const proper = isProperEuler(seq);
    eulerFromQuat(angles, values.q, seq);
    sliders = [0, 1, 2].map(
      (i) =>
        new AngleSlider({
          label: {
            pt: `${'αβγ'[i] as string}: ${i + 1}º giro, em torno de ${letters[i] as string}`,
            en: `${'αβγ'[i] as string}: turn ${i + 1}, about ${letters[i] as string}`,
          },
          axis: (letters[i] as string).toLowerCase() as 'x' | 'y' | 'z',
          minRadians: i === 1 ? (proper ? 0 : -Math.PI / 2) : -Math.PI,
          maxRadians: i === 1 ? (proper ? Math.PI : Math.PI / 2) : Math.PI,
          valueRadians: angles[i] as number,
          onInput: (radians) => {
            sliders.forEach((slider, k) => (angles[k] = k === i ? radians : slider.radians));
            setOrientation(quatFromEuler(next, angles, values.seq), true);
          },
        }),
    );
    sliderBox.replaceChildren(...sliders.map((s) => s.element));
  }
  const lockNote = h('p', { className: 'lock-note', role: 'status' });

  const playgroundLink = h('a', { className: 'page-link' });
  const renderLink = () => {
    const query = location.search;
    if (options.page === 'slide') {
      playgroundLink.href = `../../playground/${query}`;
      playgroundLink.textContent = t({
        pt: 'Abrir no playground, em tamanho grande ↗',
        en: 'Open in the playground, at full size ↗',
      });
    } else {
      playgroundLink.href = `../slides/arcball/${query}`;
      playgroundLink.textContent = t({
        pt: '← Voltar ao slide “Quatérnios como rotações?”',
        en: '← Back to the slide “Quaternions as rotations?”',
      });
    }
    if (context.embedded) {
      playgroundLink.target = '_blank';
      playgroundLink.rel = 'noopener';
    }
  };
  // The link carries the current state; refreshed when the reader goes for it.
  demo.listen(playgroundLink, 'pointerenter', renderLink);
  demo.listen(playgroundLink, 'focus', renderLink);

  context.controls.append(
    frames.element,
    h(
      'fieldset',
      { className: 'turns' },
      legend({ pt: 'Girar com botões', en: 'Turn with buttons' }),
      h('div', { className: 'button-row' }, turns, resetButton),
      paragraph(
        {
          pt: 'Com o foco na figura: setas giram 5° em torno dos eixos da tela (Shift: 1°), Q e E no plano da tela, R recomeça, Esc desfaz o arrasto em curso.',
          en: 'With focus on the picture: the arrows turn 5° about the screen’s axes (Shift: 1°), Q and E in its plane, R resets, Esc undoes the drag under way.',
        },
        'key-help',
      ),
    ),
    h(
      'fieldset',
      { className: 'euler' },
      legend({
        pt: 'Ângulos de Euler (experimente girar por eles)',
        en: 'Euler angles (try turning with them)',
      }),
      sequence.element,
      sliderBox,
      lockNote,
    ),
    playgroundLink,
  );

  // ——— Readouts ———
  const quaternionReadout = demo.own(new QuaternionReadout(4));
  const axisAngleLine = h('p', { className: 'readout-line axis-angle-line' });
  const frameLine = h('p', { className: 'readout-line frame-line' });
  context.readouts.append(
    heading({ pt: 'A orientação', en: 'The orientation' }),
    quaternionReadout.element,
    axisAngleLine,
    frameLine,
  );

  const axis = new Float64Array(3);
  let wordsIn: Language | null = null;
  return {
    render({ cause, settled, changed }) {
      // The words that follow the language only (not rewritten at every move of a drag).
      if (getLanguage() !== wordsIn) {
        wordsIn = getLanguage();
        for (const [i, button] of turnButtons.entries()) {
          const words = t((TURNS[i] as (typeof TURNS)[number]).label);
          button.setAttribute('aria-label', words);
          button.title = words;
        }
        resetButton.textContent = t({ pt: 'Recomeçar (R)', en: 'Reset (R)' });
        renderStatus();
        renderLink();
      }
      if (changed.has('seq')) buildSliders();
      quaternionReadout.set(values.q);
      const angle = axisAngleFromQuat(axis, values.q);
      axisAngleLine.textContent =
        angle === 0
          ? t({
              pt: 'Eixo–ângulo: nenhuma rotação (θ = 0).',
              en: 'Axis–angle: no rotation (θ = 0).',
            })
          : t(
              {
                pt: 'Eixo–ângulo: θ = {angle} em torno de a = ({x}; {y}; {z}).',
                en: 'Axis–angle: θ = {angle} about a = ({x}, {y}, {z}).',
              },
              {
                angle: formatAngle(angle),
                x: formatNumber(axis[0] as number, 3),
                y: formatNumber(axis[1] as number, 3),
                z: formatNumber(axis[2] as number, 3),
              },
            );
      renderFrameLine();
      // The sliders follow the orientation (the reading of it in the chosen convention).
      eulerFromQuat(angles, values.q, values.seq);
      sliders.forEach((slider, i) => slider.set(angles[i] as number));
      const lock = gimbalLockDistance(angles, values.seq);
      const letters = values.seq.split('');
      const beta = formatAngle(angles[1] as number);
      lockNote.classList.toggle('bad', lock < 0.05);
      lockNote.textContent =
        lock < 1e-6
          ? t(
              {
                pt: 'Gimbal lock: com β = {beta}, o 1º e o 3º giro são em torno do mesmo eixo. α e γ fazem a mesma coisa, e a leitura põe tudo em um deles.',
                en: 'Gimbal lock: with β = {beta}, turns 1 and 3 are about the same axis. α and γ do the same thing, and the reading puts it all in one of them.',
              },
              { beta },
            )
          : lock < 0.05
            ? t(
                {
                  pt: 'Perto do gimbal lock (β = {beta}): pequenos giros da esfera fazem α e γ saltarem.',
                  en: 'Near gimbal lock (β = {beta}): small turns of the sphere make α and γ jump.',
                },
                { beta },
              )
            : t(
                {
                  pt: 'Os giros em torno de {a} e {c} estão longe de se alinhar.',
                  en: 'The turns about {a} and {c} are far from lining up.',
                },
                { a: letters[0] as string, c: letters[2] as string },
              );
      if (canvas) canvas.dataset.quaternion = Array.from(values.q).join(',');
      if (cause === 'state' && settled && changed.has('q'))
        context.announce(`${quaternionReadout.summary()}. ${axisAngleLine.textContent}`);
    },
  };
}
