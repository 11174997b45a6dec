// The same GL work in a worker, on the canvas's OffscreenCanvas (transferControlToOffscreen).
import { afterFirstPaint, demoCanvas, report } from './gl-work.js';

const { canvas, width, height } = demoCanvas();
await afterFirstPaint();
const offscreen = canvas.transferControlToOffscreen();
const worker = new Worker(new URL('./render-worker.js', import.meta.url), { type: 'module' });
worker.onmessage = (event) => report(event.data);
worker.postMessage({ canvas: offscreen, width, height }, [offscreen]);
