/**
 * The arcball drill: 10 000 seeded drags through the real ArcballControl (its pointer-event state
 * machine and the geometry under it), each starting from the orientation the previous one left,
 * as the page chains them. Starts and ends inside and outside the ball, zero-length and antipodal
 * drags, constrained drags (Shift, Ctrl, Alt), cancelled drags and keyboard turns in between.
 * The orientation must stay unit within 1e-9, finite, and nothing may throw.
 */
import type { ReadonlyQuat } from 'gl-matrix';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { randomUnitQuat, seededRandom } from '../../../../src/math';
import { ArcballControl, type ArcballConstraint } from '../../../../src/ui/pointer/arcball-control';

const BALL = { cx: 200, cy: 150, r: 120 };
const DRAGS = 10_000;

/** An element the control can listen on: events are dispatched by the test. */
class FakeElement extends EventTarget {
  tabIndex = -1;
  readonly dataset: Record<string, string> = {};
  private captured = new Set<number>();
  getBoundingClientRect() {
    return { left: 10, top: 20, width: 400, height: 300, right: 410, bottom: 320 };
  }
  focus() {}
  setPointerCapture(id: number) {
    this.captured.add(id);
  }
  hasPointerCapture(id: number) {
    return this.captured.has(id);
  }
  releasePointerCapture(id: number) {
    this.captured.delete(id);
  }
}

type Modifiers = { shiftKey: boolean; ctrlKey: boolean; altKey: boolean };

function pointer(type: string, x: number, y: number, modifiers: Modifiers, id = 1): Event {
  return Object.assign(new Event(type, { cancelable: true }), {
    button: 0,
    pointerId: id,
    clientX: x,
    clientY: y,
    metaKey: false,
    ...modifiers,
  });
}

function key(name: string, shiftKey = false): Event {
  return Object.assign(new Event('keydown', { cancelable: true }), {
    key: name,
    shiftKey,
    ctrlKey: false,
    metaKey: false,
    altKey: false,
  });
}

const norm = (q: ReadonlyQuat) => Math.hypot(q[0], q[1], q[2], q[3]);

describe('ArcballControl drill', () => {
  const saved = (globalThis as { window?: unknown }).window;
  beforeAll(() => {
    // The control listens on window for modifier keys; an EventTarget is enough for that.
    (globalThis as { window?: unknown }).window = new EventTarget();
  });
  afterAll(() => {
    (globalThis as { window?: unknown }).window = saved;
  });

  it(`keeps the orientation unit within 1e-9 over ${DRAGS} chained drags`, () => {
    const random = seededRandom(20261213);
    const element = new FakeElement();
    let orientation: Float64Array = new Float64Array([0, 0, 0, 1]);
    let camera = randomUnitQuat(new Float64Array(4), random) as Float64Array;
    let constraint: ArcballConstraint = 'none';
    let changes = 0;
    let turned = 0;
    let worst = 0;
    const control = new ArcballControl({
      element: element as unknown as HTMLElement,
      ball: () => BALL,
      viewToWorld: () => camera,
      orientation: () => orientation,
      constraint: () => constraint,
      onChange: (q) => {
        changes++;
        worst = Math.max(worst, Math.abs(norm(q) - 1));
        if (!Array.from(q).every(Number.isFinite)) throw new Error(`not finite: ${Array.from(q)}`);
        if (Array.from(q).some((c, j) => c !== orientation[j])) turned++;
        orientation = Float64Array.from(q);
      },
      onReset: () => (orientation = new Float64Array([0, 0, 0, 1])),
      onView: () => {},
    });
    const rect = element.getBoundingClientRect();
    /** A point in ball units (radius 1) to client pixels; up to 3 radii out, past the ball. */
    const at = (x: number, y: number) => [
      rect.left + BALL.cx + x * BALL.r,
      rect.top + BALL.cy - y * BALL.r,
    ];
    const randomPoint = () => {
      const far = random() < 0.3 ? 3 : 1;
      return [(2 * random() - 1) * far, (2 * random() - 1) * far] as const;
    };
    const frames: ArcballConstraint[] = ['none', 'none', 'camera', 'body', 'world'];

    for (let i = 0; i < DRAGS; i++) {
      const kind = random();
      const start = randomPoint();
      // Zero-length, antipodal (through the centre to the other side), or anywhere.
      const end: readonly [number, number] =
        kind < 0.1 ? start : kind < 0.2 ? [-start[0], -start[1]] : randomPoint();
      const modifiers = {
        shiftKey: random() < 0.1,
        ctrlKey: random() < 0.1,
        altKey: random() < 0.1,
      };
      constraint = frames[Math.floor(random() * frames.length)]!;
      if (random() < 0.05) camera = randomUnitQuat(new Float64Array(4), random) as Float64Array;
      const [x0, y0] = at(...start);
      const [x1, y1] = at(...end);
      element.dispatchEvent(pointer('pointerdown', x0!, y0!, modifiers));
      const steps = 1 + Math.floor(random() * 4);
      for (let s = 1; s <= steps; s++) {
        const f = s / steps;
        element.dispatchEvent(
          pointer('pointermove', x0! + (x1! - x0!) * f, y0! + (y1! - y0!) * f, modifiers),
        );
      }
      if (random() < 0.03) element.dispatchEvent(key('Escape'));
      else element.dispatchEvent(pointer('pointerup', x1!, y1!, modifiers));
      if (random() < 0.05) element.dispatchEvent(key('ArrowLeft', random() < 0.5));
    }
    control.dispose();

    expect(changes).toBeGreaterThan(DRAGS);
    // The drags really turn the object (most changes do), so the bound is not met by standing still.
    expect(turned).toBeGreaterThan(changes / 2);
    expect(worst).toBeLessThanOrEqual(1e-9);
    expect(Math.abs(norm(orientation) - 1)).toBeLessThanOrEqual(1e-9);
  });
});
