/**
 * "Esferas": someone walking on a big sphere has two directions to go (forward/back,
 * left/right), sees no pole and no latitude, and yet comes home by walking straight on. The
 * walker's pose is a rotation (its frame x′ forward, y′ left, z′ up is a rotation matrix, and a
 * quaternion), and every step is a rotation of it about one of its own axes: the idea the next
 * slide, on S³, builds on. A loop walked and closed comes back turned by the area it encloses.
 *
 * State in the URL: the pose, the start, the step and turn sizes, the distance walked and the turns
 * made (the readouts follow from them alone); the trail drawn on the sphere starts afresh on reload.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { mat4, type ReadonlyQuat } from 'gl-matrix';
import type { FrameInfo } from '../../gl/frame';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import {
  AXIS_COLORS,
  createArrow,
  createAxes,
  createGreatCircle,
  createSphere,
  createTube,
  MeshBuilder,
  type Color,
  type Vec3,
} from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { conjugate, dot4, hamilton, mat3FromQuat, rotateVec3, sameRotation } from '../../math/quat';
import { greatCircleRotation, pointFromLongitudeLatitude } from '../../math/sphere';
import { mountDemo, type Animation } from '../../ui/demo/runtime';
import { h, readoutLine } from '../../ui/shell/dom';
import { formatAngle } from '../../ui/format/format';
import { actionButton, fieldset, heading, legend, paragraph } from '../../ui/shell/localized';
import { formatVector } from '../../ui/format/quaternion-text';
import {
  AXIS_ARROW,
  drawTranslucent,
  GlassSphere,
  HANDLE_COLORS,
  HIGHLIGHT,
  Marker,
  scaled,
} from '../../ui/scene/sphere-scene';
import { clearStage, createStage, type StageLabel } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { angle, boolean, choice, defineState, quaternion } from '../../ui/demo/url-state';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { choiceFor, prefersReducedMotion, toggleFor } from '../../ui/widgets/controls';
import { MatrixReadout, QuaternionReadout } from '../../ui/widgets/readouts';
import {
  applyMove,
  arcBetween,
  frameAxis,
  headingFromStart,
  isTurn,
  moveAxis,
  pathOfMove,
  poseFromFrame,
  principalAngle,
  type MoveKind,
} from './walk';

const RADIUS = 1.5;
/** The trail gets a point every 4° of arc at most, and keeps the last 400 (5 sides: 4000 triangles). */
const TRAIL_SPACING = degToRad(4);
const TRAIL_POINTS = 400;
/** The renderer's own light (toward it), turned with the scene when the view follows the walker. */
const LIGHT: Vec3 = [0.55, 0.3, 0.78];
const MAX_TURN = 1e7;

/** Longitude −25°, latitude 30°, facing north: in front of the camera, 60° short of the north point. */
const HOME_LONGITUDE = degToRad(-25);
const HOME_LATITUDE = degToRad(30);
const DEFAULT_POSE = poseFromFrame(
  pointFromLongitudeLatitude(new Float64Array(3), HOME_LONGITUDE, HOME_LATITUDE + Math.PI / 2),
  pointFromLongitudeLatitude(new Float64Array(3), HOME_LONGITUDE, HOME_LATITUDE),
);

const TRAIL_COLOR: Color = HIGHLIGHT;
const AHEAD_COLOR: Color = AXIS_COLORS[0];
const WALKER_COLOR: Color = HANDLE_COLORS[0];
const PLANE_COLOR: Color = [0.6, 0.76, 0.92];
const PLANE_GRID: Color = [0.36, 0.52, 0.72];

/** Where the walker stays on screen when the view follows it: near the top, facing away. */
const FOLLOW_POSE = poseFromFrame(
  pointFromLongitudeLatitude(new Float64Array(3), degToRad(-75), degToRad(40) + Math.PI / 2),
  pointFromLongitudeLatitude(new Float64Array(3), degToRad(-75), degToRad(40)),
);

const VIEWS = ['sphere', 'walker'] as const;
const STATE = defineState({
  step: angle({ default: degToRad(15), min: degToRad(1), max: degToRad(180) }),
  turn: angle({ default: degToRad(90), min: degToRad(1), max: degToRad(180) }),
  q: quaternion({ default: DEFAULT_POSE, decimals: 9 }),
  home: quaternion({ default: DEFAULT_POSE, decimals: 9 }),
  walked: angle({ default: 0, min: 0, max: MAX_TURN }),
  turned: angle({ default: 0, min: -MAX_TURN, max: MAX_TURN }),
  view: choice(VIEWS, 'sphere'),
  plane: boolean({ default: true }),
});

/** The keys on the focused scene, and the buttons' names and key hints. */
const KEYS: Record<string, MoveKind> = {
  ArrowUp: 'forward',
  w: 'forward',
  ArrowDown: 'back',
  s: 'back',
  ArrowLeft: 'turn-left',
  a: 'turn-left',
  ArrowRight: 'turn-right',
  d: 'turn-right',
  q: 'step-left',
  e: 'step-right',
};
const MOVE_BUTTONS: readonly { kind: MoveKind; label: Bilingual; keys: string }[] = [
  { kind: 'turn-left', label: { pt: '↶ Virar à esquerda', en: '↶ Turn left' }, keys: '← A' },
  { kind: 'forward', label: { pt: '↑ Frente', en: '↑ Forward' }, keys: '↑ W' },
  { kind: 'turn-right', label: { pt: '↷ Virar à direita', en: '↷ Turn right' }, keys: '→ D' },
  { kind: 'step-left', label: { pt: '⇠ Passo à esquerda', en: '⇠ Step left' }, keys: 'Q' },
  { kind: 'back', label: { pt: '↓ Trás', en: '↓ Back' }, keys: '↓ S' },
  { kind: 'step-right', label: { pt: '⇢ Passo à direita', en: '⇢ Step right' }, keys: 'E' },
];

/** How long a move takes on screen: a quarter turn in 0.4 s, never under 0.12 s. */
function moveSeconds(sizeInRadians: number): number {
  return Math.min(0.45, Math.max(0.12, (0.4 * sizeInRadians) / (Math.PI / 2)));
}

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  // ——— The walk ———
  const pose = Float64Array.from(values.q);
  const home = Float64Array.from(values.home);
  const trail: Float64Array[] = [frameAxis(new Float64Array(3), pose, 2) as Float64Array];
  let trailChanged = true;
  let lastKind: MoveKind = 'forward';
  const queue: { kind: MoveKind; size: number }[] = [];
  let animation: {
    from: Float64Array;
    kind: MoveKind;
    size: number;
    start: number;
    seconds: number;
  } | null = null;
  let playing: Animation | null = null;

  const addToTrail = (from: ReadonlyQuat, kind: MoveKind, size: number) => {
    const points = pathOfMove(from, kind, size, TRAIL_SPACING) as Float64Array[];
    if (points.length === 0) return;
    trail.push(...points);
    if (trail.length > TRAIL_POINTS) trail.splice(0, trail.length - TRAIL_POINTS);
    trailChanged = true;
  };
  const finishAnimation = () => {
    if (!animation) return;
    addToTrail(animation.from, animation.kind, animation.size);
    animation = null;
  };
  const poseTuple = () =>
    [pose[0] as number, pose[1] as number, pose[2] as number, pose[3] as number] as const;

  /** Makes one move now: the state and readouts at once, the walker on screen over a moment. */
  function move(kind: MoveKind, size: number, fromQueue = false): void {
    if (!fromQueue) queue.length = 0;
    finishAnimation();
    const from = Float64Array.from(pose);
    applyMove(pose, pose, kind, size);
    lastKind = kind;
    if (prefersReducedMotion()) {
      addToTrail(from, kind, size);
    } else {
      animation = { from, kind, size, start: performance.now(), seconds: moveSeconds(size) };
      if (!playing?.running) playing = demo.animate(tick);
    }
    demo.set(
      isTurn(kind)
        ? { q: poseTuple(), turned: values.turned + moveAxis(kind).sign * size }
        : { q: poseTuple(), walked: values.walked + size },
    );
  }

  /** Plays a walk of several moves one after another (all at once with reduced motion). */
  function walk(moves: readonly { kind: MoveKind; size: number }[]): void {
    const [first, ...rest] = moves;
    if (!first) return;
    move(first.kind, first.size);
    if (prefersReducedMotion()) {
      for (const next of rest) move(next.kind, next.size, true);
    } else {
      queue.push(...rest);
    }
  }

  /** A frame of the walker on screen: the state is already set, only the picture moves. */
  function tick(): boolean {
    if (animation && (performance.now() - animation.start) / 1000 >= animation.seconds) {
      finishAnimation();
      const next = queue.shift();
      if (next) move(next.kind, next.size, true);
    }
    stage?.requestRender();
    return animation !== null;
  }

  /** The pose on screen: part-way through the move being shown, or the pose itself. */
  const shown = new Float64Array(4);
  const updateShown = () => {
    if (!animation) {
      shown.set(pose);
      return;
    }
    const progress = Math.min(1, (performance.now() - animation.start) / 1000 / animation.seconds);
    const eased = progress * progress * (3 - 2 * progress);
    applyMove(shown, animation.from, animation.kind, eased * animation.size);
  };

  // ——— The scene ———
  /** The whole scene's turn: none, or the one that keeps the walker where it started on screen. */
  const sceneTurn = new Float64Array([0, 0, 0, 1]);
  const turnMatrix = mat4.create();
  const turnedViewProjection = mat4.create();
  const light = new Float64Array(3);
  const inverseTurn = new Float64Array(4);
  const at = new Float64Array(3);
  const arrowTurn = new Float64Array(4);
  const startHeading = new Float64Array(4);
  const axis = new Float64Array(3);
  const inScene = (point: ArrayLike<number>): Vec3 => {
    rotateVec3(at, sceneTurn, point as Float64Array);
    return [at[0] as number, at[1] as number, at[2] as number];
  };

  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'Uma esfera de vidro com um caminhante: seus três eixos (frente, esquerda, cima), o plano tangente sob ele, o rastro do caminho, o ponto de partida e o eixo do último movimento.',
        en: 'A glass sphere with a walker: its three axes (forward, left, up), the tangent plane under it, the trail of its walk, the starting point and the axis of the last move.',
      },
      withResources(
        (gl) => {
          const planes = tangentPlane(1.1, 4);
          trailChanged = true;
          return {
            renderer: new MeshRenderer(gl),
            glass: new GlassSphere(RADIUS).setup(gl),
            startMarker: new Marker(HANDLE_COLORS[1], 0.07).setup(gl),
            walker: createGpuMesh(gl, walkerMesh()),
            plane: createGpuMesh(gl, planes.sheet),
            planeGrid: createGpuMesh(gl, planes.grid),
            ahead: createGpuMesh(
              gl,
              createGreatCircle([0, 1, 0], RADIUS * 1.004, AHEAD_COLOR, 128),
            ),
            axisArrow: createGpuMesh(
              gl,
              createArrow(2 * RADIUS + 1.1, AXIS_ARROW, {
                shaftRadius: 0.018,
                headRadius: 0.065,
                headLength: 0.24,
              }),
            ),
            startArrow: createGpuMesh(
              gl,
              createArrow(0.42, HANDLE_COLORS[1], { shaftRadius: 0.02, headRadius: 0.055 }),
            ),
            trail: null as GpuMesh | null,
          };
        },
        (gl, r, _frame: FrameInfo, viewProjection: mat4) => {
          const { renderer, glass } = r;
          clearStage(gl);
          updateShown();
          if (trailChanged) {
            trailChanged = false;
            r.trail?.dispose();
            const points = trail.flatMap((p) => scaled(p, RADIUS * 1.006));
            r.trail = createGpuMesh(gl, createTube(points, 0.02, TRAIL_COLOR, 5));
          }
          // Following the walker, the sphere turns under it: the whole scene by FOLLOW · shown⁻¹.
          if (values.view === 'walker')
            hamilton(sceneTurn, FOLLOW_POSE, conjugate(sceneTurn, shown));
          else sceneTurn.set([0, 0, 0, 1]);
          mat4.fromQuat(turnMatrix, sceneTurn);
          mat4.multiply(turnedViewProjection, viewProjection, turnMatrix);
          rotateVec3(light, conjugate(inverseTurn, sceneTurn), LIGHT);
          const direction: Vec3 = [light[0] as number, light[1] as number, light[2] as number];

          renderer.begin(turnedViewProjection, { direction });
          const position = frameAxis(new Float64Array(3), shown, 2);
          renderer.draw(r.walker, shown, scaled(position, RADIUS));
          const start = frameAxis(new Float64Array(3), home, 2);
          r.startMarker.draw(renderer, scaled(start, RADIUS));
          // The start's heading: the arrow's +Z turned onto the start's forward x′ (a turn about y′).
          hamilton(startHeading, home, [0, Math.SQRT1_2, 0, Math.SQRT1_2]);
          renderer.draw(r.startArrow, startHeading, scaled(start, RADIUS * 1.01));
          if (r.trail) renderer.draw(r.trail);
          const { axis: index, sign } = moveAxis(lastKind);
          frameAxis(axis, shown, index);
          if (sign < 0)
            axis.set([-(axis[0] as number), -(axis[1] as number), -(axis[2] as number)]);
          greatCircleRotation(arrowTurn, [0, 0, 1], axis);
          renderer.draw(r.axisArrow, arrowTurn, scaled(axis, -(RADIUS + 0.55)));

          renderer.begin(turnedViewProjection, { direction, ambient: 0.6 });
          glass.drawGrid(renderer);
          renderer.draw(r.ahead, shown);
          if (values.plane) {
            const touch = scaled(position, RADIUS + 0.004);
            renderer.draw(r.planeGrid, shown, touch);
            drawTranslucent(gl, 0.3, () => renderer.draw(r.plane, shown, touch));
          }
          glass.drawShell(gl, renderer);
        },
      ),
      { azimuth: degToRad(-75), elevation: degToRad(18), distance: 7.2, target: [0, 0, 0] },
      {
        hint: {
          pt: 'Com o foco na cena (clique nela ou use Tab): ↑ W frente, ↓ S trás, ← A e → D viram, Q e E dão um passo de lado. Arrastar gira a câmera. O rastro recomeça ao recarregar a página.',
          en: 'With the scene focused (click it or Tab to it): ↑ W forward, ↓ S back, ← A and → D turn, Q and E step sideways. Dragging orbits the camera. The trail starts afresh when the page reloads.',
        },
      },
    ),
  );

  const canvas = stage?.canvas;
  const onKey = (event: KeyboardEvent) => {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    const kind = KEYS[event.key.length === 1 ? event.key.toLowerCase() : event.key];
    if (!kind) return;
    event.preventDefault();
    move(kind, isTurn(kind) ? values.turn : values.step);
  };
  if (canvas) {
    canvas.tabIndex = 0;
    canvas.dataset.keys = 'own';
    // A widget that takes keys: "application" tells screen readers to pass them through.
    canvas.setAttribute('role', 'application');
    demo.listen(canvas, 'keydown', onKey);
  }

  const setLabels = () => {
    const axisLabel = (text: string, index: 0 | 1 | 2): StageLabel => ({
      text,
      className: `axis-${'xyz'[index]}`,
      at: () => {
        const p = frameAxis(new Float64Array(3), shown, 2);
        const a = frameAxis(new Float64Array(3), shown, index);
        return inScene(Array.from(p, (c, i) => c * RADIUS + (a[i] as number) * 0.56));
      },
    });
    stage?.setLabels([
      axisLabel('x′', 0),
      axisLabel('y′', 1),
      axisLabel('z′', 2),
      {
        text: t({ pt: 'início', en: 'start' }),
        className: 'handle-b',
        at: () => {
          // Just behind the start, so the walker's own labels do not cover it.
          const p = frameAxis(new Float64Array(3), home, 2);
          const behind = frameAxis(new Float64Array(3), home, 0);
          return inScene(Array.from(p, (c, i) => c * RADIUS * 1.02 - (behind[i] as number) * 0.3));
        },
      },
    ]);
  };

  // ——— Controls ———
  const moveButtons = MOVE_BUTTONS.map(({ kind, label, keys }) => {
    const name = h('span', {});
    const button = h(
      'button',
      {
        type: 'button',
        className: `move-button move-${kind}`,
        'aria-keyshortcuts': keys
          .replace('←', 'ArrowLeft')
          .replace('→', 'ArrowRight')
          .replace('↑', 'ArrowUp')
          .replace('↓', 'ArrowDown'),
      },
      name,
      h('kbd', {}, keys),
    );
    button.addEventListener('click', () => move(kind, isTurn(kind) ? values.turn : values.step));
    return { button, name, label };
  });
  const renderButtons = () => {
    for (const { name, label } of moveButtons) name.textContent = t(label);
  };
  const stepSlider = angleSliderFor(demo, 'step', {
    label: { pt: 'Tamanho do passo s', en: 'Step size s' },
  });
  const turnSlider = angleSliderFor(demo, 'turn', {
    label: { pt: 'Ângulo de cada giro a', en: 'Angle of each turn a' },
  });
  const restart = (to: ReadonlyQuat) => {
    queue.length = 0;
    animation = null;
    pose.set(to);
    home.set(to);
    trail.splice(0, trail.length, frameAxis(new Float64Array(3), pose, 2) as Float64Array);
    trailChanged = true;
    demo.set({ q: poseTuple(), home: poseTuple(), walked: 0, turned: 0 });
  };
  /**
   * The ready-made walks set out from the start, so that they end there as the text says (distance
   * 0): a walker elsewhere goes back first, with the counters cleared. One already back at the
   * start (after a lap, with q or −q) goes on from there, so that a second lap brings q back.
   */
  const fromStart = () => {
    if (!sameRotation(pose, home, 1e-6)) restart(Float64Array.from(home));
  };
  const around = actionButton(
    { pt: 'Uma volta inteira em frente', en: 'Once around, straight ahead' },
    () => {
      fromStart();
      const steps: { kind: MoveKind; size: number }[] = [];
      let left = 2 * Math.PI;
      while (left > 1e-12) {
        const size = Math.min(values.step, left);
        steps.push({ kind: 'forward', size });
        left -= size;
      }
      walk(steps);
    },
  );
  const triangle = actionButton(
    { pt: 'Triângulo de três ângulos retos', en: 'Triangle of three right angles' },
    () => {
      fromStart();
      const steps: { kind: MoveKind; size: number }[] = [];
      for (let k = 0; k < 3; k++)
        steps.push(
          { kind: 'forward', size: Math.PI / 2 },
          { kind: 'turn-left', size: Math.PI / 2 },
        );
      walk(steps);
    },
  );
  const startHere = actionButton({ pt: 'Começar daqui', en: 'Start from here' }, () =>
    restart(Float64Array.from(pose)),
  );
  const reset = actionButton({ pt: 'Recomeçar do início', en: 'Reset' }, () =>
    restart(DEFAULT_POSE),
  );
  const viewChoice = choiceFor(demo, 'view', { pt: 'Vista', en: 'View' }, [
    { value: 'sphere', label: { pt: 'Esfera parada', en: 'Sphere held still' } },
    {
      value: 'walker',
      label: {
        pt: 'Seguir o caminhante (a esfera gira)',
        en: 'Follow the walker (the sphere turns)',
      },
    },
  ]);
  const planeToggle = toggleFor(demo, 'plane', { pt: 'Plano tangente', en: 'Tangent plane' });

  // ——— Readouts ———
  const moveLines = h('div', { className: 'readout-lines walk-moves' });
  const composition = h('p', { className: 'readout-line' });
  const quaternionReadout = demo.own(new QuaternionReadout(4));
  const matrixReadout = demo.own(new MatrixReadout(3, { showChecks: false }));
  const columns = h('p', { className: 'readout-caption' });
  const walkLines = h('div', { className: 'readout-lines walk-lines' });

  /** An angle with its sign, + included (but not on one that shows as zero). */
  const signed = (radians: number) => {
    const text = formatAngle(radians);
    return radians > 0 && /[1-9]/.test(text) ? `+${text}` : text;
  };

  const matrix = new Float64Array(9);
  context.controls.append(
    h(
      'fieldset',
      { className: 'walk-pad' },
      legend({ pt: 'Andar', en: 'Walk' }),
      h('div', { className: 'move-grid' }, ...moveButtons.map((b) => b.button)),
    ),
    stepSlider.element,
    turnSlider.element,
    fieldset(
      { pt: 'Passeios prontos', en: 'Ready-made walks' },
      h('div', { className: 'button-row' }, around, triangle),
    ),
    h('div', { className: 'button-row' }, startHere, reset),
    viewChoice.element,
    h('div', { className: 'button-row' }, planeToggle.element),
  );
  context.readouts.append(
    heading({ pt: 'Cada movimento é uma rotação', en: 'Every move is a rotation' }),
    moveLines,
    composition,
    heading({
      pt: 'A pose do caminhante é uma rotação q',
      en: 'The walker’s pose is a rotation q',
    }),
    quaternionReadout.element,
    matrixReadout.element,
    columns,
    heading({ pt: 'O passeio', en: 'The walk' }),
    walkLines,
  );
  context.stage.append(
    paragraph(
      {
        pt: 'Seta escura: o eixo do último movimento. Círculo vermelho: o caminho sempre em frente. Rastro dourado: por onde o caminhante passou.',
        en: 'Dark arrow: the axis of the last move. Red circle: the way straight ahead. Golden trail: where the walker has been.',
      },
      'stage-hint',
    ),
  );

  return {
    render({ settled }) {
      renderButtons();
      const axes = ([0, 1, 2] as const).map((i) => frameAxis(new Float64Array(3), pose, i));
      const moveLine = (
        kinds: [MoveKind, MoveKind],
        what: Bilingual,
        index: 0 | 1 | 2,
        size: number,
      ) => {
        const name = ['x′', 'y′', 'z′'][index] as string;
        const sign = moveAxis(kinds[0]).sign > 0 ? '±' : '∓';
        const element = readoutLine(
          `${t(what)}:`,
          t(
            {
              pt: 'em torno de {axis} = {vector} por {sign}{angle}',
              en: 'about {axis} = {vector} by {sign}{angle}',
            },
            {
              axis: name,
              vector: formatVector(axes[index] as Float64Array),
              sign,
              angle: formatAngle(size),
            },
          ),
          `move-line axis-${'xyz'[index]}-line`,
        );
        element.classList.toggle('last-move', kinds.includes(lastKind));
        return element;
      };
      moveLines.replaceChildren(
        moveLine(
          ['forward', 'back'],
          { pt: 'Frente / trás', en: 'Forward / back' },
          1,
          values.step,
        ),
        moveLine(
          ['step-right', 'step-left'],
          { pt: 'Passo à direita / à esquerda', en: 'Step right / left' },
          0,
          values.step,
        ),
        moveLine(
          ['turn-left', 'turn-right'],
          { pt: 'Virar à esquerda / à direita', en: 'Turn left / right' },
          2,
          values.turn,
        ),
      );
      composition.textContent = t({
        pt: 'Cada movimento: q ← q · r, com r a rotação em torno do eixo do próprio caminhante (o mesmo que girar a esfera em torno desse eixo no mundo).',
        en: 'Each move: q ← q · r, with r the rotation about the walker’s own axis (the same as turning the sphere about that axis in the world).',
      });
      quaternionReadout.set(pose);
      matrixReadout.set(mat3FromQuat(matrix, pose));
      columns.textContent = t({
        pt: 'Colunas de R: x′ (frente), y′ (esquerda), z′ (cima, que é também a posição na esfera).',
        en: 'Columns of R: x′ (forward), y′ (left), z′ (up, which is also the position on the sphere).',
      });

      const position = axes[2] as Float64Array;
      const start = frameAxis(new Float64Array(3), home, 2);
      const back = arcBetween(position, start);
      const psi = headingFromStart(pose, home);
      const sphereShare = psi === null ? null : principalAngle(psi - values.turned);
      const rotationBack = sameRotation(pose, home, 1e-6);
      const horizontal = Math.hypot(position[0] as number, position[1] as number);
      const latitude = Math.atan2(position[2] as number, horizontal);
      walkLines.replaceChildren(
        readoutLine(
          t({ pt: 'Caminhado:', en: 'Walked:' }),
          t({ pt: '{angle} de arco', en: '{angle} of arc' }, { angle: formatAngle(values.walked) }),
        ),
        readoutLine(
          t({ pt: 'Distância até o início:', en: 'Distance to the start:' }),
          t(
            { pt: '{angle} (pelo grande círculo)', en: '{angle} (along the great circle)' },
            { angle: formatAngle(back) },
          ),
          'distance-back',
        ),
        readoutLine(t({ pt: 'Giros feitos Σ:', en: 'Turns made Σ:' }), signed(values.turned)),
        readoutLine(
          t({ pt: 'Direção em relação ao início ψ:', en: 'Heading relative to the start ψ:' }),
          psi === null
            ? t({
                pt: 'indefinida: no antípoda do início, todo grande círculo leva de volta',
                en: 'undefined: at the start’s antipode, every great circle leads back',
              })
            : signed(psi),
          'heading-line',
        ),
        readoutLine(
          t({
            pt: 'ψ − Σ, o giro que a esfera acrescentou:',
            en: 'ψ − Σ, the turn the sphere added:',
          }),
          sphereShare === null
            ? '—'
            : t(
                {
                  pt: '{angle} = a área cercada pelo caminho e pela volta reta (mod 360°)',
                  en: '{angle} = the area enclosed by the walk and the straight way back (mod 360°)',
                },
                { angle: signed(sphereShare) },
              ),
          'holonomy-line',
        ),
        readoutLine(
          t({ pt: 'Comparado ao início:', en: 'Compared with the start:' }),
          !rotationBack
            ? t({ pt: 'outra pose', en: 'another pose' })
            : dot4(pose, home) > 0
              ? t({
                  pt: 'a mesma pose, com o q da partida',
                  en: 'the same pose, with the starting q',
                })
              : t({
                  pt: 'a mesma pose, mas com −q, o oposto do q da partida (a mesma rotação; veja o próximo slide)',
                  en: 'the same pose, but with −q, the opposite of the starting q (the same rotation; see the next slide)',
                }),
          'compared-line',
        ),
        readoutLine(
          t({
            pt: 'No globo (não para o caminhante):',
            en: 'On the globe (not for the walker):',
          }),
          t(
            { pt: 'latitude {lat} e longitude {lon}', en: 'latitude {lat}, longitude {lon}' },
            {
              lat: formatAngle(latitude),
              lon:
                horizontal < 1e-9
                  ? t({ pt: 'indefinida (no polo)', en: 'undefined (at the pole)' })
                  : formatAngle(Math.atan2(position[1] as number, position[0] as number)),
            },
          ),
          'globe-line',
        ),
      );
      setLabels();
      if (!settled) return;
      context.announce(
        `${t({ pt: 'Distância até o início', en: 'Distance to the start' })}: ${formatAngle(back)}. ψ = ${psi === null ? '—' : formatAngle(psi)}`,
      );
    },
  };
});

/**
 * The walker in its own frame, standing at the origin on the plane z = 0: a footprint pointing
 * forward (+X), a head above it and its three axes (x′ red, y′ green, z′ blue).
 */
function walkerMesh() {
  const builder = new MeshBuilder();
  builder.prism(
    [
      [0.2, 0, 0],
      [-0.1, 0.11, 0],
      [-0.1, -0.11, 0],
    ],
    [0, 0, 0.035],
    WALKER_COLOR,
  );
  builder.append(createSphere(0.06, WALKER_COLOR, 12, 6), (p, n) => [[p[0], p[1], p[2] + 0.13], n]);
  builder.append(createAxes(0.46));
  return builder.build();
}

/** The tangent plane under the walker: a square of `size` in its x′y′ plane, seen from both sides, and its grid. */
function tangentPlane(size: number, cells: number) {
  const half = size / 2;
  const corners: Vec3[] = [
    [-half, -half, 0],
    [half, -half, 0],
    [half, half, 0],
    [-half, half, 0],
  ];
  const sheet = new MeshBuilder()
    .polygon(corners, PLANE_COLOR)
    .polygon([...corners].reverse(), PLANE_COLOR)
    .build();
  const grid = new MeshBuilder('lines');
  for (let k = 0; k <= cells; k++) {
    const c = -half + (size * k) / cells;
    grid.segment([c, -half, 0.001], [c, half, 0.001], PLANE_GRID);
    grid.segment([-half, c, 0.001], [half, c, 0.001], PLANE_GRID);
  }
  return { sheet, grid: grid.build() };
}
