/**
 * A scene's GL objects made in one place: `build` makes them all at setup (and again after a lost
 * context is restored), `draw` gets them, and teardown frees every one (each `dispose()`, in
 * records and arrays as deep as `build` nests them).
 */

interface Disposable {
  dispose(): void;
}

/** Frees every GL object in `resources`: an object with `dispose`, or a record or array of them. */
export function disposeAll(resources: unknown): void {
  if (!resources || typeof resources !== 'object') return;
  if (typeof (resources as Partial<Disposable>).dispose === 'function') {
    (resources as Disposable).dispose();
    return;
  }
  for (const value of Object.values(resources)) disposeAll(value);
}

/** The setup/draw/teardown of a scene whose objects `build` makes; `draw` runs once they exist. */
export function withResources<R, A extends unknown[]>(
  build: (gl: WebGL2RenderingContext) => R,
  draw: (gl: WebGL2RenderingContext, resources: R, ...args: A) => void,
): {
  setup(gl: WebGL2RenderingContext): void;
  draw(gl: WebGL2RenderingContext, ...args: A): void;
  teardown(): void;
} {
  let resources: R | undefined;
  return {
    setup(gl) {
      resources = build(gl);
    },
    draw(gl, ...args) {
      if (resources !== undefined) draw(gl, resources, ...args);
    },
    teardown() {
      disposeAll(resources);
      resources = undefined;
    },
  };
}
