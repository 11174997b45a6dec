/**
 * Shoemake's arcball as a control: the pointer-event state machine around the pure geometry of
 * src/math/arcball.ts. A drag on the element turns the object by q = p1 p0* (p0, p1 the ball
 * points under the pointer at the start and now), always composed from the orientation the drag
 * began at, so nothing drifts and a drag that comes back comes back to the start. With an axis
 * frame (the camera's, the object's or the world's; chosen by the page or held with a modifier
 * key) both points are constrained to the great circle of the frame's axis nearest the start, and
 * the object turns about that axis only.
 *
 * Mouse, pen and touch through pointer events (one pointer drags, the others are ignored; the
 * pointer is captured, so a drag may leave the element), and the keyboard: ←/→ turn about the
 * screen's vertical, ↑/↓ about its horizontal, Q/E in the screen's plane, by 5° (1° with Shift);
 * R resets; Esc during a drag puts the object back where the drag began.
 */
import type { ReadonlyQuat, vec3 } from 'gl-matrix';
import {
  arcballOrientation,
  arcballPoint,
  constrainToAxis,
  constraintAxes,
  nearestConstraintAxis,
  type ConstraintFrame,
} from '../../math/arcball';
import { hamilton, conjugate, normalizeQuat } from '../../math/quat';
import { quatFromAxisIndex, type AxisIndex } from '../../math/euler';

/** Which axes constrain a drag: none, or one of Shoemake's frames. */
export type ArcballConstraint = 'none' | ConstraintFrame;

/** The ball on the element, in CSS pixels from the element's border-box top left corner. */
export interface Ball {
  readonly cx: number;
  readonly cy: number;
  readonly r: number;
}

/** What the overlay draws: the axes on offer, the one picked, and the drag's arc. */
export interface ArcballView {
  /** The frame in effect: the drag's, or the one a modifier or the page picks while hovering. */
  readonly frame: ArcballConstraint;
  /** The frame's three axes in view coordinates (x right, y up, z toward the viewer). */
  readonly axes: readonly [vec3, vec3, vec3];
  /** The axis a drag uses (or would use, from where the pointer hovers); null when free. */
  readonly axis: AxisIndex | null;
  /** The drag's start and current ball points (constrained when an axis is), or null. */
  readonly from: vec3 | null;
  readonly to: vec3 | null;
}

export interface ArcballControlOptions {
  /** The element dragged on (the canvas); it gets `data-keys="own"` and a tab stop. */
  readonly element: HTMLElement;
  /** The ball, measured now (it follows the element's size). */
  readonly ball: () => Ball;
  /** The camera's rotation from view to world coordinates (unit). */
  readonly viewToWorld: () => ReadonlyQuat;
  /** The object's orientation now (unit, world coordinates). */
  readonly orientation: () => ReadonlyQuat;
  /** The frame the page has chosen (the buttons); a held modifier key overrides it. */
  readonly constraint: () => ArcballConstraint;
  /**
   * A new orientation: 'drag' while dragging, 'end' when the drag is let go, 'cancel' when Esc or
   * the browser ended it (the start is given back), 'key' for a keyboard or button turn.
   */
  readonly onChange: (orientation: ReadonlyQuat, phase: 'drag' | 'end' | 'cancel' | 'key') => void;
  /** R, or the page's own reset button. */
  readonly onReset: () => void;
  /** The overlay changed (hover, modifier keys, a drag starting or ending). */
  readonly onView: () => void;
}

/** The frame a held modifier key asks for: Shift the camera's, Ctrl (⌘) the body's, Alt the world's. */
export function modifierConstraint(event: {
  shiftKey: boolean;
  ctrlKey: boolean;
  metaKey: boolean;
  altKey: boolean;
}): ConstraintFrame | null {
  if (event.shiftKey) return 'camera';
  if (event.ctrlKey || event.metaKey) return 'body';
  if (event.altKey) return 'world';
  return null;
}

const DEG = Math.PI / 180;
export const KEY_STEP = 5 * DEG;
export const FINE_KEY_STEP = 1 * DEG;

interface Drag {
  readonly pointerId: number;
  readonly start: Float64Array;
  readonly frame: ArcballConstraint;
  readonly axis: AxisIndex | null;
  readonly from: Float64Array;
  readonly to: Float64Array;
}

export class ArcballControl {
  private drag: Drag | null = null;
  /** The last pointer position over the element (ball coordinates), for the hover preview. */
  private hover: { x: number; y: number } | null = null;
  private modifier: ConstraintFrame | null = null;
  private readonly axes: [vec3, vec3, vec3] = [
    new Float64Array(3),
    new Float64Array(3),
    new Float64Array(3),
  ];
  private readonly point = new Float64Array(3);
  private readonly next = new Float64Array(4);
  private readonly step = new Float64Array(4);
  private readonly inverse = new Float64Array(4);

  constructor(private readonly options: ArcballControlOptions) {
    const element = options.element;
    element.tabIndex = 0;
    element.dataset.keys = 'own';
    element.addEventListener('pointerdown', this.onDown);
    element.addEventListener('pointermove', this.onMove);
    element.addEventListener('pointerup', this.onUp);
    element.addEventListener('pointercancel', this.onCancel);
    element.addEventListener('lostpointercapture', this.onLost);
    element.addEventListener('pointerleave', this.onLeave);
    element.addEventListener('keydown', this.onKey);
    element.addEventListener('contextmenu', this.onContextMenu);
    window.addEventListener('keydown', this.onModifier);
    window.addEventListener('keyup', this.onModifier);
    window.addEventListener('blur', this.onBlur);
  }

  /** Whether a drag is under way. */
  get dragging(): boolean {
    return this.drag !== null;
  }

  /** The drag's frame and axis, or null when there is no drag. */
  get dragConstraint(): { frame: ArcballConstraint; axis: AxisIndex | null } | null {
    return this.drag ? { frame: this.drag.frame, axis: this.drag.axis } : null;
  }

  /** What the overlay should show now. */
  view(): ArcballView {
    const drag = this.drag;
    if (drag) {
      this.fillAxes(drag.frame, drag.start);
      return { frame: drag.frame, axes: this.axes, axis: drag.axis, from: drag.from, to: drag.to };
    }
    const frame = this.modifier ?? this.options.constraint();
    this.fillAxes(frame, this.options.orientation());
    let axis: AxisIndex | null = null;
    if (frame !== 'none' && this.hover) {
      arcballPoint(this.point, this.hover.x, this.hover.y);
      axis = nearestConstraintAxis(this.point, this.axes) as AxisIndex;
    }
    return { frame, axes: this.axes, axis, from: null, to: null };
  }

  /**
   * Turns the object by `angleInRadians` about a screen axis (0 = horizontal, pointing right;
   * 1 = vertical, pointing up; 2 = toward the viewer), as the keys and the page's buttons do.
   */
  turn(axis: AxisIndex, angleInRadians: number): void {
    if (this.drag) return;
    const viewToWorld = this.options.viewToWorld();
    quatFromAxisIndex(this.step, axis, angleInRadians);
    // The screen's axis in world coordinates: C s C*.
    conjugate(this.inverse, viewToWorld);
    hamilton(this.step, viewToWorld, this.step);
    hamilton(this.step, this.step, this.inverse);
    hamilton(this.next, this.step, this.options.orientation());
    normalizeQuat(this.next, this.next);
    this.options.onChange(this.next, 'key');
  }

  dispose(): void {
    const element = this.options.element;
    element.removeEventListener('pointerdown', this.onDown);
    element.removeEventListener('pointermove', this.onMove);
    element.removeEventListener('pointerup', this.onUp);
    element.removeEventListener('pointercancel', this.onCancel);
    element.removeEventListener('lostpointercapture', this.onLost);
    element.removeEventListener('pointerleave', this.onLeave);
    element.removeEventListener('keydown', this.onKey);
    element.removeEventListener('contextmenu', this.onContextMenu);
    window.removeEventListener('keydown', this.onModifier);
    window.removeEventListener('keyup', this.onModifier);
    window.removeEventListener('blur', this.onBlur);
  }

  private fillAxes(frame: ArcballConstraint, orientation: ReadonlyQuat): void {
    constraintAxes(
      this.axes,
      frame === 'none' ? 'camera' : frame,
      this.options.viewToWorld(),
      orientation,
    );
  }

  /** The pointer's position in ball coordinates: x right, y up, the ball's radius 1. */
  private ballCoordinates(event: PointerEvent): { x: number; y: number } {
    const rect = this.options.element.getBoundingClientRect();
    const { cx, cy, r } = this.options.ball();
    return { x: (event.clientX - rect.left - cx) / r, y: (cy - (event.clientY - rect.top)) / r };
  }

  /** The ball point under (x, y), on the axis's circle when there is one. */
  private ballPoint(out: Float64Array, x: number, y: number, axis: vec3 | null): Float64Array {
    arcballPoint(out, x, y);
    if (axis) constrainToAxis(out, out, axis);
    return out;
  }

  private readonly onDown = (event: PointerEvent): void => {
    if (this.drag || event.button !== 0) return;
    const element = this.options.element;
    element.focus({ preventScroll: true });
    try {
      element.setPointerCapture(event.pointerId);
    } catch {
      // Not an active pointer (a synthetic event): the drag works without capture.
    }
    const frame = modifierConstraint(event) ?? this.options.constraint();
    const start = Float64Array.from(this.options.orientation());
    const { x, y } = this.ballCoordinates(event);
    let axis: AxisIndex | null = null;
    if (frame !== 'none') {
      this.fillAxes(frame, start);
      arcballPoint(this.point, x, y);
      axis = nearestConstraintAxis(this.point, this.axes) as AxisIndex;
    }
    const axisVector = axis === null ? null : Float64Array.from(this.axes[axis]);
    const from = this.ballPoint(new Float64Array(3), x, y, axisVector);
    this.drag = {
      pointerId: event.pointerId,
      start,
      frame,
      axis,
      from,
      to: Float64Array.from(from),
    };
    this.axisVector = axisVector;
    event.preventDefault();
    this.options.onView();
  };

  /** The drag's axis in view coordinates, fixed at its start. */
  private axisVector: Float64Array | null = null;

  private readonly onMove = (event: PointerEvent): void => {
    const drag = this.drag;
    const position = this.ballCoordinates(event);
    if (!drag) {
      this.hover = position;
      this.modifier = modifierConstraint(event);
      if (this.modifier !== null || this.options.constraint() !== 'none') this.options.onView();
      return;
    }
    if (event.pointerId !== drag.pointerId) return;
    this.ballPoint(drag.to, position.x, position.y, this.axisVector);
    arcballOrientation(this.next, drag.start, this.options.viewToWorld(), drag.from, drag.to);
    this.options.onChange(this.next, 'drag');
  };

  private finish(phase: 'end' | 'cancel'): void {
    const drag = this.drag;
    if (!drag) return;
    this.drag = null;
    this.axisVector = null;
    if (this.options.element.hasPointerCapture(drag.pointerId))
      this.options.element.releasePointerCapture(drag.pointerId);
    if (phase === 'cancel') this.options.onChange(drag.start, 'cancel');
    else {
      arcballOrientation(this.next, drag.start, this.options.viewToWorld(), drag.from, drag.to);
      this.options.onChange(this.next, 'end');
    }
    this.options.onView();
  }

  private readonly onUp = (event: PointerEvent): void => {
    if (this.drag && event.pointerId === this.drag.pointerId) this.finish('end');
  };

  /** The browser took the pointer (a gesture, a system dialog): the drag ends where it was. */
  private readonly onCancel = (event: PointerEvent): void => {
    if (this.drag && event.pointerId === this.drag.pointerId) this.finish('end');
  };

  private readonly onLost = (event: PointerEvent): void => {
    if (this.drag && event.pointerId === this.drag.pointerId) this.finish('end');
  };

  private readonly onLeave = (): void => {
    if (this.drag) return;
    this.hover = null;
    this.options.onView();
  };

  /** Ctrl + click opens the context menu on macOS; on the ball it starts a body-axes drag instead. */
  private readonly onContextMenu = (event: MouseEvent): void => {
    if (event.ctrlKey || this.drag) event.preventDefault();
  };

  private readonly onModifier = (event: KeyboardEvent): void => {
    const modifier = modifierConstraint(event);
    if (modifier === this.modifier) return;
    this.modifier = modifier;
    if (!this.drag) this.options.onView();
  };

  private readonly onBlur = (): void => {
    this.modifier = null;
    this.options.onView();
  };

  private readonly onKey = (event: KeyboardEvent): void => {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    if (event.key === 'Escape' && this.drag) {
      event.preventDefault();
      event.stopPropagation();
      this.finish('cancel');
      return;
    }
    const step = event.shiftKey ? FINE_KEY_STEP : KEY_STEP;
    const turns: Record<string, [AxisIndex, number]> = {
      ArrowRight: [1, step],
      ArrowLeft: [1, -step],
      ArrowUp: [0, -step],
      ArrowDown: [0, step],
      q: [2, step],
      Q: [2, step],
      e: [2, -step],
      E: [2, -step],
    };
    const turn = turns[event.key];
    if (turn) {
      event.preventDefault();
      this.turn(turn[0], turn[1]);
      return;
    }
    if ((event.key === 'r' || event.key === 'R') && !this.drag) {
      event.preventDefault();
      this.options.onReset();
    }
  };
}
