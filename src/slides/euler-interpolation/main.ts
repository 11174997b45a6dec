/**
 * "Ângulos de Euler e interpolação": two orientations A and B, and the paths between
 * them when the three Euler angles are interpolated one by one, in several conventions at once,
 * traced by the airplane's nose on a sphere, beside slerp's. Each path's total turn and nose travel
 * are measured; slerp turns the least. Presets show a pair near gimbal lock and angles that wrap.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import type { mat4, quat } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import type { FrameInfo } from '../../gl/frame';
import {
  add,
  AXIS_COLORS,
  createAirplane,
  cross,
  createSphere,
  createTube,
  createWireSphere,
  MeshBuilder,
  scale,
  sub,
  type Color,
  type Mesh,
  type Vec3,
} from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { quatFromEuler, eulerFromQuat } from '../../math/euler';
import { randomUnitQuat, seededRandom } from '../../math/random';
import { h } from '../../ui/shell/dom';
import { formatAngle, formatNumber, formatTuple } from '../../ui/format/format';
import { actionButton, fieldset, heading, legend, paragraph } from '../../ui/shell/localized';
import { getLanguage } from '../../ui/shell/preferences';
import { axisLabels, clearStage, createStage, type StageLabel } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { choice, defineState, number, subset } from '../../ui/demo/url-state';
import { mountDemo } from '../../ui/demo/runtime';
import { choiceFor } from '../../ui/widgets/controls';
import { parameterPlayerFor } from '../../ui/widgets/parameter-player';
import {
  orientationPairFields,
  orientationPairFor,
  type PairPreset,
  type YawPitchRoll,
  yprDegrees,
} from '../../ui/widgets/orientation-sliders';
import {
  closestToLock,
  eulerAnglesAt,
  eulerLerp,
  eulerPath,
  planeDistance,
  rotationLength,
  slerpAxis,
  slerpPath,
  sphericalLength,
  tracePoint,
  type AngleWrap,
  type EulerLerp,
  type OrientationPath,
} from './paths';

/**
 * The sequences offered: the 6 Tait–Bryan orders and one of each pair of proper Euler orders (XZX,
 * YZY and ZYZ trace the same paths as XYX, YXY and ZXZ in the 'short' mode, their outer angles
 * differing by a constant quarter turn; in 'raw', or with an end at their lock, they can part).
 * Intrinsic only: extrinsic zyx is intrinsic XYZ with the angles reversed, the same path.
 */
const SEQUENCES = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'YXY', 'ZXZ'] as const;
type Sequence = (typeof SEQUENCES)[number];
type PathId = 'slerp' | Sequence;
const PATH_IDS: readonly PathId[] = ['slerp', ...SEQUENCES];

const COLORS: Record<PathId, string> = {
  slerp: '#222222',
  ZYX: '#a84300',
  XYZ: '#1565c0',
  ZXZ: '#7b1fa2',
  XZY: '#c2185b',
  YXZ: '#00796b',
  YZX: '#2e7d32',
  ZXY: '#b71c1c',
  XYX: '#795548',
  YXY: '#6d6a00',
};
const rgb = (hex: string): Color => [
  parseInt(hex.slice(1, 3), 16) / 255,
  parseInt(hex.slice(3, 5), 16) / 255,
  parseInt(hex.slice(5, 7), 16) / 255,
];

/**
 * The airplane sits at the centre of a sphere, and a pointer from its nose (+X) reaches the sphere:
 * the paths are drawn where that pointer meets the sphere, so they are not hidden by the airplane.
 */
const PLANE_SCALE = 0.8;
const NOSE_TIP = 1.2;
const RADIUS = 1.75;
/** Points of a drawn trace, and steps of the measured lengths (fine enough for 4 digits). */
const TRACE_POINTS = 65;
/** A path whose middle angle comes within about 20° of the lock is flagged (cos 70° ≈ 0.34). */
const NEAR_LOCK = 0.35;
const LENGTH_STEPS = 1024;

interface Preset extends PairPreset {
  /** Where the camera looks from, if the preset is best seen from elsewhere (radians). */
  readonly camera?: { readonly azimuth: number; readonly elevation: number };
}

const PRESETS: readonly Preset[] = [
  {
    label: { pt: 'Exemplo inicial', en: 'Starting example' },
    a: yprDegrees(-25, 35, 0),
    b: yprDegrees(-95, -10, -125),
  },
  {
    // The nose climbs to 70° (a negative pitch lifts it: +Y turns +X toward −Z). B is A pitched
    // about 40° further, over the top, which ZYX reads as half a turn of yaw and of roll.
    label: { pt: 'Perto do travamento', en: 'Near gimbal lock' },
    a: yprDegrees(20, -70, 0),
    b: yprDegrees(-150, -70, -170),
    // From above: the paths run around the top of the sphere.
    camera: { azimuth: degToRad(-58), elevation: degToRad(62) },
  },
  {
    label: { pt: 'Cruzando ±180°', en: 'Across ±180°' },
    a: yprDegrees(160, 10, 0),
    b: yprDegrees(-150, 30, 20),
  },
  {
    label: { pt: 'Só guinada', en: 'Yaw only' },
    a: yprDegrees(0, 0, 0),
    b: yprDegrees(120, 0, 0),
  },
  {
    label: { pt: 'Meia volta de rolagem', en: 'Half a roll' },
    a: yprDegrees(0, 0, 0),
    b: yprDegrees(0, 0, 170),
  },
];
const START = PRESETS[0] as Preset;
const START_CAMERA = { azimuth: degToRad(-58), elevation: degToRad(24) };

const STATE = defineState({
  ...orientationPairFields(START.a, START.b),
  seqs: subset(SEQUENCES, ['XYZ', 'ZYX', 'ZXZ']),
  wrap: choice(['short', 'raw'] as const, 'short'),
  t: number({ min: 0, max: 1, default: 0.5, step: 0.001 }),
  follow: choice(['slerp', ...SEQUENCES] as const, 'slerp'),
});

/** One path as drawn and measured. */
interface PathInfo {
  readonly id: PathId;
  readonly path: OrientationPath;
  readonly lerp: EulerLerp | null;
  /** The nose's points for the tube, on the sphere of radius RADIUS. */
  readonly trace: Float64Array;
  /** Radians turned in all, and radians the nose direction sweeps. */
  readonly turned: number;
  readonly noseTravel: number;
  /** Distance to gimbal lock at its closest (1 far, 0 at it); 1 for slerp. */
  readonly lock: number;
}

const pathName = (id: PathId): Bilingual =>
  id === 'slerp' ? { pt: 'slerp', en: 'slerp' } : { pt: `Euler ${id}`, en: `Euler ${id}` };

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  const qa: quat = new Float64Array(4);
  const qb: quat = new Float64Array(4);
  let paths: PathInfo[] = [];
  const axis = new Float64Array(3);
  let slerpAngle = 0;

  /** Recomputes every path after A, B, the sequences or the wrapping changed. */
  function computePaths(): void {
    quatFromEuler(qa, [values.ayaw, values.apitch, values.aroll], 'ZYX');
    quatFromEuler(qb, [values.byaw, values.bpitch, values.broll], 'ZYX');
    slerpAngle = slerpAxis(axis, qa, qb);
    const scaledNose: Vec3 = [RADIUS, 0, 0];
    const measure = (id: PathId, path: OrientationPath, lerp: EulerLerp | null): PathInfo => ({
      id,
      path,
      lerp,
      trace: tracePoint(path, scaledNose, TRACE_POINTS),
      turned: rotationLength(path, LENGTH_STEPS),
      noseTravel: sphericalLength(tracePoint(path, [1, 0, 0], LENGTH_STEPS + 1)),
      lock: lerp ? closestToLock(lerp) : 1,
    });
    paths = [
      measure('slerp', slerpPath(qa, qb), null),
      ...SEQUENCES.filter((s) => values.seqs.includes(s)).map((s) => {
        const lerp = eulerLerp(qa, qb, s, values.wrap as AngleWrap);
        return measure(s, eulerPath(lerp), lerp);
      }),
    ];
    meshesStale = true;
  }

  // The scene: the wire sphere, the world axes, slerp's axis and whole circle, one tube per path,
  // a dot per path at t, the ends A and B, and the airplane on the followed path.
  /** The guide lines and tubes are made again at the next draw after the paths change. */
  let meshesStale = true;
  const pose: quat = new Float64Array(4);
  const at: quat = new Float64Array(4);

  /** Faint world axes, slerp's axis n through the origin, and (dashed) the whole circle its nose moves on. */
  const guideLines = (): Mesh => {
    const lines = new MeshBuilder('lines');
    AXIS_COLORS.forEach((color, i) => {
      const unit: Vec3 = [i === 0 ? 1 : 0, i === 1 ? 1 : 0, i === 2 ? 1 : 0];
      const faded: Color = [0.55 + 0.45 * color[0], 0.55 + 0.45 * color[1], 0.55 + 0.45 * color[2]];
      lines.segment([0, 0, 0], scale(unit, RADIUS * 1.15), faded);
    });
    const start = paths[0]?.trace;
    if (slerpAngle > 1e-9 && start) {
      const n: Vec3 = [axis[0] as number, axis[1] as number, axis[2] as number];
      lines.segment(scale(n, -RADIUS * 1.35), scale(n, RADIUS * 1.35), [0.35, 0.35, 0.35]);
      // The circle about n through A's nose point p: centre (n·p) n, spanned by u = p − centre, n × u.
      const p: Vec3 = [start[0] as number, start[1] as number, start[2] as number];
      const center = scale(n, p[0] * n[0] + p[1] * n[1] + p[2] * n[2]);
      const u = sub(p, center);
      const v = cross(n, u);
      const segments = 96;
      const point = (k: number): Vec3 => {
        const a = (2 * Math.PI * k) / segments;
        return add(center, add(scale(u, Math.cos(a)), scale(v, Math.sin(a))));
      };
      for (let k = 0; k < segments; k += 2)
        lines.segment(point(k), point(k + 1), [0.45, 0.45, 0.45]);
    }
    return lines.build();
  };

  function rebuildMeshes(gl: WebGL2RenderingContext, dynamic: GpuMesh[]): void {
    for (const mesh of dynamic.splice(0)) mesh.dispose();
    dynamic.push(createGpuMesh(gl, guideLines()));
    for (const info of paths) {
      dynamic.push(
        createGpuMesh(
          gl,
          createTube(info.trace, info.id === 'slerp' ? 0.026 : 0.018, rgb(COLORS[info.id]), 5),
        ),
      );
    }
    meshesStale = false;
  }

  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'Um avião no centro de uma esfera; as curvas coloridas são os caminhos do nariz de A até B, um por sequência de Euler, e a curva preta é o do slerp.',
        en: 'An airplane at the centre of a sphere; the coloured curves are the nose’s paths from A to B, one per Euler sequence, and the black curve is slerp’s.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          plane: createGpuMesh(gl, createAirplane()),
          sphere: createGpuMesh(gl, createWireSphere(RADIUS, [0.78, 0.77, 0.74], 12, 5)),
          endDot: createGpuMesh(gl, createSphere(0.05, [0.15, 0.15, 0.15], 10, 6)),
          // In the airplane's own coordinates, drawn at its scale: from the nose tip to the sphere.
          pointer: createGpuMesh(
            gl,
            createTube(
              [NOSE_TIP, 0, 0, RADIUS / PLANE_SCALE, 0, 0],
              0.012 / PLANE_SCALE,
              [0.96, 0.52, 0.12],
              6,
            ),
          ),
          dots: Object.fromEntries(
            PATH_IDS.map((id) => [
              id,
              createGpuMesh(gl, createSphere(0.055, rgb(COLORS[id]), 10, 6)),
            ]),
          ) as Record<PathId, GpuMesh>,
          dynamic: [] as GpuMesh[],
        }),
        (gl, r, _frame: FrameInfo, viewProjection: mat4) => {
          clearStage(gl);
          const { renderer, plane, sphere, endDot, pointer, dynamic } = r;
          if (meshesStale || dynamic.length === 0) rebuildMeshes(gl, dynamic);
          renderer.begin(viewProjection, { ambient: 0.55 });
          renderer.draw(sphere);
          for (const mesh of dynamic) renderer.draw(mesh);
          const first = paths[0]?.trace;
          if (first) {
            const last = 3 * (TRACE_POINTS - 1);
            renderer.draw(
              endDot,
              [0, 0, 0, 1],
              [first[0] as number, first[1] as number, first[2] as number],
            );
            renderer.draw(
              endDot,
              [0, 0, 0, 1],
              [first[last] as number, first[last + 1] as number, first[last + 2] as number],
            );
          }
          for (const info of paths) {
            info.path(at, values.t);
            const p = noseOf(at);
            renderer.draw(
              r.dots[info.id],
              [0, 0, 0, 1],
              [p[0] * RADIUS, p[1] * RADIUS, p[2] * RADIUS],
            );
          }
          renderer.begin(viewProjection);
          followed().path(pose, values.t);
          renderer.draw(plane, pose, [0, 0, 0], PLANE_SCALE);
          renderer.draw(pointer, pose, [0, 0, 0], PLANE_SCALE);
        },
      ),
      { ...START_CAMERA, distance: 6.9, target: [0, 0, 0] },
    ),
  );

  const followed = (): PathInfo =>
    paths.find((p) => p.id === values.follow) ?? (paths[0] as PathInfo);

  function updateLabels(): void {
    const point = (trace: Float64Array, index: number, push: number): Vec3 => [
      (trace[3 * index] as number) * push,
      (trace[3 * index + 1] as number) * push,
      (trace[3 * index + 2] as number) * push,
    ];
    const labels: StageLabel[] = [];
    const first = paths[0]?.trace;
    if (first) {
      labels.push({ text: 'A', className: 'end-label', at: () => point(first, 0, 1.12) });
      labels.push({
        text: 'B',
        className: 'end-label',
        at: () => point(first, TRACE_POINTS - 1, 1.12),
      });
    }
    if (slerpAngle > 1e-9)
      labels.push({
        text: 'n',
        className: 'end-label faint',
        at: () => scale([axis[0] as number, axis[1] as number, axis[2] as number], RADIUS * 1.42),
      });
    labels.push(
      ...axisLabels(RADIUS * 1.15).map((label) => ({
        ...label,
        className: `${label.className} faint`,
      })),
    );
    // Each path's name where it strays farthest from slerp's (at the middle if it never does),
    // just outside the sphere; names that would land on one another become one label, "A = B".
    const slerpTrace = paths[0]?.trace;
    const middle = (TRACE_POINTS - 1) / 2;
    const groups: { ids: PathId[]; at: Vec3 }[] = [];
    for (const info of paths) {
      let index = middle;
      let farthest = 0;
      for (let k = 0; slerpTrace && k < TRACE_POINTS; k++) {
        const gap = Math.hypot(
          (info.trace[3 * k] as number) - (slerpTrace[3 * k] as number),
          (info.trace[3 * k + 1] as number) - (slerpTrace[3 * k + 1] as number),
          (info.trace[3 * k + 2] as number) - (slerpTrace[3 * k + 2] as number),
        );
        if (gap > farthest) [farthest, index] = [gap, k];
      }
      if (farthest < 0.05) index = middle;
      const at = point(info.trace, index, 1.15);
      const near = groups.find((g) => Math.hypot(...sub(g.at, at)) < 0.15);
      if (near) near.ids.push(info.id);
      else groups.push({ ids: [info.id], at });
    }
    for (const { ids, at } of groups) {
      const first = ids[0] as PathId;
      labels.push({
        text: ids.join(' = '),
        className: 'path-label',
        color: ids.length === 1 ? COLORS[first] : '#1d2126',
        at: () => at,
      });
    }
    stage?.setLabels(labels);
  }

  // Controls: the two orientations, presets, the sequences, the wrapping, t.
  const pair = orientationPairFor(demo, {
    a: { pt: 'Orientação A (guinada, arfagem, rolagem)', en: 'Orientation A (yaw, pitch, roll)' },
    b: { pt: 'Orientação B (guinada, arfagem, rolagem)', en: 'Orientation B (yaw, pitch, roll)' },
  });
  const swap = actionButton({ pt: 'Trocar A ↔ B', en: 'Swap A ↔ B' }, () => pair.swap());
  let seed = Date.now() >>> 0;
  const randomAngles = (): YawPitchRoll => {
    seed = (seed + 0x9e3779b9) >>> 0;
    const q = randomUnitQuat(new Float64Array(4), seededRandom(seed));
    const e = eulerFromQuat(new Float64Array(3), q, 'ZYX');
    // Whole degrees, so the link stays short and the sliders show round numbers.
    const whole = (i: number) => degToRad(Math.round(((e[i] as number) * 180) / Math.PI));
    return [whole(0), whole(1), whole(2)];
  };
  const random = actionButton({ pt: 'A e B ao acaso', en: 'Random A and B' }, () =>
    pair.set(randomAngles(), randomAngles()),
  );
  const presetButtons = PRESETS.map((preset) =>
    actionButton(preset.label, () => {
      if (stage) Object.assign(stage.camera, preset.camera ?? START_CAMERA);
      pair.set(preset.a, preset.b);
    }),
  );

  const sequenceBoxes = SEQUENCES.map((seq) => {
    const input = h('input', { type: 'checkbox', value: seq });
    const show = (seqs: readonly Sequence[]) => (input.checked = seqs.includes(seq));
    show(values.seqs);
    input.addEventListener('change', () =>
      demo.set({
        seqs: SEQUENCES.filter((s) => (s === seq ? input.checked : values.seqs.includes(s))),
      }),
    );
    demo.bind('seqs', { set: show, dispose() {} });
    return h(
      'label',
      { className: 'path-toggle' },
      input,
      h('span', {
        className: 'path-swatch',
        style: `background:${COLORS[seq]}`,
        'aria-hidden': 'true',
      }),
      seq,
    );
  });
  const wrap = choiceFor(
    demo,
    'wrap',
    { pt: 'Ângulos que passam de ±180°', en: 'Angles that pass ±180°' },
    [
      {
        value: 'short',
        label: {
          pt: 'cada ângulo vai pelo lado mais curto',
          en: 'each angle goes the shorter way round',
        },
      },
      {
        value: 'raw',
        label: {
          pt: 'interpolar os números como estão',
          en: 'interpolate the numbers as they are',
        },
      },
    ],
  );

  const player = parameterPlayerFor(demo, 't', {
    label: { pt: 'Parâmetro t (0 = A, 1 = B)', en: 'Parameter t (0 = A, 1 = B)' },
  });
  const follow = choiceFor(
    demo,
    'follow',
    { pt: 'O avião segue', en: 'The airplane follows' },
    PATH_IDS.map((id) => ({ value: id, label: pathName(id) })),
  );

  // Readouts: a table of the paths, what slerp does, the angles and quaternion at t.
  const tableBody = h('tbody', {});
  const headCells = [0, 1, 2, 3].map(() => h('th', { scope: 'col' }));
  const table = h(
    'table',
    { className: 'path-table' },
    h('thead', {}, h('tr', {}, ...headCells)),
    tableBody,
  );
  const slerpNote = h('p', { className: 'readout-line slerp-note' });
  const orderNote = h('p', { className: 'readout-caption' });

  // "; " between pt-BR numbers, whose decimal mark is the comma.
  const angleList = (a: ArrayLike<number>) =>
    Array.from(a, (x) => formatAngle(x)).join(getLanguage() === 'pt' ? '; ' : ', ');
  const quaternionText = (q: quat) => {
    const w = q[3] as number;
    // The sign of q is the path's own (q and −q turn alike); shown with q0 ≥ 0 to compare rows.
    const s = w < 0 ? -1 : 1;
    return formatTuple([s * w, s * (q[0] as number), s * (q[1] as number), s * (q[2] as number)]);
  };

  /** The rows that change with A, B and the sequences (lengths), rebuilt then. */
  let rowParts: { info: PathInfo; body: HTMLElement; detail: HTMLElement }[] = [];
  function renderTable(): void {
    const texts: Bilingual[] = [
      { pt: 'Caminho', en: 'Path' },
      { pt: 'Giro total', en: 'Total turn' },
      { pt: '× slerp', en: '× slerp' },
      { pt: 'Nariz percorre', en: 'Nose travels' },
    ];
    headCells.forEach((cell, i) => (cell.textContent = t(texts[i] as Bilingual)));
    const slerp = paths[0] as PathInfo;
    rowParts = paths.map((info) => {
      const detail = h('td', { colspan: 4, className: 'path-detail' });
      const name = h(
        'th',
        { scope: 'row' },
        h('span', {
          className: 'path-swatch',
          style: `background:${COLORS[info.id]}`,
          'aria-hidden': 'true',
        }),
        t(pathName(info.id)),
      );
      const ratio = slerp.turned > 1e-9 ? info.turned / slerp.turned : 1;
      const body = h(
        'tbody',
        { className: 'path-row', 'data-path': info.id },
        h(
          'tr',
          {},
          name,
          h('td', {}, formatAngle(info.turned)),
          h('td', {}, `${formatNumber(ratio, 2)}×`),
          h('td', {}, formatAngle(info.noseTravel)),
        ),
        h('tr', {}, detail),
      );
      body.dataset.turned = info.turned.toFixed(6);
      body.dataset.noseTravel = info.noseTravel.toFixed(6);
      return { info, body, detail };
    });
    table.replaceChildren(table.tHead as HTMLElement, ...rowParts.map((r) => r.body));

    // Slerp: one fixed axis; its nose's circle is a great circle when the nose is perpendicular.
    const n = axis;
    const trace = tracePoint(slerp.path, [1, 0, 0], 257);
    const height =
      (n[0] as number) * (trace[0] as number) +
      (n[1] as number) * (trace[1] as number) +
      (n[2] as number) * (trace[2] as number);
    const slerpRow = rowParts[0]?.body;
    if (slerpRow) {
      slerpRow.dataset.planeDistance = planeDistance(trace, n, height).toExponential(2);
      slerpRow.dataset.originPlaneDistance = planeDistance(trace, n, 0).toExponential(2);
    }
    const between = Math.acos(Math.max(-1, Math.min(1, height)));
    const onAxis = 1 - Math.abs(height) < 1e-9;
    slerpNote.textContent =
      slerpAngle < 1e-9
        ? t({ pt: 'A e B são a mesma orientação.', en: 'A and B are the same orientation.' })
        : onAxis
          ? t(
              {
                pt: 'O slerp gira {angle} em torno de um só eixo fixo, e o nariz está sobre esse eixo: ele fica parado enquanto o avião gira em volta dele.',
                en: 'Slerp turns {angle} about one fixed axis, and the nose lies on that axis: it stays put while the airplane turns about it.',
              },
              { angle: formatAngle(slerpAngle) },
            )
          : t(
              {
                pt: 'O slerp gira {angle} em torno de um só eixo fixo n = ({x}; {y}; {z}). O nariz faz {phi} com n, então percorre um arco de círculo em torno de n{great}.',
                en: 'Slerp turns {angle} about one fixed axis n = ({x}, {y}, {z}). The nose makes {phi} with n, so it moves along an arc of a circle about n{great}.',
              },
              {
                angle: formatAngle(slerpAngle),
                x: formatNumber(n[0] as number, 3),
                y: formatNumber(n[1] as number, 3),
                z: formatNumber(n[2] as number, 3),
                phi: formatAngle(between),
                great:
                  Math.abs(height) < 1e-6
                    ? t({
                        pt: ': um grande círculo da esfera',
                        en: ': a great circle of the sphere',
                      })
                    : t({
                        pt: ' (um grande círculo só se esse ângulo fosse 90°)',
                        en: ' (a great circle only if that angle were 90°)',
                      }),
              },
            );
    orderNote.textContent = t({
      pt: 'Ângulos na ordem das letras da sequência; q = (q0; q1; q2; q3), o escalar primeiro, como na aula. “Giro total” soma os ângulos de cada passo do caminho; nenhum caminho de A a B gira menos que o slerp.',
      en: 'Angles in the order of the sequence’s letters; q = (q0, q1, q2, q3), scalar first, as in the lecture. “Total turn” adds up the angle of every step along the path; no path from A to B turns less than slerp.',
    });
  }

  /** The parts that change with t: the dots, the airplane, each row's angles and quaternion. */
  function renderMoving(speak: boolean): void {
    const angles = new Float64Array(3);
    for (const { info, body, detail } of rowParts) {
      info.path(at, values.t);
      const p = noseOf(at);
      body.dataset.nose = Array.from(p, (c) => c.toFixed(6)).join(',');
      body.classList.toggle('followed', info.id === values.follow);
      detail.replaceChildren(
        info.lerp
          ? h(
              'span',
              { className: 'path-angles' },
              `${info.id} = ${angleList(eulerAnglesAt(angles, info.lerp, values.t))}`,
            )
          : '',
        h('span', { className: 'path-quaternion' }, `q = ${quaternionText(at)}`),
      );
      if (info.lerp && info.lock < NEAR_LOCK)
        detail.append(
          h(
            'span',
            { className: 'lock-warning' },
            t(
              {
                pt: '⚠ Passa perto do travamento: distância {d} (0 = travado, 1 = longe).',
                en: '⚠ Passes near gimbal lock: distance {d} (0 = locked, 1 = far).',
              },
              { d: formatNumber(info.lock, 2) },
            ),
          ),
        );
    }
    if (speak) {
      context.announce(
        paths
          .map((info) =>
            t(
              {
                pt: '{name}: giro total {turn}, nariz {nose}',
                en: '{name}: total turn {turn}, nose {nose}',
              },
              {
                name: t(pathName(info.id)),
                turn: formatAngle(info.turned),
                nose: formatAngle(info.noseTravel),
              },
            ),
          )
          .join('; ') + `. t = ${formatNumber(values.t, 3)}.`,
      );
    }
  }

  context.controls.append(
    pair.a.element,
    pair.b.element,
    h('div', { className: 'button-row' }, swap, random),
    h(
      'fieldset',
      { className: 'presets' },
      legend({ pt: 'Exemplos', en: 'Examples' }),
      h('div', { className: 'button-row' }, ...presetButtons),
    ),
    h(
      'fieldset',
      { className: 'path-toggles' },
      legend({ pt: 'Sequências de Euler (intrínsecas)', en: 'Euler sequences (intrinsic)' }),
      h('div', { className: 'path-toggle-grid' }, ...sequenceBoxes),
      wrap.element,
    ),
    fieldset({ pt: 'De A até B', en: 'From A to B' }, player.element, follow.element),
  );
  context.readouts.append(
    heading({ pt: 'Os caminhos de A até B', en: 'The paths from A to B' }),
    table,
    orderNote,
    slerpNote,
    paragraph(
      {
        pt: 'O nariz sozinho pode andar menos num caminho de Euler (quando o giro vai para a rolagem em torno do próprio nariz); o giro total, não.',
        en: 'The nose alone may travel less on an Euler path (when the turning goes into rolling about the nose itself); the total turn cannot.',
      },
      'readout-caption',
    ),
  );

  return {
    render({ cause, settled, changed }) {
      const pathsMoved = [...changed].some((key) => key !== 't' && key !== 'follow');
      if (pathsMoved) {
        computePaths();
        updateLabels();
      }
      if (pathsMoved || cause === 'preferences') renderTable();
      renderMoving(settled && cause !== 'preferences');
    },
  };
});

/** The unit nose direction of a unit quaternion: the rotation matrix's first column, +X's image. */
function noseOf(q: quat): Vec3 {
  const x = q[0] as number,
    y = q[1] as number,
    z = q[2] as number,
    w = q[3] as number;
  return [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)];
}
