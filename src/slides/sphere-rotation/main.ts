/**
 * "Rotações na esfera": the shortest way from P to P′ on a sphere is the arc of the great
 * circle through them, and turning about that circle's normal n = P × P′ / |P × P′| by the angle
 * between them carries P to P′. The reader drags P and P′ (or sets their longitude and latitude);
 * the arc, the axis and the angle are drawn, and the model inside turns by that rotation.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { vec3, type mat4 } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import {
  createAirplane,
  createArrow,
  createAxisLines,
  createCube,
  createGreatCircle,
  createTube,
  MeshBuilder,
  type Vec3,
} from '../../gl/geometry';
import type { FrameInfo } from '../../gl/frame';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { axisAngleFromQuat, quatFromAxisAngle, rotateVec3 } from '../../math/quat';
import { greatCircleRotation } from '../../math/sphere';
import { mountDemo } from '../../ui/demo/runtime';
import { h, readoutLine } from '../../ui/shell/dom';
import { formatAngle, formatNumber } from '../../ui/format/format';
import { actionButton, fieldset, heading, paragraph } from '../../ui/shell/localized';
import { formatVector } from '../../ui/format/quaternion-text';
import { directionAt, spherePickerFor, spherePointFor } from '../../ui/pointer/sphere-picker';
import {
  AXIS_ARROW,
  GlassSphere,
  HANDLE_COLORS,
  HIGHLIGHT,
  Marker,
  scaled,
} from '../../ui/scene/sphere-scene';
import { axisLabels, clearStage, createStage, type StageLabel } from '../../ui/scene/stage';
import { t } from '../../ui/shell/strings';
import { angle, choice, defineState, number } from '../../ui/demo/url-state';
import { choiceFor } from '../../ui/widgets/controls';
import { progressPlayerFor, progressSliderFor } from '../../ui/widgets/progress-player';
import { QuaternionReadout } from '../../ui/widgets/readouts';

const RADIUS = 1.5;
/** Below this |P × P′| the great circle, and so the axis, is not defined. */
const PARALLEL = 1e-9;
const SECONDS = 2.2;
const MODELS = ['cube', 'airplane'] as const;

const STATE = defineState({
  lon1: angle({ default: degToRad(10), min: -Math.PI, max: Math.PI }),
  lat1: angle({ default: degToRad(-15), min: -Math.PI / 2, max: Math.PI / 2 }),
  lon2: angle({ default: degToRad(120), min: -Math.PI, max: Math.PI }),
  lat2: angle({ default: degToRad(40), min: -Math.PI / 2, max: Math.PI / 2 }),
  t: number({ default: 1, min: 0, max: 1, step: 0.01 }),
  model: choice(MODELS, 'cube'),
});

mountDemo(STATE, (demo) => {
  const { context, values } = demo;

  // ——— The geometry, from the state ———
  const p = new Float64Array(3);
  const pPrime = new Float64Array(3);
  const cross = new Float64Array(3);
  const axis = new Float64Array(3);
  const full = new Float64Array(4);
  const partial = new Float64Array(4);
  const moving = new Float64Array(3);
  let theta = 0;
  /** 'same', 'opposite' or null: where P × P′ vanishes and the axis is not defined. */
  let degenerate: 'same' | 'opposite' | null = null;
  const update = () => {
    p.set(directionAt(values.lon1, values.lat1));
    pPrime.set(directionAt(values.lon2, values.lat2));
    vec3.cross(cross, p, pPrime);
    const sine = vec3.length(cross);
    const cosine = vec3.dot(p, pPrime);
    theta = Math.atan2(sine, cosine);
    degenerate = sine > PARALLEL ? null : cosine > 0 ? 'same' : 'opposite';
    greatCircleRotation(full, p, pPrime);
    // The axis the rotation turns about: n itself, or (opposite points) the one the code picks.
    if (degenerate === null) vec3.scale(axis, cross, 1 / sine);
    else if (degenerate === 'opposite') axisAngleFromQuat(axis, full);
    else axis.fill(0);
    quatFromAxisAngle(partial, degenerate === 'same' ? [1, 0, 0] : axis, values.t * theta);
    rotateVec3(moving, partial, p);
  };
  update();

  // ——— The scene ———
  let builtFor = '';
  const circleTurn = new Float64Array(4);
  const arrowTurn = new Float64Array(4);
  /** The arc from P to P′ and the radii to them: rebuilt when P or P′ move. */
  const path: { arc?: GpuMesh; radii?: GpuMesh; dispose(): void } = {
    dispose() {
      this.arc?.dispose();
      this.radii?.dispose();
    },
  };
  const rebuild = (gl: WebGL2RenderingContext) => {
    const key = `${values.lon1},${values.lat1},${values.lon2},${values.lat2}`;
    if (key === builtFor) return;
    builtFor = key;
    path.dispose();
    const steps = Math.max(2, Math.ceil(theta / degToRad(3)));
    const step = new Float64Array(4);
    const points: Vec3[] = [];
    const at = new Float64Array(3);
    for (let k = 0; k <= steps; k++) {
      quatFromAxisAngle(step, degenerate === 'same' ? [1, 0, 0] : axis, (k / steps) * theta);
      rotateVec3(at, step, p);
      points.push(scaled(at, RADIUS * 1.012));
    }
    path.arc = createGpuMesh(gl, createTube(points.flat(), 0.03, HIGHLIGHT, 8));
    const lines = new MeshBuilder('lines');
    lines.segment([0, 0, 0], scaled(p, RADIUS), HANDLE_COLORS[0]);
    lines.segment([0, 0, 0], scaled(pPrime, RADIUS), HANDLE_COLORS[1]);
    path.radii = createGpuMesh(gl, lines.build());
  };
  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'Uma esfera de vidro com os pontos P e P′, o arco do grande círculo entre eles, o eixo n e o modelo no centro girado pela rotação que leva P a P′.',
        en: 'A glass sphere with points P and P′, the great-circle arc between them, the axis n, and the model at the centre turned by the rotation that takes P to P′.',
      },
      withResources(
        (gl) => {
          builtFor = '';
          return {
            renderer: new MeshRenderer(gl),
            glass: new GlassSphere(RADIUS).setup(gl),
            markers: HANDLE_COLORS.map((color) => new Marker(color).setup(gl)),
            travelling: new Marker(HIGHLIGHT, 0.06).setup(gl),
            cube: createGpuMesh(gl, createCube(1)),
            airplane: createGpuMesh(gl, createAirplane()),
            worldAxes: createGpuMesh(gl, createAxisLines(RADIUS + 0.2)),
            circle: createGpuMesh(gl, createGreatCircle([0, 0, 1], RADIUS * 1.004, HIGHLIGHT, 128)),
            axisArrow: createGpuMesh(
              gl,
              createArrow(2 * RADIUS + 1.2, AXIS_ARROW, {
                shaftRadius: 0.022,
                headRadius: 0.075,
                headLength: 0.26,
              }),
            ),
            path,
          };
        },
        (gl, r, _frame: FrameInfo, viewProjection: mat4) => {
          const { renderer, glass } = r;
          clearStage(gl);
          rebuild(gl);
          renderer.begin(viewProjection);
          const model = values.model === 'cube' ? r.cube : r.airplane;
          renderer.draw(model, partial, [0, 0, 0], values.model === 'cube' ? 0.8 : 0.5);
          r.markers[0]?.draw(renderer, scaled(p, RADIUS));
          r.markers[1]?.draw(renderer, scaled(pPrime, RADIUS));
          if (values.t > 0 && values.t < 1 && degenerate !== 'same')
            r.travelling.draw(renderer, scaled(moving, RADIUS * 1.012));
          if (path.arc && degenerate !== 'same') renderer.draw(path.arc);
          if (degenerate !== 'same') {
            greatCircleRotation(arrowTurn, [0, 0, 1], axis);
            renderer.draw(r.axisArrow, arrowTurn, scaled(axis, -(RADIUS + 0.6)));
          }
          renderer.begin(viewProjection, { ambient: 0.6 });
          renderer.draw(r.worldAxes);
          glass.drawGrid(renderer);
          if (path.radii) renderer.draw(path.radii);
          if (degenerate === null) {
            greatCircleRotation(circleTurn, [0, 0, 1], axis);
            renderer.draw(r.circle, circleTurn);
          }
          glass.drawShell(gl, renderer);
        },
      ),
      { azimuth: degToRad(-25), elevation: degToRad(22), distance: 7.4, target: [0, 0, 0] },
    ),
  );

  const arcMiddle = new Float64Array(3);
  const half = new Float64Array(4);
  const fixedLabels: StageLabel[] = [
    ...axisLabels(RADIUS + 0.2).map((l) => ({ ...l, className: `${l.className} faint` })),
    { text: 'P', className: 'handle-a', at: () => scaled(p, RADIUS) },
    { text: 'P′', className: 'handle-b', at: () => scaled(pPrime, RADIUS) },
  ];
  const turnLabels: StageLabel[] = [
    { text: 'n', className: 'axis-name', at: () => scaled(axis, RADIUS + 0.75) },
    {
      text: 'θ',
      className: 'angle-name',
      at: () => {
        quatFromAxisAngle(half, axis, theta / 2);
        rotateVec3(arcMiddle, half, p);
        return scaled(arcMiddle, RADIUS * 1.14);
      },
    },
  ];
  /** The axis and angle are labelled only when there is a turn (not for P′ = P). */
  let labelledTurn: boolean | null = null;
  const setLabels = () => {
    const turn = degenerate !== 'same';
    if (turn === labelledTurn) return;
    labelledTurn = turn;
    stage?.setLabels(turn ? [...fixedLabels, ...turnLabels] : fixedLabels);
  };

  // ——— Controls ———
  const pointP = spherePointFor(demo, ['lon1', 'lat1'], { pt: 'P', en: 'P' });
  const pointPPrime = spherePointFor(demo, ['lon2', 'lat2'], { pt: 'P′', en: 'P′' });
  spherePickerFor(demo, stage, RADIUS, [
    { keys: ['lon1', 'lat1'], direction: () => p },
    { keys: ['lon2', 'lat2'], direction: () => pPrime },
  ]);
  const swap = actionButton({ pt: 'Trocar P e P′', en: 'Swap P and P′' }, () =>
    demo.set({ lon1: values.lon2, lat1: values.lat2, lon2: values.lon1, lat2: values.lat1 }),
  );
  const opposite = actionButton({ pt: 'P′ oposto a P', en: 'P′ opposite P' }, () =>
    demo.set({
      lon2: values.lon1 > 0 ? values.lon1 - Math.PI : values.lon1 + Math.PI,
      lat2: -values.lat1,
    }),
  );
  const same = actionButton({ pt: 'P′ = P', en: 'P′ = P' }, () =>
    demo.set({ lon2: values.lon1, lat2: values.lat1 }),
  );
  const play = progressPlayerFor(demo, 't', {
    seconds: SECONDS,
    settle: (value) => Math.round(value * 100) / 100,
  });
  const progress = progressSliderFor(demo, 't', play, {
    label: { pt: 'Quanto do giro', en: 'How much of the turn' },
    step: 0.01,
    describe: (value) =>
      t(
        { pt: '{percent} % de θ: {angle}', en: '{percent}% of θ: {angle}' },
        { percent: String(Math.round(value * 100)), angle: formatAngle(value * theta) },
      ),
  });
  const modelChoice = choiceFor(demo, 'model', { pt: 'Modelo', en: 'Model' }, [
    { value: 'cube', label: { pt: 'Cubo', en: 'Cube' } },
    { value: 'airplane', label: { pt: 'Avião', en: 'Airplane' } },
  ]);

  // ——— Readouts ———
  const points = h('div', { className: 'readout-lines' });
  const angleLine = h('p', { className: 'readout-line big-readout' });
  const axisLine = h('p', { className: 'readout-line' });
  const warning = h('p', { className: 'readout-line degenerate-note', role: 'status' });
  const quaternion = demo.own(new QuaternionReadout(4));
  const check = h('p', { className: 'readout-line' });

  context.controls.append(
    pointP.element,
    pointPPrime.element,
    h('div', { className: 'button-row' }, swap, opposite, same),
    fieldset(
      { pt: 'O giro', en: 'The turn' },
      progress.element,
      h('div', { className: 'button-row' }, play.element),
    ),
    modelChoice.element,
  );
  context.readouts.append(
    heading({ pt: 'O caminho de P a P′', en: 'The way from P to P′' }),
    points,
    angleLine,
    axisLine,
    warning,
    heading({
      pt: 'A rotação como quatérnio, ⟨cos θ/2, n sin θ/2⟩',
      en: 'The rotation as a quaternion, ⟨cos θ/2, n sin θ/2⟩',
    }),
    quaternion.element,
    check,
  );
  context.stage.append(
    paragraph(
      {
        pt: 'Arraste P ou P′ sobre a esfera (ou use os controles); arrastando fora deles, a câmera gira.',
        en: 'Drag P or P′ over the sphere (or use the controls); dragging elsewhere orbits the camera.',
      },
      'stage-hint',
    ),
  );

  return {
    render({ settled }) {
      update();
      const sine = vec3.length(cross);
      points.replaceChildren(
        readoutLine('P =', formatVector(p)),
        readoutLine('P′ =', formatVector(pPrime)),
        readoutLine('P × P′ =', `${formatVector(cross)}, |P × P′| = ${formatNumber(sine, 3)}`),
        readoutLine('P · P′ =', formatNumber(vec3.dot(p, pPrime), 3)),
      );
      angleLine.textContent = `θ = atan2(|P × P′|, P · P′) = ${formatAngle(theta)}`;
      axisLine.textContent =
        degenerate === null
          ? `n = (P × P′) / |P × P′| = ${formatVector(axis)}`
          : t({ pt: 'n: indefinido (P × P′ = 0)', en: 'n: undefined (P × P′ = 0)' });
      warning.hidden = degenerate === null;
      warning.textContent =
        degenerate === 'same'
          ? t({
              pt: 'P′ = P: não há nada a girar (θ = 0). Qualquer eixo por P serve, então P × P′ = 0 não escolhe nenhum.',
              en: 'P′ = P: there is nothing to turn (θ = 0). Any axis through P will do, so P × P′ = 0 picks none.',
            })
          : degenerate === 'opposite'
            ? t({
                pt: 'P′ = −P: todo grande círculo por P passa por P′, e P × P′ = 0 não define o eixo. Qualquer eixo perpendicular a P leva P a P′ com θ = 180°; o código escolhe um (desenhado).',
                en: 'P′ = −P: every great circle through P passes through P′, and P × P′ = 0 defines no axis. Any axis perpendicular to P takes P to P′ with θ = 180°; the code picks one (drawn).',
              })
            : '';
      quaternion.set(full);
      const landed = rotateVec3(new Float64Array(3), full, p);
      const error = vec3.distance(landed, pPrime);
      check.textContent = t(
        {
          pt: 'A rotação leva P a P′: |R P − P′| {error}',
          en: 'The rotation takes P to P′: |R P − P′| {error}',
        },
        { error: error < 1e-12 ? '< 10⁻¹²' : `= ${formatNumber(error, 6)}` },
      );
      progress.refresh();
      setLabels();
      if (settled) context.announce(`${angleLine.textContent}. ${axisLine.textContent}`);
    },
  };
});
