/**
 * The hypersphere view: S³, the unit quaternions, drawn in 3D by stereographic projection from −1
 * (`stereographicProjection`), beside the model turned by the orientation being followed. Used by
 * the slides "Hiperesferas" and "Interpolação de quatérnios".
 *
 * What the picture shows and how to read it: the identity 1 sits at the origin; the quaternions
 * ±i, ±j, ±k (the 180° turns about X, Y, Z) sit at distance 1 on the axes; the great sphere w = 0 (all
 * 180° turns) is the unit sphere; the great spheres x = 0, y = 0, z = 0 pass through 1 and −1 and
 * project to the coordinate planes; −1 itself goes to infinity. Whatever approaches −1 flies off,
 * so everything is clipped to a ball of `CLIP_RADIUS`: arcs end on its surface with an arrow
 * pointing on toward −1, and a point beyond it is drawn on the surface, its label saying so.
 *
 * One canvas (one WebGL context) holds both: the S³ picture on the left part, the model on the
 * right part, both seen from the same orbiting camera direction. The stage's view-projection is
 * the left part's, so the labels and anything that picks points follow the picture.
 */
import { degToRad } from '../../math/angle';
import { mat4, type ReadonlyQuat, type ReadonlyVec3 } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import {
  createAirplane,
  createArrow,
  createAxisLines,
  createTube,
  MeshBuilder,
  type Color,
  type Vec3,
} from '../../gl/geometry';
import { lookAtPerspective, MeshRenderer } from '../../gl/renderer';
import type { FrameInfo } from '../../gl/frame';
import { clipToBall, projectGreatArc } from '../../math/hypersphere';
import {
  greatCircleRotation,
  STEREOGRAPHIC_INFINITY,
  stereographicProjection,
} from '../../math/sphere';
import type { DemoScope } from '../demo/runtime';
import type { Schema } from '../demo/url-state';
import { h } from '../shell/dom';
import { fieldset } from '../shell/localized';
import { formatNumber, formatScientific, formatTuple } from '../format/format';
import { onPreferencesChange } from '../shell/preferences';
import { AXIS_ARROW, drawTranslucent, GlassSphere, Marker } from './sphere-scene';
import { spreadLabels } from './label-sides';
import { clearStage, createStage, type Stage, type StageLabel } from './stage';
import { t, type Bilingual } from '../shell/strings';
import { Toggle } from '../widgets/controls';

/** The reference great spheres: w = 0 and the three through 1 (x = 0, y = 0, z = 0). */
export const GREAT_SPHERES = ['w', 'x', 'y', 'z'] as const;
export type GreatSphere = (typeof GREAT_SPHERES)[number];

/** How they are named in controls: the equation and the units it contains. */
export const GREAT_SPHERE_NAMES: Record<GreatSphere, Bilingual> = {
  w: {
    pt: 'w = 0: os giros de 180° (i, j, k), a esfera unitária',
    en: 'w = 0: the 180° turns (i, j, k), the unit sphere',
  },
  x: {
    pt: 'x = 0: por 1, j, k e −1, o plano YZ',
    en: 'x = 0: through 1, j, k and −1, the YZ plane',
  },
  y: {
    pt: 'y = 0: por 1, i, k e −1, o plano XZ',
    en: 'y = 0: through 1, i, k and −1, the XZ plane',
  },
  z: {
    pt: 'z = 0: por 1, i, j e −1, o plano XY',
    en: 'z = 0: through 1, i, j and −1, the XY plane',
  },
};

/** Past this distance from the origin (4D angle 2 atan 2 ≈ 127° from 1) the picture is cut. */
export const CLIP_RADIUS = 2;
/** The share of the canvas's width the S³ picture takes; the model stands in the rest. */
const PICTURE_SHARE = 0.66;

/** A point of S³ to mark. */
export interface S3Point {
  /** A unit quaternion. */
  readonly q: ReadonlyQuat;
  readonly label: string;
  /** CSS class of its label (its colour). */
  readonly className: string;
  readonly color: Color;
  /** Ball size (default 0.085). */
  readonly size?: number;
}

/** An arc of a great circle of S³: c(s) = cos s · start + sin s · tangent, s from `from` to `to`. */
export interface S3Arc {
  readonly start: ReadonlyQuat;
  readonly tangent: ReadonlyQuat;
  readonly from: number;
  readonly to: number;
  readonly color: Color;
  /** The tube's radius. */
  readonly width: number;
}

export interface S3Scene {
  readonly points: readonly S3Point[];
  readonly arcs: readonly S3Arc[];
  readonly spheres: readonly GreatSphere[];
}

export interface HypersphereViewOptions {
  readonly description: Bilingual;
  /** The model's orientation (unit). */
  readonly model: () => ReadonlyQuat;
  /** The caption over the model, e.g. "q(s)". */
  readonly caption: () => string;
  /** A unit axis drawn through the model, or null. */
  readonly axis?: () => ReadonlyVec3 | null;
}

const GREY: Color = [0.45, 0.47, 0.52];
const PLANE_TINTS: Record<'x' | 'y' | 'z', Color> = {
  x: [0.95, 0.55, 0.5],
  y: [0.5, 0.85, 0.55],
  z: [0.5, 0.65, 0.95],
};
const UNITS: readonly { label: string; at: Vec3 }[] = [
  { label: 'i', at: [1, 0, 0] },
  { label: 'j', at: [0, 1, 0] },
  { label: 'k', at: [0, 0, 1] },
  { label: '−i', at: [-1, 0, 0] },
  { label: '−j', at: [0, -1, 0] },
  { label: '−k', at: [0, 0, -1] },
];

export class HypersphereView {
  readonly stage: Stage | null;
  private scene: S3Scene = { points: [], arcs: [], spheres: [] };
  private renderer: MeshRenderer | undefined;
  private readonly glass = new GlassSphere(1);
  private readonly unitMarker = new Marker(GREY, 0.045);
  private markers = new Map<string, Marker>();
  private gl: WebGL2RenderingContext | null = null;
  private axes: GpuMesh | undefined;
  private modelAxes: GpuMesh | undefined;
  private airplane: GpuMesh | undefined;
  private cutArrow: GpuMesh | undefined;
  private axisArrow: GpuMesh | undefined;
  private planes = new Map<'x' | 'y' | 'z', GpuMesh>();
  private arcMeshes: GpuMesh[] = [];
  private arcKey = '';
  private cuts: [number, number, number][] = [];
  /** The labels of the scene's points: they move, and step aside of the others (label-sides.ts). */
  private pointLabels = new Set<StageLabel>();
  private readonly caption: HTMLElement;
  private readonly infinity: HTMLElement;
  private readonly picture = mat4.create();
  private readonly modelView = mat4.create();
  private readonly squeeze = mat4.create();
  private readonly turn = new Float64Array(4);
  private readonly unsubscribe: () => void;

  constructor(
    host: HTMLElement,
    private readonly options: HypersphereViewOptions,
  ) {
    this.stage = createStage(
      host,
      options.description,
      {
        setup: (gl) => this.setup(gl),
        draw: (gl, frame, viewProjection) => this.draw(gl, frame, viewProjection),
        teardown: () => this.teardown(),
      },
      { azimuth: degToRad(-30), elevation: degToRad(20), distance: 7.4, target: [0, 0, 0] },
    );
    if (this.stage)
      this.stage.onLabelsPlaced = (placed) =>
        spreadLabels(placed, (label) => this.pointLabels.has(label));
    this.caption = h('span', { className: 's3-model-caption' });
    this.infinity = h('span', { className: 's3-infinity-note' });
    const frame = this.stage?.canvas.parentElement;
    frame?.append(this.caption, this.infinity);
    this.unsubscribe = onPreferencesChange(() => this.relabel());
  }

  /** Shows a new scene: its points, arcs and reference spheres (arcs are rebuilt when they change). */
  show(scene: S3Scene): void {
    this.scene = scene;
    this.relabel();
    this.stage?.requestRender();
  }

  /** Redraws the model (its orientation is read at every frame). */
  refresh(): void {
    this.caption.textContent = this.options.caption();
    this.stage?.requestRender();
  }

  dispose(): void {
    this.unsubscribe();
    this.stage?.dispose();
  }

  private setup(gl: WebGL2RenderingContext): void {
    this.gl = gl;
    // After a lost context is restored, the cached markers and arcs hold dead GL objects: make
    // them again (their disposal is a no-op now).
    this.markers.clear();
    this.renderer = new MeshRenderer(gl);
    this.glass.setup(gl);
    this.unitMarker.setup(gl);
    this.axes = createGpuMesh(gl, createAxisLines(CLIP_RADIUS));
    this.modelAxes = createGpuMesh(gl, createAxisLines(0.95));
    this.airplane = createGpuMesh(gl, createAirplane());
    this.cutArrow = createGpuMesh(
      gl,
      createArrow(0.32, GREY, { shaftRadius: 0.018, headRadius: 0.055, headLength: 0.13 }),
    );
    this.axisArrow = createGpuMesh(
      gl,
      createArrow(2.1, AXIS_ARROW, { shaftRadius: 0.02, headRadius: 0.065, headLength: 0.22 }),
    );
    for (const name of ['x', 'y', 'z'] as const)
      this.planes.set(name, createGpuMesh(gl, createPlaneDisc(name, CLIP_RADIUS)));
    this.arcKey = '';
  }

  private teardown(): void {
    this.renderer?.dispose();
    this.glass.teardown();
    this.unitMarker.teardown();
    for (const marker of this.markers.values()) marker.teardown();
    this.markers.clear();
    for (const mesh of [this.axes, this.modelAxes, this.airplane, this.cutArrow, this.axisArrow])
      mesh?.dispose();
    for (const mesh of this.planes.values()) mesh.dispose();
    this.planes.clear();
    for (const mesh of this.arcMeshes) mesh.dispose();
    this.arcMeshes = [];
    this.gl = null;
  }

  /** The arcs' tubes, rebuilt only when an arc changed. */
  private rebuildArcs(gl: WebGL2RenderingContext): void {
    const key = this.scene.arcs
      .map((a) => [...a.start, ...a.tangent, a.from, a.to, a.width, ...a.color].join(','))
      .join(';');
    if (key === this.arcKey) return;
    this.arcKey = key;
    for (const mesh of this.arcMeshes) mesh.dispose();
    this.arcMeshes = [];
    const cuts: [number, number, number][] = [];
    for (const arc of this.scene.arcs) {
      const projected = projectGreatArc(arc.start, arc.tangent, arc.from, arc.to, CLIP_RADIUS);
      for (const piece of projected.pieces)
        this.arcMeshes.push(createGpuMesh(gl, createTube(piece, arc.width, arc.color, 6)));
      cuts.push(...projected.cuts);
    }
    // Arcs drawn over each other cut at the same places: one arrow each.
    this.cuts = cuts.filter(
      (c, i) =>
        cuts.findIndex((d) => Math.hypot(c[0] - d[0], c[1] - d[1], c[2] - d[2]) < 1e-3) === i,
    );
    this.relabel();
  }

  private markerFor(gl: WebGL2RenderingContext, point: S3Point): Marker {
    const key = `${point.color.join(',')}/${point.size ?? 0.085}`;
    let marker = this.markers.get(key);
    if (!marker) {
      marker = new Marker(point.color, point.size);
      marker.setup(gl);
      this.markers.set(key, marker);
    }
    return marker;
  }

  private draw(gl: WebGL2RenderingContext, frame: FrameInfo, viewProjection: mat4): void {
    const renderer = this.renderer;
    const stage = this.stage;
    if (!renderer || !stage || !this.axes || !this.airplane || !this.modelAxes) return;
    this.rebuildArcs(gl);
    const { width, height } = frame;
    const split = Math.round(width * PICTURE_SHARE);
    const camera = stage.camera;
    const eye = (distance: number): Vec3 => [
      distance * Math.cos(camera.elevation) * Math.cos(camera.azimuth),
      distance * Math.cos(camera.elevation) * Math.sin(camera.azimuth),
      distance * Math.sin(camera.elevation),
    ];
    // One clear of the whole buffer for both parts: on SwiftShader a clear limited by the scissor
    // costs 0.5–0.8 ms at 800×600 (a drawn clear), a whole one next to nothing (bench/README).
    clearStage(gl);
    gl.enable(gl.SCISSOR_TEST);

    // ——— The S³ picture, on the left part (drawn with the whole viewport, squeezed) ———
    gl.scissor(0, 0, split, height);
    lookAtPerspective(this.picture, eye(camera.distance), [0, 0, 0], split / height);
    // Clip x from [−1, 1] to the left part: x′ = s x − (1 − s) w, so labels placed with the
    // stage's matrix land on the picture too.
    const share = split / width;
    mat4.identity(this.squeeze);
    this.squeeze[0] = share;
    this.squeeze[12] = share - 1;
    mat4.multiply(this.picture, this.squeeze, this.picture);
    mat4.copy(viewProjection, this.picture);
    renderer.begin(this.picture);
    for (const unit of UNITS) this.unitMarker.draw(renderer, unit.at);
    this.unitMarker.draw(renderer, [0, 0, 0], 1.4);
    for (const mesh of this.arcMeshes) renderer.draw(mesh);
    for (const point of this.scene.points) {
      const at = this.clippedPosition(point.q);
      this.markerFor(gl, point).draw(renderer, at);
    }
    if (this.cutArrow)
      for (const cut of this.cuts) {
        greatCircleRotation(this.turn, [0, 0, 1], cut);
        renderer.draw(this.cutArrow, this.turn, cut);
      }
    renderer.begin(this.picture, { ambient: 0.6 });
    renderer.draw(this.axes);
    const spheres = this.scene.spheres;
    if (spheres.includes('w')) this.glass.drawGrid(renderer);
    for (const name of ['x', 'y', 'z'] as const) {
      const plane = this.planes.get(name);
      if (plane && spheres.includes(name))
        drawTranslucent(gl, 0.16, () => {
          gl.disable(gl.CULL_FACE);
          renderer.draw(plane);
          gl.enable(gl.CULL_FACE);
        });
    }
    if (spheres.includes('w')) this.glass.drawShell(gl, renderer, 0.18);

    // ——— The model, on the right part, seen from the same direction ———
    const modelWidth = width - split;
    gl.scissor(split, 0, modelWidth, height);
    gl.viewport(split, 0, modelWidth, height);
    const modelDistance = 5.2 * Math.max(1, (0.5 * height) / Math.max(1, modelWidth));
    lookAtPerspective(this.modelView, eye(modelDistance), [0, 0, 0], modelWidth / height);
    renderer.begin(this.modelView);
    renderer.draw(this.airplane, this.options.model(), [0, 0, 0], 0.6);
    const axis = this.options.axis?.();
    if (axis && this.axisArrow) {
      greatCircleRotation(this.turn, [0, 0, 1], axis);
      renderer.draw(this.axisArrow, this.turn, [-1.05 * axis[0], -1.05 * axis[1], -1.05 * axis[2]]);
    }
    renderer.begin(this.modelView, { ambient: 0.6 });
    renderer.draw(this.modelAxes);
    gl.viewport(0, 0, width, height);

    // The rule between the two parts, one CSS pixel wide (a clear this narrow costs nothing).
    gl.scissor(split, 0, Math.max(1, Math.round(frame.pixelRatio)), height);
    gl.clearColor(0.8, 0.79, 0.76, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.disable(gl.SCISSOR_TEST);
  }

  /** Where a point is drawn: its projection, pulled in to the clipping ball when beyond it. */
  private clippedPosition(q: ReadonlyQuat): [number, number, number] {
    const at: [number, number, number] = [0, 0, 0];
    stereographicProjection(at, q);
    clipToBall(at, at, CLIP_RADIUS);
    return at;
  }

  private relabel(): void {
    const points = new Set<StageLabel>();
    const labels: StageLabel[] = [
      { text: '1', className: 's3-unit', at: () => [0, 0, 0] },
      ...UNITS.map((unit) => ({ text: unit.label, className: 's3-unit', at: () => unit.at })),
      ...this.cuts.map((cut) => ({
        text: t({ pt: '→ −1', en: '→ −1' }),
        className: 's3-cut faint',
        at: (): Vec3 => [cut[0] * 1.16, cut[1] * 1.16, cut[2] * 1.16],
      })),
      ...this.scene.points.map((point) => {
        const at = new Float64Array(3);
        stereographicProjection(at, point.q);
        const distance = Math.hypot(at[0] as number, at[1] as number, at[2] as number);
        const text =
          distance >= STEREOGRAPHIC_INFINITY
            ? t({ pt: '{name} (no infinito)', en: '{name} (at infinity)' }, { name: point.label })
            : distance > CLIP_RADIUS
              ? t(
                  { pt: '{name} (longe: {distance})', en: '{name} (far: {distance})' },
                  { name: point.label, distance: formatLength(distance) },
                )
              : point.label;
        const label = { text, className: point.className, at: () => this.clippedPosition(point.q) };
        points.add(label);
        return label;
      }),
      ...(['x', 'y', 'z'] as const)
        .filter((name) => this.scene.spheres.includes(name))
        .map((name) => ({
          text: `${name} = 0`,
          className: 's3-sphere-name faint',
          at: (): Vec3 => planeLabelAt(name),
        })),
    ];
    if (this.scene.spheres.includes('w'))
      labels.push({
        text: 'w = 0',
        className: 's3-sphere-name faint',
        at: () => [-0.5, -0.62, 0.72],
      });
    this.pointLabels = points;
    this.stage?.setLabels(labels);
    this.infinity.textContent = t({
      pt: '−1 fica no infinito: o que se aproxima dele sai do desenho (→ −1).',
      en: '−1 lies at infinity: what comes near it leaves the picture (→ −1).',
    });
    this.caption.textContent = this.options.caption();
  }
}

/** A label spot on each coordinate plane, near the clipping ball's rim, apart from the others. */
function planeLabelAt(name: 'x' | 'y' | 'z'): Vec3 {
  const r = CLIP_RADIUS * 0.78;
  if (name === 'x') return [0, -r * 0.7, r * 0.7];
  if (name === 'y') return [r * 0.7, 0, -r * 0.7];
  return [-r * 0.7, r * 0.7, 0];
}

/**
 * The coordinate plane {name} = 0 as a flat disc of `radius` (the projection of the great sphere
 * through 1 and −1 without that unit), tinted by the axis it is perpendicular to, with its rim.
 */
function createPlaneDisc(name: 'x' | 'y' | 'z', radius: number) {
  const builder = new MeshBuilder();
  const segments = 48;
  const axis = name === 'x' ? 0 : name === 'y' ? 1 : 2;
  const point = (angle: number): Vec3 => {
    const c = radius * Math.cos(angle),
      s = radius * Math.sin(angle);
    if (axis === 0) return [0, c, s];
    if (axis === 1) return [s, 0, c];
    return [c, s, 0];
  };
  const rim: Vec3[] = [];
  for (let k = 0; k < segments; k++) rim.push(point((2 * Math.PI * k) / segments));
  builder.polygon(rim, PLANE_TINTS[name]);
  return builder.build();
}

/** How far from the origin q projects (finite even for −1: see `stereographicProjection`). */
export function projectedDistance(q: ReadonlyQuat): number {
  const at = new Float64Array(3);
  stereographicProjection(at, q);
  return Math.hypot(at[0] as number, at[1] as number, at[2] as number);
}

/**
 * The switches for the reference great spheres, one toggle each, in a fieldset. `get` reads the
 * spheres shown; `set` receives the new list (in `GREAT_SPHERES` order).
 */
export class GreatSphereToggles {
  readonly element: HTMLFieldSetElement;
  private readonly toggles: { name: GreatSphere; toggle: Toggle }[];

  constructor(
    private readonly get: () => readonly GreatSphere[],
    set: (spheres: GreatSphere[]) => void,
  ) {
    this.toggles = GREAT_SPHERES.map((name) => ({
      name,
      toggle: new Toggle(GREAT_SPHERE_NAMES[name], get().includes(name), (pressed) =>
        set(GREAT_SPHERES.filter((other) => (other === name ? pressed : get().includes(other)))),
      ),
    }));
    this.element = fieldset(
      { pt: 'Grandes esferas de referência', en: 'Reference great spheres' },
      h(
        'div',
        { className: 'button-row s3-sphere-toggles' },
        ...this.toggles.map((x) => x.toggle.element),
      ),
    );
  }

  /** Shows the spheres `get` gives now (after the state changed elsewhere). */
  sync(): void {
    this.set(this.get());
  }

  /** Shows `spheres` pressed and the others not, without calling `set`. */
  set(spheres: readonly GreatSphere[]): void {
    for (const { name, toggle } of this.toggles) toggle.set(spheres.includes(name));
  }

  dispose(): void {
    for (const { toggle } of this.toggles) toggle.dispose();
  }
}

/** The GreatSphereToggles for one of a demo's keys (a subset of GREAT_SPHERES), bound to it. */
export function greatSphereTogglesFor<S extends Schema>(
  demo: DemoScope<S>,
  key: keyof S & string,
): GreatSphereToggles {
  const shown = () => (demo.values as Record<string, unknown>)[key] as readonly GreatSphere[];
  return demo.control(
    key,
    (_value, input) =>
      new GreatSphereToggles(shown, input as unknown as (spheres: GreatSphere[]) => void),
  );
}

/** A projected distance: plain up to 10⁴, then in powers of ten (points very near −1). */
function formatLength(distance: number): string {
  return distance < 1e4 ? formatNumber(distance, 1) : formatScientific(distance, 1);
}

/**
 * The projection P(q) as a readout: "(x; y; z)", in powers of ten when q is very near −1, and "∞"
 * for −1 itself (it has no image).
 */
export function formatProjection(projected: ArrayLike<number>): string {
  const x = projected[0] as number,
    y = projected[1] as number,
    z = projected[2] as number;
  const distance = Math.sqrt(x * x + y * y + z * z);
  if (distance >= STEREOGRAPHIC_INFINITY)
    return t({ pt: '∞ (−1 não tem imagem)', en: '∞ (−1 has no image)' });
  if (distance < 1e4) return formatTuple(projected, 3);
  return `(${[x, y, z].map((c) => formatScientific(c, 2)).join(t({ pt: '; ', en: ', ' }))})`;
}
