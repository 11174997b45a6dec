/**
 * Getting a WebGL2 context, or telling the person why there is none, where the demo would be.
 */
import { drawingBufferSize, snappedDevicePixels } from './frame';

export interface ContextOptions {
  /**
   * Smooth edges. 'auto' (the default, for the site) turns them on unless WebGL runs in software
   * (SwiftShader, llvmpipe: a laptop without a usable GPU), where 4× multisampling costs about three
   * times the frame. Pixel tests pass false for exact, repeatable pixels.
   */
  readonly antialias?: boolean | 'auto';
  /** Keep the drawing buffer after compositing, so tests can read pixels back at any time. */
  readonly preserveDrawingBuffer?: boolean;
}

/** WebGL2 on the canvas, or null when the browser or the machine cannot provide it. */
export function createContext(
  canvas: HTMLCanvasElement | OffscreenCanvas,
  options: ContextOptions = {},
): WebGL2RenderingContext | null {
  const antialias = options.antialias ?? 'auto';
  const attributes: WebGLContextAttributes = {
    antialias: antialias === 'auto' ? !isSoftwareRenderer() : antialias,
    preserveDrawingBuffer: options.preserveDrawingBuffer ?? false,
    alpha: false,
    depth: true,
    stencil: false,
    powerPreference: 'default',
  };
  if (typeof HTMLCanvasElement !== 'undefined' && canvas instanceof HTMLCanvasElement) {
    // The drawing buffer is made at the size the first frame will want: resizing it once made
    // blocks the main thread for 50–180 ms on SwiftShader (the GPU process reallocates and waits).
    const devicePixels = snappedDevicePixels(canvas);
    if (devicePixels) {
      const { width, height } = drawingBufferSize(canvas, undefined, devicePixels);
      canvas.width = width;
      canvas.height = height;
    }
  }
  try {
    return canvas.getContext('webgl2', attributes) as WebGL2RenderingContext | null;
  } catch {
    return null;
  }
}

/**
 * Whether the document is being unloaded for good (a navigation, not the back/forward cache). Set
 * by a capture listener added before any demo's own 'pagehide' handler, so it is known when they
 * dispose.
 */
let unloading = false;
if (typeof window !== 'undefined') {
  window.addEventListener(
    'pagehide',
    (event) => {
      unloading = !event.persisted;
    },
    { capture: true },
  );
  window.addEventListener('pageshow', () => {
    unloading = false;
  });
}

/**
 * Gives a demo's context back at once (browsers keep only about 16 alive), unless the document is
 * being unloaded: the browser then frees every context itself, and asking for the loss is a round
 * trip to the GPU process (about 8 ms on SwiftShader) that the next slide's start waits behind.
 */
export function releaseContext(gl: WebGL2RenderingContext): void {
  if (unloading || gl.isContextLost()) return;
  gl.getExtension('WEBGL_lose_context')?.loseContext();
}

let software: boolean | undefined;

/** Where the answer is kept for the tab's other pages (sessionStorage: the renderer stays put). */
const SOFTWARE_KEY = 'lesson.software-webgl';

/**
 * Whether this browser's WebGL renders on the CPU. Asked once per tab, of a throw-away 1×1 context
 * that is released at once; the answer is kept in sessionStorage, because on a software renderer
 * that context costs 100–300 ms of the page's start (a GPU-process round trip per query).
 */
export function isSoftwareRenderer(): boolean {
  if (software !== undefined) return software;
  try {
    const stored = sessionStorage.getItem(SOFTWARE_KEY);
    if (stored === '1' || stored === '0') return (software = stored === '1');
  } catch {
    // Storage disabled: ask the renderer on every page.
  }
  const answer = probeSoftwareRenderer();
  try {
    // No answer (no context, an error): antialiasing stays on, and the next page asks again.
    if (answer !== undefined) sessionStorage.setItem(SOFTWARE_KEY, answer ? '1' : '0');
  } catch {
    // As above.
  }
  return (software = answer ?? false);
}

function probeSoftwareRenderer(): boolean | undefined {
  try {
    const canvas =
      typeof OffscreenCanvas !== 'undefined'
        ? new OffscreenCanvas(1, 1)
        : document.createElement('canvas');
    const gl = canvas.getContext('webgl2') as WebGL2RenderingContext | null;
    if (!gl) return undefined;
    let renderer = String(gl.getParameter(gl.RENDERER));
    // Chromium answers a generic name; the real one needs the debug extension (Firefox gives it
    // directly, and warns when the extension is asked for, so it is asked only when needed).
    if (/^WebKit WebGL$/i.test(renderer)) {
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      if (info) renderer = String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL));
    }
    releaseContext(gl);
    return /swiftshader|llvmpipe|softpipe|software/i.test(renderer);
  } catch {
    return undefined;
  }
}

const MESSAGES = {
  pt: {
    title: 'Esta demonstração precisa de WebGL2',
    body:
      'O navegador não conseguiu criar um contexto WebGL2. Atualize o navegador (Chrome, Edge, ' +
      'Firefox ou Safari recentes funcionam) e verifique se a aceleração gráfica está ativada nas ' +
      'configurações. O texto e as fórmulas da aula continuam disponíveis.',
  },
  en: {
    title: 'This demo needs WebGL2',
    body:
      'The browser could not create a WebGL2 context. Update the browser (recent Chrome, Edge, ' +
      'Firefox or Safari work) and check that graphics acceleration is enabled in its settings. ' +
      'The lesson’s text and formulas are still here.',
  },
} as const;

export type Language = keyof typeof MESSAGES;

/**
 * Replaces the canvas (or an earlier message) with a short explanation (text only, never HTML from elsewhere), so the page
 * shows why the demo is missing instead of a blank rectangle. Returns the message element.
 */
export function showNoWebGL(canvas: Element, language: Language = 'pt'): HTMLElement {
  const text = MESSAGES[language];
  const box = document.createElement('div');
  box.className = 'no-webgl';
  box.setAttribute('role', 'alert');
  const title = document.createElement('strong');
  title.textContent = text.title;
  const body = document.createElement('p');
  body.textContent = text.body;
  box.append(title, body);
  canvas.replaceWith(box);
  return box;
}
