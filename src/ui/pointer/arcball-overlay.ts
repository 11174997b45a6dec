/**
 * The arcball drawn over the 3D view, in SVG: the ball's outline, Shoemake's constraint arcs (the
 * front half of the great circle each axis allows, the nearest one bold), the drag's arc from where
 * it started to where the pointer is, the drag's rotation axis, and a small gizmo of the world's
 * axes in the corner. It draws what it is given and owns no state; it ignores the pointer.
 */
import type { ReadonlyVec3 } from 'gl-matrix';
import { arcPoint, constraintArcPoint } from '../../math/arcball';
import { type AxisIndex } from '../../math/euler';
import type { ArcballView, Ball } from './arcball-control';

const SVG = 'http://www.w3.org/2000/svg';
const ARC_SAMPLES = 48;
const LETTERS = ['x', 'y', 'z'] as const;
/** Camera axes have no colour of their own: arrows say which way they point on the screen. */
const CAMERA_LABELS = ['→', '↑', '⊙'] as const;

function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attributes: Record<string, string> = {},
): SVGElementTagNameMap[K] {
  const element = document.createElementNS(SVG, tag);
  for (const [name, value] of Object.entries(attributes)) element.setAttribute(name, value);
  return element;
}

export interface OverlayFrame {
  readonly ball: Ball;
  /** The element's size in CSS pixels. */
  readonly width: number;
  readonly height: number;
  readonly view: ArcballView;
  /** The world's x, y, z as the camera sees them (view coordinates), for the corner gizmo. */
  readonly worldAxes: readonly [ReadonlyVec3, ReadonlyVec3, ReadonlyVec3];
  /** Said beside the drag's arc (its angle and the rotation's); empty when not dragging. */
  readonly dragLabel: string;
}

export class ArcballOverlay {
  readonly element: SVGSVGElement;
  private readonly outline = svg('circle', { class: 'ball-outline' });
  private readonly arcs = LETTERS.map(() => svg('polyline', { class: 'constraint-arc' }));
  private readonly arcLabels = LETTERS.map(() => svg('text', { class: 'constraint-label' }));
  private readonly dragArc = svg('polyline', { class: 'drag-arc' });
  private readonly dragStart = svg('circle', { class: 'drag-start', r: '5' });
  private readonly dragEnd = svg('circle', { class: 'drag-end', r: '6' });
  private readonly dragAxis = svg('line', { class: 'drag-axis' });
  private readonly dragAxisTip = svg('circle', { class: 'drag-axis-tip', r: '4' });
  private readonly label = svg('text', { class: 'drag-label' });
  private readonly gizmo = LETTERS.map((letter) => ({
    line: svg('line', { class: `gizmo-line axis-${letter}` }),
    text: svg('text', { class: `gizmo-label axis-${letter}` }),
  }));
  private readonly point = new Float64Array(3);
  private readonly axis = new Float64Array(3);

  constructor() {
    this.element = svg('svg', { class: 'arcball-overlay', 'aria-hidden': 'true' });
    this.element.append(
      this.outline,
      ...this.arcs,
      ...this.arcLabels,
      this.dragArc,
      this.dragAxis,
      this.dragAxisTip,
      this.dragStart,
      this.dragEnd,
      this.label,
      ...this.gizmo.flatMap((g) => [g.line, g.text]),
    );
    for (const g of this.gizmo) g.text.textContent = '';
  }

  render(frame: OverlayFrame): void {
    const { ball, view, width, height } = frame;
    const { cx, cy, r } = ball;
    this.element.setAttribute('viewBox', `0 0 ${width.toFixed(1)} ${height.toFixed(1)}`);
    this.element.setAttribute('width', width.toFixed(1));
    this.element.setAttribute('height', height.toFixed(1));
    const at = (p: ArrayLike<number>, scale = 1) =>
      `${(cx + scale * r * (p[0] as number)).toFixed(1)},${(cy - scale * r * (p[1] as number)).toFixed(1)}`;
    setCircle(this.outline, cx, cy, r);
    this.outline.classList.toggle('active', view.from !== null);

    // Shoemake's arcs: where each axis of the frame lets a constrained drag go.
    const constrained = view.frame !== 'none';
    const dragging = view.from !== null;
    view.axes.forEach((axis, i) => {
      const arc = this.arcs[i] as SVGPolylineElement;
      const text = this.arcLabels[i] as SVGTextElement;
      // During a constrained drag only its own arc stays; the others would only distract.
      const shown = constrained && (!dragging || view.axis === i);
      arc.style.display = shown ? '' : 'none';
      text.style.display = shown ? '' : 'none';
      if (!shown) return;
      const points: string[] = [];
      for (let k = 0; k <= ARC_SAMPLES; k++)
        points.push(at(constraintArcPoint(this.point, axis, k / ARC_SAMPLES)));
      arc.setAttribute('points', points.join(' '));
      const colour = view.frame === 'camera' ? 'axis-camera' : `axis-${LETTERS[i] as string}`;
      arc.setAttribute(
        'class',
        `constraint-arc ${colour}${view.axis === i ? ' nearest' : ''} frame-${view.frame}`,
      );
      text.setAttribute('class', `constraint-label ${colour}${view.axis === i ? ' nearest' : ''}`);
      text.textContent = axisName(view.frame, i as AxisIndex);
      // The letter sits on the arc's middle, its front-most point (the rim is where the
      // object's axis arrows come out, and a letter there would name the wrong one).
      constraintArcPoint(this.point, axis, 0.5);
      const [x, y] = at(this.point).split(',');
      text.setAttribute('x', x ?? '0');
      text.setAttribute('y', y ?? '0');
    });

    // The drag: its arc over the ball, its two ends, the axis it turns about.
    const drag = view.from && view.to ? { from: view.from, to: view.to } : null;
    for (const element of [
      this.dragArc,
      this.dragStart,
      this.dragEnd,
      this.dragAxis,
      this.dragAxisTip,
      this.label,
    ])
      element.style.display = drag ? '' : 'none';
    if (drag) {
      const points: string[] = [];
      for (let k = 0; k <= ARC_SAMPLES; k++)
        points.push(at(arcPoint(this.point, drag.from, drag.to, k / ARC_SAMPLES)));
      this.dragArc.setAttribute('points', points.join(' '));
      const [sx = '0', sy = '0'] = at(drag.from).split(',');
      const [ex = '0', ey = '0'] = at(drag.to).split(',');
      this.dragStart.setAttribute('cx', sx);
      this.dragStart.setAttribute('cy', sy);
      this.dragEnd.setAttribute('cx', ex);
      this.dragEnd.setAttribute('cy', ey);
      const a = drag.from,
        b = drag.to;
      this.axis[0] = (a[1] as number) * (b[2] as number) - (a[2] as number) * (b[1] as number);
      this.axis[1] = (a[2] as number) * (b[0] as number) - (a[0] as number) * (b[2] as number);
      this.axis[2] = (a[0] as number) * (b[1] as number) - (a[1] as number) * (b[0] as number);
      const length = Math.hypot(this.axis[0], this.axis[1], this.axis[2]);
      const hasAxis = length > 1e-6;
      this.dragAxis.style.display = hasAxis ? '' : 'none';
      this.dragAxisTip.style.display = hasAxis ? '' : 'none';
      if (hasAxis) {
        for (let k = 0; k < 3; k++) this.axis[k] = (this.axis[k] as number) / length;
        const [tx = '0', ty = '0'] = at(this.axis).split(',');
        this.dragAxis.setAttribute('x1', cx.toFixed(1));
        this.dragAxis.setAttribute('y1', cy.toFixed(1));
        this.dragAxis.setAttribute('x2', tx);
        this.dragAxis.setAttribute('y2', ty);
        this.dragAxisTip.setAttribute('cx', tx);
        this.dragAxisTip.setAttribute('cy', ty);
        // Hollow when the axis points away from the viewer (behind the ball's centre).
        this.dragAxisTip.classList.toggle('behind', (this.axis[2] as number) < 0);
      }
      this.label.textContent = frame.dragLabel;
      // Beside the pointer, kept inside the view.
      const lx = Math.min(Math.max(Number(ex) + 14, 8), width - 8);
      const ly = Math.min(Math.max(Number(ey) - 14, 18), height - 8);
      this.label.setAttribute('x', lx.toFixed(1));
      this.label.setAttribute('y', ly.toFixed(1));
      this.label.setAttribute('text-anchor', lx > width * 0.6 ? 'end' : 'start');
    }

    // The world's axes in the lower left corner, as the camera sees them.
    const size = Math.max(16, Math.min(30, r * 0.22));
    const ox = size + 14,
      oy = height - size - 14;
    frame.worldAxes.forEach((axis, i) => {
      const g = this.gizmo[i];
      if (!g) return;
      const x = ox + size * axis[0],
        y = oy - size * axis[1];
      g.line.setAttribute('x1', ox.toFixed(1));
      g.line.setAttribute('y1', oy.toFixed(1));
      g.line.setAttribute('x2', x.toFixed(1));
      g.line.setAttribute('y2', y.toFixed(1));
      g.text.textContent = LETTERS[i] as string;
      g.text.setAttribute('x', (ox + 1.35 * size * axis[0]).toFixed(1));
      g.text.setAttribute('y', (oy - 1.35 * size * axis[1] + 4).toFixed(1));
    });
  }
}

function setCircle(circle: SVGCircleElement, cx: number, cy: number, r: number): void {
  circle.setAttribute('cx', cx.toFixed(1));
  circle.setAttribute('cy', cy.toFixed(1));
  circle.setAttribute('r', Math.max(0, r).toFixed(1));
}

/**
 * How an axis is written: the body's in upper case and the world's in lower case (the site's
 * convention for intrinsic and extrinsic Euler letters), the camera's as screen directions.
 */
export function axisName(frame: ArcballView['frame'], axis: AxisIndex): string {
  if (frame === 'camera') return CAMERA_LABELS[axis];
  const letter = LETTERS[axis];
  return frame === 'body' ? letter.toUpperCase() : letter;
}
