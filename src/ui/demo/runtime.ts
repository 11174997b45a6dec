/**
 * The demo runtime: the one way a slide wires its demo. A slide declares its state (a URL schema)
 * and a `setup` that builds its controls, readouts and stage and returns a `render`; the runtime
 *
 * - reads the state from the address and shows what could not be used (demo-state.ts);
 * - gives one `set()` that changes values, writes the address and batches one `render` per
 *   animation frame, and updates the controls bound to the keys that changed;
 * - runs `render` again when the language or the units change;
 * - owns what the slide made (widgets, listeners, stages, animations) and frees it all on dispose;
 * - is the one door for the state from outside: `getState()` and `setState(partial)` on the mounted
 *   demo, validated exactly as the address is.
 */
import { onPreferencesChange, preferenceListenerCount } from '../shell/preferences';
import { mountSlide, type Demo, type DemoContext } from '../shell/shell';
import { bindUrlState } from './demo-state';
import {
  settle,
  type Field,
  type Notice,
  type Schema,
  type UrlState,
  type Values,
} from './url-state';

/** Something the runtime frees on dispose: a function, or an object with `dispose()`. */
export type Owned = (() => void) | { dispose(): void };

/** Why `render` runs. */
export interface RenderInfo {
  /** 'start': the first render; 'state': values were set; 'preferences': language or units changed. */
  readonly cause: 'start' | 'state' | 'preferences';
  /** False while an animation moves the values (say nothing to screen readers mid-motion). */
  readonly settled: boolean;
  /** The keys set since the last render. */
  readonly changed: ReadonlySet<string>;
}

export interface SetOptions {
  /** False for a step of an animation: the address is written, and readouts spoken, once it ends. */
  readonly settled?: boolean;
  /** The bound control the change came from (it already shows the value, so it is not written). */
  readonly from?: object;
}

/** A control that shows one key's value; the runtime writes it when the key changes elsewhere. */
export interface BoundControl<T> {
  set(value: T): void;
}

/** What is redrawn at every render: a stage, a plane (anything with `requestRender`). */
export interface View {
  requestRender(): void;
}

/** An animation the runtime runs, frame by frame, until `step` returns false or `stop` is called. */
export interface Animation {
  readonly running: boolean;
  stop(): void;
}

/** A slide's number-valued keys, for the controls that need a range. */
export type NumberKey<S extends Schema> = {
  [K in keyof S]: Values<S>[K] extends number ? K : never;
}[keyof S] &
  string;

export interface DemoScope<S extends Schema> {
  readonly context: DemoContext;
  readonly state: UrlState<S>;
  /** The current values (read-only: change them with `set`). */
  readonly values: Readonly<Values<S>>;
  /** Changes some values: each is settled as the address would give it back, then rendered. */
  set(partial: Partial<Values<S>>, options?: SetOptions): void;
  /** Asks for a render without a change of state (e.g. a hover). */
  invalidate(): void;
  /** Frees `thing` on dispose; returns it. Null (a stage without WebGL) is passed through. */
  own<T extends Owned | null>(thing: T): T;
  /** Owns `view` and asks it to redraw at every render. */
  view<T extends (View & Owned) | null>(view: T): T;
  /** Binds a control to a key: written when the key changes from anywhere but itself. */
  bind<K extends keyof S & string, C extends BoundControl<never> & Owned>(key: K, control: C): C;
  /**
   * Makes a control for `key` with `make(value, input)`: it starts at the key's value, `input` sets
   * the key (from the control), and the control is bound to the key and owned.
   */
  control<K extends keyof S & string, C extends BoundControl<never> & Owned>(
    key: K,
    make: (value: Values<S>[K], input: (value: Values<S>[K]) => void) => C,
  ): C;
  /** The [min, max] and step the schema declares for a number or angle key. */
  range(key: NumberKey<S>): { readonly min: number; readonly max: number; readonly step?: number };
  /** addEventListener, removed on dispose. */
  listen<E extends Event = Event>(
    target: EventTarget,
    type: string,
    listener: (event: E) => void,
    options?: AddEventListenerOptions,
  ): void;
  /**
   * Runs `step(elapsed)` (milliseconds since the start) once per animation frame, before the
   * render, until it returns false or the animation is stopped; then renders once settled.
   */
  animate(step: (elapsed: number) => unknown): Animation;
  /**
   * Waits for `loading` (a chunk loaded beside the page, a plot) and, if the demo is still
   * mounted, gives it to `use` and owns what `use` returns; if the demo was disposed meanwhile,
   * `use` never runs and a loaded value with `dispose()` is freed. A failed load calls `failed`
   * (while mounted) or is ignored: the page works without what it would have added.
   */
  load<T>(loading: Promise<T>, use: (loaded: T) => Owned | undefined, failed?: () => void): void;
}

export interface DemoView {
  /** Writes the readouts (and whatever follows the state) from `values`. */
  render(info: RenderInfo): void;
  /** Frees what the runtime does not own (rarely needed). */
  dispose?(): void;
}

export interface DemoSpec<S extends Schema> {
  readonly state: UrlState<S>;
  setup(demo: DemoScope<S>): DemoView;
}

/** A demo seen from outside: its state in the address's forms, read and set. */
export interface StatefulDemo extends Demo {
  /** Every key's value as the address writes it (angles in degrees). */
  getState(): Record<string, string>;
  /**
   * Sets some keys from the address's forms (a number, a boolean, an array or the text a link
   * carries); what cannot be used is left as it was and reported, as a link's would be.
   */
  setState(partial: Readonly<Record<string, unknown>>): Notice[];
}

/** What test builds (`--mode test`) put on `window.demoTest`, to drive a demo from a test. */
export interface DemoTestHooks {
  /** The mounted demo (a new one after each `remount`). */
  demo: StatefulDemo;
  /** Disposes the demo, empties its areas and runs it again. */
  remount(): void;
  /** Subscribed preference listeners, page-wide. */
  preferenceListeners(): number;
}

declare global {
  interface Window {
    demoTest?: DemoTestHooks;
  }
}

/**
 * Mounts the page's demo in the slide shell: its state (read from the address) and the setup that
 * builds it once and returns its render.
 */
export function mountDemo<S extends Schema>(
  state: UrlState<S>,
  setup: (demo: DemoScope<S>) => DemoView,
): void {
  const spec: DemoSpec<S> = { state, setup };
  const { context, demo } = mountSlide((context) => runDemo(spec, context));
  if (import.meta.env.MODE !== 'test') return;
  const hooks: DemoTestHooks = {
    demo: demo as StatefulDemo,
    remount() {
      hooks.demo.dispose();
      for (const area of [context.stage, context.controls, context.readouts, context.wide])
        area.replaceChildren();
      hooks.demo = runDemo(spec, context);
    },
    preferenceListeners: preferenceListenerCount,
  };
  window.demoTest = hooks;
}

/** Runs a demo in `context` (mountDemo's work, apart for tests and the playground). */
export function runDemo<S extends Schema>(spec: DemoSpec<S>, context: DemoContext): StatefulDemo {
  const url = bindUrlState(spec.state, context);
  const values = url.values as Record<string, unknown>;
  const schema = spec.state.schema as Record<string, Field<unknown>>;
  const owned: Owned[] = [];
  const views: View[] = [];
  const bindings = new Map<string, BoundControl<unknown>[]>();
  const animations = new Set<(time: number) => void>();
  let changed = new Set<string>();
  let cause: RenderInfo['cause'] | null = null;
  let settled = true;
  /** Whether the address waits for the next render's values. */
  let unsaved = false;
  let frame = 0;
  let disposed = false;
  let view: DemoView | null = null;

  const flush = (time: number) => {
    frame = 0;
    for (const tick of [...animations]) tick(time);
    if (!cause || !view || disposed) return;
    const info: RenderInfo = { cause, settled, changed };
    cause = null;
    changed = new Set();
    view.render(info);
    // The address after the readouts, so a link copied at any moment reopens what is shown.
    if (unsaved) url.save();
    unsaved = false;
    // After the render, which may move what they draw (a camera, say).
    for (const v of views) v.requestRender();
  };
  const schedule = (next: RenderInfo['cause']) => {
    // A change of state outranks a change of preferences (both re-render everything).
    if (cause !== 'state') cause = next;
    if (frame || disposed) return;
    frame = requestAnimationFrame(flush);
    // Asked for now, the views draw in the same frame, after the render (a request made during
    // the render would wait for the next frame).
    for (const v of views) v.requestRender();
  };
  const release = (thing: Owned) => (typeof thing === 'function' ? thing() : thing.dispose());

  const apply = (key: string, value: unknown, from?: object) => {
    const field = schema[key];
    if (!field) return;
    values[key] = settle(field, value);
    changed.add(key);
    for (const control of bindings.get(key) ?? []) if (control !== from) control.set(values[key]);
  };

  const scope: DemoScope<S> = {
    context,
    state: spec.state,
    values: values as Values<S>,
    set(partial, options = {}) {
      if (disposed) return;
      for (const [key, value] of Object.entries(partial)) apply(key, value, options.from);
      const stillMoving = options.settled === false;
      settled = !stillMoving && animations.size === 0;
      if (!stillMoving) unsaved = true;
      schedule('state');
    },
    invalidate: () => schedule('state'),
    own(thing) {
      if (thing) owned.push(thing);
      return thing;
    },
    view(target) {
      if (target) {
        owned.push(target);
        views.push(target);
      }
      return target;
    },
    bind(key, control) {
      bindings.set(key, [...(bindings.get(key) ?? []), control as BoundControl<unknown>]);
      owned.push(control);
      return control;
    },
    control(key, make) {
      const control = make(values[key] as Values<S>[typeof key], (value) =>
        scope.set({ [key]: value } as unknown as Partial<Values<S>>, { from: control }),
      );
      return scope.bind(key, control);
    },
    range(key) {
      const range = schema[key]?.range;
      if (!range) throw new TypeError(`runDemo: "${key}" declares no range.`);
      return range;
    },
    listen(target, type, listener, options) {
      const handler = listener as EventListener;
      target.addEventListener(type, handler, options);
      owned.push(() => target.removeEventListener(type, handler, options));
    },
    animate(step) {
      let start = -1;
      const tick = (now: number) => {
        if (start < 0) start = now;
        if (step(now - start) === false) stop();
        else if (!frame && !disposed) frame = requestAnimationFrame(flush);
      };
      const stop = () => {
        if (!animations.delete(tick)) return;
        settled = animations.size === 0;
        if (settled) unsaved = true;
        schedule('state');
      };
      animations.add(tick);
      settled = false;
      if (!frame) frame = requestAnimationFrame(flush);
      return {
        get running() {
          return animations.has(tick);
        },
        stop,
      };
    },
    load(loading, use, failed) {
      void loading.then(
        (loaded) => {
          if (!disposed) scope.own(use(loaded) ?? null);
          else if (typeof (loaded as Partial<{ dispose: unknown }>)?.dispose === 'function')
            release(loaded as Owned);
        },
        () => {
          if (!disposed) failed?.();
        },
      );
    },
  };

  view = spec.setup(scope);
  view.render({ cause: 'start', settled: true, changed: new Set(Object.keys(schema)) });
  owned.push(onPreferencesChange(() => schedule('preferences')));

  return {
    getState() {
      return Object.fromEntries(
        Object.entries(schema).map(([key, field]) => [key, field.encode(values[key])]),
      );
    },
    setState(partial) {
      const given = Object.entries(partial).filter(([key]) => Object.hasOwn(schema, key));
      const query = given.map(
        ([key, value]) => `${encodeURIComponent(key)}=${encodeURIComponent(urlForm(value))}`,
      );
      const parsed = spec.state.parse(query.join('&'));
      const unknown = Object.keys(partial).filter((key) => !Object.hasOwn(schema, key));
      const notices = [
        ...unknown.map((key) => spec.state.parse(`${encodeURIComponent(key)}=`).notices).flat(),
        ...parsed.notices,
      ];
      const refused = new Set(notices.filter((n) => n.kind === 'invalid').map((n) => n.key));
      const accepted = Object.fromEntries(
        given
          .filter(([key]) => !refused.has(key))
          .map(([key]) => [key, (parsed.values as Record<string, unknown>)[key]]),
      );
      scope.set(accepted as Partial<Values<S>>);
      return notices;
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      cancelAnimationFrame(frame);
      animations.clear();
      view?.dispose?.();
      for (const thing of owned.splice(0).reverse()) release(thing);
    },
  };
}

/** A value as the address writes it: arrays comma-separated, booleans as 1/0. */
function urlForm(value: unknown): string {
  if (typeof value === 'boolean') return value ? '1' : '0';
  if (Array.isArray(value)) return value.map(String).join(',');
  return String(value);
}
