/**
 * Points on a sphere the reader moves: by dragging them on the stage (a ray from the pointer
 * through the scene meets the sphere) or, from the keyboard, with a longitude and a latitude
 * slider each. Used where the lesson picks directions on a sphere: P and P′ of the great-circle
 * rotation, the axes of rotation quaternions.
 *
 * A drag that starts on a point moves that point and nothing else; a drag anywhere else still
 * orbits the camera (the stage's own drag).
 */
import { mat4, vec4, type ReadonlyVec3 } from 'gl-matrix';
import {
  intersectRaySphere,
  longitudeLatitudeFromPoint,
  pointFromLongitudeLatitude,
} from '../../math/sphere';
import { degToRad } from '../../math/angle';
import type { DemoScope, NumberKey } from '../demo/runtime';
import type { Schema, Values } from '../demo/url-state';
import { h } from '../shell/dom';
import { legend } from '../shell/localized';
import type { Stage } from '../scene/stage';
import type { Bilingual } from '../shell/strings';
import { AngleSlider } from '../widgets/angle-slider';

/** A point the picker can move. */
export interface SphereHandle {
  /** Where the point is now: a unit direction (the picker scales it by the sphere's radius). */
  direction(): ReadonlyVec3;
  /** Moves the point to a unit direction (during a drag, at every pointer move). */
  move(direction: ReadonlyVec3): void;
}

/** How close (CSS pixels) a press must land to a point to grab it: fingers are wider than mice. */
const GRAB_MOUSE = 18;
const GRAB_TOUCH = 30;

/** Dragging points on a sphere of `radius` about the origin of the stage's scene. */
export class SpherePicker {
  private drag: { handle: SphereHandle; id: number; side: 'front' | 'back' } | null = null;
  private readonly frame: HTMLElement;
  private readonly inverse = mat4.create();
  private readonly near = vec4.create();
  private readonly far = vec4.create();
  private readonly hit = new Float64Array(3);
  private readonly unit = new Float64Array(3);

  /** `onEnd` runs when a drag ends (to save the state once, not at every move). */
  constructor(
    private readonly stage: Stage,
    private readonly radius: number,
    private readonly handles: readonly SphereHandle[],
    private readonly onEnd: () => void = () => {},
  ) {
    this.frame = stage.canvas.parentElement ?? stage.canvas;
    // Capture phase on the canvas's parent: a press on a point never reaches the camera's drag.
    this.frame.addEventListener('pointerdown', this.onDown, { capture: true });
    stage.canvas.addEventListener('pointermove', this.onMove);
    stage.canvas.addEventListener('pointerup', this.onUp);
    stage.canvas.addEventListener('pointercancel', this.onUp);
  }

  dispose(): void {
    this.frame.removeEventListener('pointerdown', this.onDown, { capture: true });
    this.stage.canvas.removeEventListener('pointermove', this.onMove);
    this.stage.canvas.removeEventListener('pointerup', this.onUp);
    this.stage.canvas.removeEventListener('pointercancel', this.onUp);
  }

  /** Where a handle's point is on the canvas, in CSS pixels, or null when behind the camera. */
  screenPosition(handle: SphereHandle): [number, number] | null {
    const d = handle.direction();
    const m = this.stage.viewProjection;
    const r = this.radius;
    const clip = [0, 1, 2, 3].map(
      (i) =>
        (m[i] as number) * d[0] * r +
        (m[4 + i] as number) * d[1] * r +
        (m[8 + i] as number) * d[2] * r +
        (m[12 + i] as number),
    ) as [number, number, number, number];
    if (clip[3] <= 0) return null;
    const canvas = this.stage.canvas;
    return [
      ((clip[0] / clip[3] + 1) / 2) * canvas.clientWidth,
      ((1 - clip[1] / clip[3]) / 2) * canvas.clientHeight,
    ];
  }

  private readonly onDown = (event: PointerEvent) => {
    if (event.button !== 0 || event.target !== this.stage.canvas) return;
    const rect = this.stage.canvas.getBoundingClientRect();
    const x = event.clientX - rect.left,
      y = event.clientY - rect.top;
    const reach = event.pointerType === 'touch' ? GRAB_TOUCH : GRAB_MOUSE;
    let best: SphereHandle | null = null;
    let bestDistance = reach;
    for (const handle of this.handles) {
      const at = this.screenPosition(handle);
      if (!at) continue;
      const distance = Math.hypot(at[0] - x, at[1] - y);
      if (distance <= bestDistance) {
        best = handle;
        bestDistance = distance;
      }
    }
    if (!best) return;
    event.stopPropagation();
    event.preventDefault();
    this.stage.canvas.setPointerCapture(event.pointerId);
    // A point on the far side (seen through the sphere) keeps to the far side while dragged.
    const d = best.direction();
    this.pick(event, 'front');
    const front = dot(this.unit, d);
    this.pick(event, 'back');
    const back = dot(this.unit, d);
    this.drag = { handle: best, id: event.pointerId, side: back > front ? 'back' : 'front' };
  };

  private readonly onMove = (event: PointerEvent) => {
    if (!this.drag || event.pointerId !== this.drag.id) return;
    this.pick(event, this.drag.side);
    this.drag.handle.move(this.unit);
  };

  private readonly onUp = (event: PointerEvent) => {
    if (!this.drag || event.pointerId !== this.drag.id) return;
    this.drag = null;
    this.onEnd();
  };

  /**
   * The sphere's point under the pointer (its unit direction in `this.unit`); false when the ray
   * misses and the rim point nearest it was taken instead.
   */
  private pick(event: PointerEvent, side: 'front' | 'back'): boolean {
    const rect = this.stage.canvas.getBoundingClientRect();
    const x = ((event.clientX - rect.left) / rect.width) * 2 - 1;
    const y = 1 - ((event.clientY - rect.top) / rect.height) * 2;
    if (!mat4.invert(this.inverse, this.stage.viewProjection)) return false;
    vec4.transformMat4(this.near, [x, y, -1, 1], this.inverse);
    vec4.transformMat4(this.far, [x, y, 1, 1], this.inverse);
    const nw = this.near[3] as number,
      fw = this.far[3] as number;
    const origin = [this.near[0] / nw, this.near[1] / nw, this.near[2] / nw] as const;
    const toward = [
      this.far[0] / fw - origin[0],
      this.far[1] / fw - origin[1],
      this.far[2] / fw - origin[2],
    ] as const;
    const inside = intersectRaySphere(this.hit, origin, toward, this.radius, side);
    const length = Math.hypot(this.hit[0] as number, this.hit[1] as number, this.hit[2] as number);
    for (let i = 0; i < 3; i++) this.unit[i] = (this.hit[i] as number) / (length || 1);
    return inside;
  }
}

function dot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return (
    (a[0] as number) * (b[0] as number) +
    (a[1] as number) * (b[1] as number) +
    (a[2] as number) * (b[2] as number)
  );
}

/**
 * A point on the unit sphere as two angles, longitude (about Z, from X toward Y) and latitude
 * (up toward Z): the keyboard's and the typist's way to move it, in the reader's units.
 */
export class SpherePointSliders {
  readonly element: HTMLFieldSetElement;
  private readonly longitude: AngleSlider;
  private readonly latitude: AngleSlider;
  private readonly angles: [number, number] = [0, 0];

  /**
   * `name` prefixes the sliders' labels ("P: longitude"); `title`, the group's legend, defaults to
   * the name. `extra` elements (an angle slider) go at the end of the group.
   */
  constructor(
    name: Bilingual,
    longitudeInRadians: number,
    latitudeInRadians: number,
    onInput: (longitudeInRadians: number, latitudeInRadians: number) => void,
    { title = name, extra = [] }: { title?: Bilingual; extra?: readonly HTMLElement[] } = {},
  ) {
    this.longitude = new AngleSlider({
      label: { pt: `${name.pt}: longitude`, en: `${name.en}: longitude` },
      minRadians: -Math.PI,
      maxRadians: Math.PI,
      valueRadians: longitudeInRadians,
      onInput: (value) => onInput(value, this.latitude.radians),
    });
    this.latitude = new AngleSlider({
      label: { pt: `${name.pt}: latitude`, en: `${name.en}: latitude` },
      minRadians: -Math.PI / 2,
      maxRadians: Math.PI / 2,
      valueRadians: latitudeInRadians,
      onInput: (value) => onInput(this.longitude.radians, value),
    });
    this.element = h(
      'fieldset',
      { className: 'sphere-point' },
      legend(title),
      this.longitude.element,
      this.latitude.element,
      ...extra,
    );
  }

  /** Shows a direction (after a drag): its longitude and latitude, without calling onInput. */
  show(direction: ReadonlyVec3): void {
    longitudeLatitudeFromPoint(this.angles, direction);
    this.set(this.angles[0], this.angles[1]);
  }

  /** Shows the two angles without calling onInput. */
  set(longitudeInRadians: number, latitudeInRadians: number): void {
    this.longitude.set(longitudeInRadians);
    this.latitude.set(latitudeInRadians);
  }

  dispose(): void {
    this.longitude.dispose();
    this.latitude.dispose();
  }
}

/** The unit direction at a longitude and latitude (radians), as a plain tuple. */
export function directionAt(
  longitudeInRadians: number,
  latitudeInRadians: number,
): [number, number, number] {
  const out: [number, number, number] = [0, 0, 0];
  pointFromLongitudeLatitude(out, longitudeInRadians, latitudeInRadians);
  return out;
}

/** A demo's longitude and latitude keys for one point. */
type LongitudeLatitudeKeys<S extends Schema> = readonly [NumberKey<S>, NumberKey<S>];

/**
 * SpherePointSliders for a point held in two of a demo's keys (longitude, latitude), bound to
 * both: they start at the keys' values, set them, and show them when they change elsewhere.
 */
export function spherePointFor<S extends Schema>(
  demo: DemoScope<S>,
  [longitude, latitude]: LongitudeLatitudeKeys<S>,
  name: Bilingual,
  options?: { title?: Bilingual; extra?: readonly HTMLElement[] },
): SpherePointSliders {
  const values = demo.values as Record<string, number>;
  const point: SpherePointSliders = demo.own(
    new SpherePointSliders(
      name,
      values[longitude] as number,
      values[latitude] as number,
      (lon, lat) =>
        demo.set({ [longitude]: lon, [latitude]: lat } as Partial<Values<S>>, { from: both }),
      options,
    ),
  );
  // One binding for both keys: it shows the two values, whichever of them changed.
  const both = {
    set: () => point.set(values[longitude] as number, values[latitude] as number),
    dispose: () => {},
  };
  demo.bind(longitude, both);
  demo.bind(latitude, both);
  return point;
}

/** A dragged point's angles, rounded to 0.1° so that a copied link gives the same numbers. */
const tenth = (radians: number) => degToRad(Math.round((radians * 1800) / Math.PI) / 10);

/**
 * A SpherePicker on `stage` (null without one) for points held in a demo's longitude and latitude
 * keys, drawn where `direction` says: a drag sets the keys (to 0.1°) as it moves, and settles them
 * when it ends.
 */
export function spherePickerFor<S extends Schema>(
  demo: DemoScope<S>,
  stage: Stage | null,
  radius: number,
  points: readonly { keys: LongitudeLatitudeKeys<S>; direction: () => ReadonlyVec3 }[],
): SpherePicker | null {
  if (!stage) return null;
  const angles: [number, number] = [0, 0];
  const handles = points.map(({ keys: [longitude, latitude], direction }) => ({
    direction,
    move: (d: ReadonlyVec3) => {
      longitudeLatitudeFromPoint(angles, d);
      demo.set(
        { [longitude]: tenth(angles[0]), [latitude]: tenth(angles[1]) } as Partial<Values<S>>,
        {
          settled: false,
        },
      );
    },
  }));
  return demo.own(new SpherePicker(stage, radius, handles, () => demo.set({})));
}
