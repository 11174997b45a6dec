#!/usr/bin/env node
/**
 * The demos' speed and memory in the production build (`dist/`, from `vite build`), page by page,
 * in Chromium on SwiftShader as the end-to-end tests run it (issue 10):
 *
 *   a. frame time of each demo canvas at 800×600 CSS px, devicePixelRatio 1: median over 40 frames,
 *      each forced through the stage's own render path and ended by a 1-pixel readPixels;
 *   b. draw calls while idle: counted over 2 s once the page has settled;
 *   c. navigation start → the first draw call on the page's canvas, median of 3 cold loads, beside
 *      the floor: the same for a page that draws one triangle and nothing else;
 *   d. memory: every page visited twice in one tab (live WebGL contexts, documents, JS heap after a
 *      forced GC), and 20 `<rotation-demo>` elements added and removed on one plain page.
 *
 *   node bench/demos.mjs                  # the tables, and bench/results/demos.json
 *   node bench/demos.mjs --strict         # the same, exit code 1 when a target is missed
 *   node bench/demos.mjs --only arcball,spheres
 *   node bench/demos.mjs --gpu driver     # SwiftShader as the GPU, as the tests run it
 *
 * Chromium draws as for a person on a machine without a GPU (`--gpu fallback`, the default):
 * software compositing, WebGL on SwiftShader. bench/chromium.mjs explains both modes.
 *
 * Targets: frame median ≤ 8 ms, no draw call while idle, first draw ≤ 300 ms, pass 2's heap within
 * 10 % of pass 1's, no WebGL context alive but the page's own demos', none left by removed embeds.
 *
 * How a frame is forced without a hook in the site: an init script wraps ResizeObserver, so the
 * observer each FrameLoop puts on its canvas is known, and calling its callback with the canvas's
 * own size is what a resize does, `requestRender()`. The frame is timed from a requestAnimationFrame
 * callback queued just before the loop's to one queued just after it, which reads one pixel (that
 * waits for SwiftShader to finish). The stage canvas is resized to 800×600 by an inline style.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { preview } from 'vite';
import { gpuMode, launchChromium } from './chromium.mjs';
import { benchOptions, demoPages } from './pages.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const options = benchOptions();
/** How Chromium draws: `--gpu fallback` (the default) or `driver` (bench/chromium.mjs). */
const gpu = gpuMode();
const port = Number(process.env.BENCH_PORT ?? 4421);

export const TARGETS = { frameMs: 8, idleDraws: 0, firstDrawMs: 300, heapGrowth: 0.1 };
const FRAMES = 40;
const WARM_UP = 5;
const LOADS = 3;
const IDLE_MS = 2000;

/**
 * Runs in every document before its scripts: counts draw calls and triangles per context, keeps
 * the contexts and the ResizeObservers put on canvases. Contexts made in a frame are also reported
 * to the top page through WeakRefs, so a removed iframe's are seen to go without being kept alive.
 */
export function instrument() {
  const bench = {
    contexts: [],
    observers: [],
    draws: 0,
    firstDraw: null,
    lastDraw: null,
    embedded: [],
  };
  Object.defineProperty(window, '__bench', { value: bench });
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
    const gl = getContext.call(this, type, ...rest);
    if (gl && /webgl/.test(type) && !bench.contexts.some((c) => c.gl === gl)) {
      bench.contexts.push({ canvas: this, gl, draws: 0, triangles: 0, lines: 0 });
      if (window.top !== window) {
        try {
          // A WeakRef of the top page's realm: one of this frame's would keep this frame alive.
          const top = window.top;
          top.__bench?.embedded.push(new top.WeakRef(gl));
        } catch {
          // Another origin: not ours to count.
        }
      }
    }
    return gl;
  };
  const shapes = (mode, count) => {
    if (mode === 4) return { triangles: count / 3, lines: 0 };
    if (mode === 5 || mode === 6) return { triangles: Math.max(0, count - 2), lines: 0 };
    if (mode === 1) return { triangles: 0, lines: count / 2 };
    if (mode === 3 || mode === 2) return { triangles: 0, lines: count };
    return { triangles: 0, lines: 0 };
  };
  const proto = WebGL2RenderingContext.prototype;
  const wrap = (name, countOf, instancesOf) => {
    const original = proto[name];
    proto[name] = function (...a) {
      const entry = bench.contexts.find((c) => c.gl === this);
      const now = performance.now();
      bench.draws++;
      if (bench.firstDraw === null && this.canvas instanceof HTMLCanvasElement) {
        bench.firstDraw = now;
      }
      bench.lastDraw = now;
      if (entry) {
        const { triangles, lines } = shapes(a[0], countOf(a));
        const instances = instancesOf(a);
        entry.draws++;
        entry.triangles += triangles * instances;
        entry.lines += lines * instances;
      }
      return original.apply(this, a);
    };
  };
  wrap(
    'drawArrays',
    (a) => a[2],
    () => 1,
  );
  wrap(
    'drawElements',
    (a) => a[1],
    () => 1,
  );
  wrap(
    'drawArraysInstanced',
    (a) => a[2],
    (a) => a[3],
  );
  wrap(
    'drawElementsInstanced',
    (a) => a[1],
    (a) => a[4],
  );
  wrap(
    'drawRangeElements',
    (a) => a[3],
    () => 1,
  );
  const Observer = window.ResizeObserver;
  window.ResizeObserver = class extends Observer {
    constructor(callback) {
      super(callback);
      this.benchCallback = callback;
    }
    observe(target, options) {
      if (target instanceof HTMLCanvasElement) bench.observers.push({ target, observer: this });
      return super.observe(target, options);
    }
  };
}

/** In the page: the frame time of one canvas, its frames forced through its FrameLoop. */
export async function frameTimes({ index, frames, warmUp }) {
  const bench = window.__bench;
  const entry = bench.contexts.filter((c) => c.canvas.isConnected)[index];
  const canvas = entry?.canvas;
  const watch = bench.observers.find((o) => o.target === canvas);
  if (!entry || !watch) return null;
  const { gl } = entry;
  const pixel = new Uint8Array(4);
  const nextFrame = () => new Promise((done) => requestAnimationFrame(done));
  const resize = () => {
    const size = { inlineSize: canvas.clientWidth, blockSize: canvas.clientHeight };
    watch.observer.benchCallback(
      [
        {
          target: canvas,
          contentRect: canvas.getBoundingClientRect(),
          devicePixelContentBoxSize: [size],
          contentBoxSize: [size],
          borderBoxSize: [size],
        },
      ],
      watch.observer,
    );
  };
  const times = [];
  // The part of each frame spent in JavaScript (the scene's draw, until the GPU is waited for).
  const scripts = [];
  let triangles = 0,
    lines = 0,
    draws = 0,
    missed = 0;
  for (let i = 0; i < frames + warmUp; i++) {
    await nextFrame();
    let start = 0;
    // Queued before the loop's own callback, so it runs first in the next frame.
    requestAnimationFrame(() => {
      start = performance.now();
      entry.draws = entry.triangles = entry.lines = 0;
    });
    resize();
    let drawn = 0;
    await new Promise((done) =>
      requestAnimationFrame(() => {
        drawn = performance.now();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        done();
      }),
    );
    const end = performance.now();
    if (entry.draws === 0) {
      missed++;
      continue;
    }
    if (i < warmUp) continue;
    times.push(end - start);
    scripts.push(drawn - start);
    ({ triangles, lines, draws } = entry);
  }
  // The medians of successive batches of 10 frames: how much the machine's load moved the figure.
  const mid = (values) => [...values].sort((a, b) => a - b)[values.length >> 1];
  const batches = [];
  for (let i = 0; i + 10 <= times.length; i += 10) batches.push(mid(times.slice(i, i + 10)));
  times.sort((a, b) => a - b);
  scripts.sort((a, b) => a - b);
  return {
    batchMediansMs: batches,
    scriptMs: scripts.length ? scripts[scripts.length >> 1] : null,
    width: gl.drawingBufferWidth,
    height: gl.drawingBufferHeight,
    medianMs: times.length ? times[times.length >> 1] : null,
    p90Ms: times.length ? times[Math.floor(times.length * 0.9)] : null,
    frames: times.length,
    missed,
    drawsPerFrame: draws,
    triangles: Math.round(triangles),
    lines: Math.round(lines),
  };
}

/**
 * In the page: sizes demo canvas `index` (WebGL, on the page) to exactly 800×600 CSS px (content
 * box) and scrolls it into view; the others get their own size back (two canvases of 800×600 on
 * screen make each frame composite both: 17 ms more on SwiftShader). Returns the count.
 */
export function sizeCanvas(index) {
  const canvases = window.__bench.contexts.map((c) => c.canvas).filter((c) => c.isConnected);
  const size = {
    boxSizing: 'content-box',
    width: '800px',
    height: '600px',
    maxWidth: 'none',
    maxHeight: 'none',
    aspectRatio: 'auto',
  };
  canvases.forEach((canvas, i) => {
    for (const [key, value] of Object.entries(size)) canvas.style[key] = i === index ? value : '';
    canvas.style.transform = '';
  });
  // A canvas the grown one now covers (the exercise's two views side by side) moves just below
  // it: overlapping WebGL layers cost the compositor more than the page ever does.
  const grown = canvases[index]?.getBoundingClientRect();
  canvases.forEach((canvas, i) => {
    const box = canvas.getBoundingClientRect();
    const overlaps =
      grown && box.left < grown.right && grown.left < box.right && box.top < grown.bottom;
    if (i !== index && overlaps && box.bottom > grown.top) {
      canvas.style.transform = `translateY(${Math.ceil(grown.bottom - box.top + 8)}px)`;
    }
  });
  canvases[index]?.scrollIntoView();
  return canvases.length;
}

/**
 * In the page: live WebGL contexts (not lost), and how many of them draw on a canvas of the page
 * (the demos'); any other is a context a demo failed to give back.
 */
function liveContexts() {
  const live = window.__bench.contexts.filter((c) => !c.gl.isContextLost());
  return {
    live: live.length,
    onPage: live.filter((c) => c.canvas instanceof HTMLCanvasElement && c.canvas.isConnected)
      .length,
  };
}

async function waitForFirstDraw(page, timeout = 20000) {
  await page.waitForFunction(() => window.__bench.firstDraw !== null, null, { timeout });
}

/** Waits until no draw call for `quietMs` (an autoplaying animation ends), at most `limitMs`. */
async function settle(page, quietMs = 400, limitMs = 15000) {
  const started = Date.now();
  for (;;) {
    const since = await page.evaluate(() => performance.now() - (window.__bench.lastDraw ?? 0));
    if (since >= quietMs) return Date.now() - started;
    if (Date.now() - started > limitMs) return null;
    await page.waitForTimeout(Math.max(50, quietMs - since));
  }
}

async function heap(cdp) {
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  const counters = await cdp.send('Memory.getDOMCounters');
  return { heap: usedSize, documents: counters.documents, nodes: counters.nodes };
}

const median = (values) => {
  const sorted = values.filter((v) => v !== null).sort((a, b) => a - b);
  return sorted.length ? sorted[sorted.length >> 1] : null;
};

/** Navigation start → first draw call, in a new browser context (empty cache) for each of LOADS. */
async function coldFirstDraws(browser, url) {
  const firsts = [];
  for (let i = 0; i < LOADS; i++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    await context.addInitScript(instrument);
    const tab = await context.newPage();
    await tab.goto(url);
    await waitForFirstDraw(tab);
    firsts.push(await tab.evaluate(() => window.__bench.firstDraw));
    await context.close();
  }
  return firsts;
}

async function measurePage(browser, base, page) {
  const result = { page: page.name };
  // (c) First draw, cold: a new context (empty cache) per load.
  result.firstDrawRuns = await coldFirstDraws(browser, base + page.path);
  result.firstDrawMs = median(result.firstDrawRuns);

  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript(instrument);
  const tab = await context.newPage();
  const problems = [];
  tab.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') problems.push(m.text());
  });
  tab.on('pageerror', (e) => problems.push(String(e)));
  await tab.goto(base + page.path);
  await tab.waitForLoadState('load');
  await waitForFirstDraw(tab);
  // (b) Idle: once any autoplaying animation has ended, 2 s without input.
  result.settleMs = await settle(tab);
  const before = await tab.evaluate(() => window.__bench.draws);
  await tab.waitForTimeout(IDLE_MS);
  result.idleDraws = (await tab.evaluate(() => window.__bench.draws)) - before;
  // (a) Frame time of each stage canvas at 800×600.
  result.canvases = [];
  for (let index = 0, count = 1; index < count; index++) {
    count = await tab.evaluate(sizeCanvas, index);
    if (count === 0) break;
    await tab.waitForTimeout(150);
    result.canvases.push(
      await tab.evaluate(frameTimes, { index, frames: FRAMES, warmUp: WARM_UP }),
    );
  }
  const measured = result.canvases.filter((c) => c && c.medianMs !== null);
  result.frameMs = measured.length ? Math.max(...measured.map((c) => c.medianMs)) : null;
  result.triangles = measured.reduce((sum, c) => sum + c.triangles, 0);
  result.contexts = await tab.evaluate(liveContexts);
  result.problems = problems;
  await context.close();
  return result;
}

/** (d) Every page twice in one tab: heap after a forced GC, documents, live contexts. */
async function memoryWalk(browser, base, pages) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript(instrument);
  const tab = await context.newPage();
  const cdp = await context.newCDPSession(tab);
  const passes = [[], []];
  for (const pass of passes) {
    for (const page of pages) {
      await tab.goto(base + page.path);
      await waitForFirstDraw(tab);
      await settle(tab, 300, 8000);
      pass.push({
        page: page.name,
        // The first draw after a navigation in the same tab (warm: the renderer and its GPU
        // channel are already up), against the cold loads of the first table.
        firstDrawMs: await tab.evaluate(() => window.__bench.firstDraw),
        ...(await heap(cdp)),
        ...(await tab.evaluate(liveContexts)),
      });
    }
  }
  await context.close();
  return passes;
}

/** (d) On one plain page, `<rotation-demo>` added, drawn and removed `times` times. */
async function embedChurn(browser, base, times = 20) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript(instrument);
  const tab = await context.newPage();
  const warnings = [];
  tab.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') warnings.push(m.text());
  });
  tab.on('pageerror', (e) => warnings.push(String(e)));
  const cdp = await context.newCDPSession(tab);
  await tab.goto(base + '__bench/embed.html');
  await tab.waitForFunction(() => customElements.get('rotation-demo') !== undefined);
  const samples = [];
  for (let i = 0; i < times; i++) {
    const slide = i % 2 ? 'gimbal-lock' : 'rotations';
    await tab.evaluate((slug) => {
      const demo = document.createElement('rotation-demo');
      demo.setAttribute('slide', slug);
      demo.setAttribute('lang', 'en');
      document.body.append(demo);
    }, slide);
    const frame = tab.frameLocator('rotation-demo iframe');
    await frame.locator('.stage-canvas').waitFor();
    await tab.waitForFunction(() => {
      const f = document.querySelector('rotation-demo iframe');
      return f?.contentWindow?.__bench?.firstDraw != null;
    });
    await tab.evaluate(() => document.querySelector('rotation-demo').remove());
    await tab.waitForTimeout(100);
    const alive = async () => {
      await cdp.send('HeapProfiler.collectGarbage');
      return tab.evaluate(() => {
        const refs = window.__bench.embedded;
        const kept = refs.map((r) => r.deref()).filter(Boolean);
        return {
          made: refs.length,
          kept: kept.length,
          live: kept.filter((g) => !g.isContextLost()).length,
        };
      });
    };
    samples.push({ round: i + 1, ...(await heap(cdp)), ...(await alive()) });
  }
  await context.close();
  return { samples, warnings };
}

const EMBED_PAGE = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><link rel="icon" href="/favicon.svg"><title>Embed churn (bench)</title></head>
<body><h1>Course page</h1><script type="module" src="/rotation-demo.js"></script></body></html>`;

/**
 * The floor under every cold first draw: a page with nothing but a canvas, whose module makes a
 * WebGL2 context, links one program and draws one triangle. What it takes is the browser's (a new
 * renderer, its GPU channel, SwiftShader's first context), which no slide can go below.
 */
const FLOOR_PAGE = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><link rel="icon" href="/favicon.svg"><title>Floor (bench)</title></head>
<body><canvas width="800" height="600"></canvas><script type="module" src="/__bench/floor.js"></script></body></html>`;
const FLOOR_SCRIPT = `const gl = document.querySelector('canvas').getContext('webgl2');
const program = gl.createProgram();
for (const [type, source] of [
  [gl.VERTEX_SHADER, 'void main() { gl_Position = vec4(float(gl_VertexID % 2), float(gl_VertexID / 2), 0.0, 1.0); }'],
  [gl.FRAGMENT_SHADER, 'precision mediump float; out vec4 color; void main() { color = vec4(1.0); }'],
]) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, '#version 300 es\\n' + source);
  gl.compileShader(shader);
  gl.attachShader(program, shader);
}
gl.linkProgram(program);
gl.useProgram(program);
gl.drawArrays(gl.TRIANGLES, 0, 3);`;

/** Serves the bench's own pages: `embed.html` (a plain course page that loads only the custom element) and the floor. */
const BENCH_FILES = {
  '/__bench/embed.html': ['text/html', EMBED_PAGE],
  '/__bench/floor.html': ['text/html', FLOOR_PAGE],
  '/__bench/floor.js': ['text/javascript', FLOOR_SCRIPT],
};
const benchPages = {
  name: 'bench-pages',
  configurePreviewServer(server) {
    server.middlewares.use((req, res, next) => {
      const file = BENCH_FILES[req.url];
      if (!file) return next();
      res.setHeader('Content-Type', `${file[0]}; charset=utf-8`);
      res.end(file[1]);
    });
  },
};

const f = (value, digits = 1) =>
  value === null || value === undefined ? '—' : value.toFixed(digits);
const ok = (pass) => (pass ? 'yes' : '**no**');

function report(rows, walk, churn, floor) {
  const lines = [];
  lines.push(
    '| page | canvases | frame median (ms) | batches (ms) | JS (ms) | triangles | draws/frame | idle draws (2 s) | autoplay (ms) | first draw (ms) | pass |',
    '| ---- | -------: | ----------------: | -----------: | ------: | --------: | ----------: | ---------------: | ------------: | --------------: | :--: |',
  );
  const failures = [];
  for (const row of rows) {
    const canvases = row.canvases.filter(Boolean);
    // The slowest canvas's batches and script time (pages with two demos: the slower).
    const worst = canvases.reduce(
      (a, c) => (!a || (c.medianMs ?? 0) > (a.medianMs ?? 0) ? c : a),
      null,
    );
    const batches = worst?.batchMediansMs.length
      ? `${f(Math.min(...worst.batchMediansMs))}–${f(Math.max(...worst.batchMediansMs))}`
      : '—';
    const draws = canvases.reduce((s, c) => s + c.drawsPerFrame, 0);
    const miss = [];
    if (row.frameMs === null || row.frameMs > TARGETS.frameMs) miss.push('frame');
    if (row.idleDraws > TARGETS.idleDraws) miss.push('idle');
    if (row.firstDrawMs === null || row.firstDrawMs > TARGETS.firstDrawMs) miss.push('first draw');
    if (row.problems.length) miss.push('console');
    row.missed = miss;
    if (miss.length) failures.push(`${row.page}: ${miss.join(', ')}`);
    lines.push(
      `| ${row.page} | ${row.canvases.length} | ${f(row.frameMs, 2)} | ${batches} | ${f(worst?.scriptMs, 2)} | ${row.triangles} | ${draws} | ${row.idleDraws} | ${row.settleMs === null ? 'never stops' : row.settleMs < 500 ? '—' : row.settleMs} | ${f(row.firstDrawMs, 0)} | ${miss.length ? `**${miss.join(', ')}**` : 'yes'} |`,
    );
  }
  if (floor) {
    lines.push(
      '',
      `Floor, cold: a page that only draws one triangle (\`/__bench/floor.html\`) reaches its first ` +
        `draw in ${f(median(floor), 0)} ms (${floor.map((ms) => f(ms, 0)).join(', ')}); no page's ` +
        'cold first draw can be quicker.',
    );
  }
  const [first, second] = walk;
  if (first.length) {
    lines.push(
      '',
      '| page | first draw in the tab 1 / 2 (ms) | heap pass 1 (MB) | heap pass 2 (MB) | growth | documents 1 → 2 | live contexts 1 / 2 | demo canvases | pass |',
      '| ---- | -------------------------------: | ---------------: | ---------------: | -----: | --------------: | ------------------: | ------------: | :--: |',
    );
    for (let i = 0; i < first.length; i++) {
      const a = first[i],
        b = second[i];
      const growth = b.heap / a.heap - 1;
      const pass = growth <= TARGETS.heapGrowth && a.live === a.onPage && b.live === b.onPage;
      if (!pass) failures.push(`${a.page}: memory walk`);
      lines.push(
        `| ${a.page} | ${f(a.firstDrawMs, 0)} / ${f(b.firstDrawMs, 0)} | ${f(a.heap / 2 ** 20, 2)} | ${f(b.heap / 2 ** 20, 2)} | ${(growth * 100).toFixed(1)} % | ${a.documents} → ${b.documents} | ${a.live} / ${b.live} | ${a.onPage} | ${ok(pass)} |`,
      );
    }
  }
  if (churn) {
    const { samples, warnings } = churn;
    const base = samples[0];
    const last = samples[samples.length - 1];
    const growth = last.heap / base.heap - 1;
    const pass =
      last.live === 0 &&
      last.documents <= base.documents &&
      growth <= TARGETS.heapGrowth &&
      !warnings.length;
    if (!pass) failures.push('<rotation-demo> churn');
    lines.push(
      '',
      `\`<rotation-demo>\` added, drawn and removed ${samples.length} times on one page: ` +
        `contexts made ${last.made}, still reachable after GC ${last.kept}, alive ${last.live}; ` +
        `documents ${base.documents} → ${last.documents}; heap ${f(base.heap / 2 ** 20, 2)} → ` +
        `${f(last.heap / 2 ** 20, 2)} MB (${(growth * 100).toFixed(1)} %); console warnings ` +
        `${warnings.length}: ${ok(pass)}.`,
    );
  }
  return { table: lines.join('\n'), failures };
}

/** Measures the pages given on the command line (all by default), prints the tables, writes the JSON. */
async function main() {
  const pages = options.pick(demoPages());
  const server = await preview({
    root,
    logLevel: 'warn',
    preview: { port, strictPort: false },
    plugins: [benchPages],
  });
  const base = server.resolvedUrls?.local[0] ?? `http://localhost:${port}/`;
  const browser = await launchChromium([], gpu);
  let rows = [],
    walk = [[], []],
    churn = null,
    floor;
  try {
    floor = await coldFirstDraws(browser, `${base}__bench/floor.html`);
    for (const page of pages) {
      const row = await measurePage(browser, base, page);
      rows.push(row);
      process.stderr.write(
        `${page.name}: frame ${f(row.frameMs, 2)} ms, idle ${row.idleDraws}, first ${f(row.firstDrawMs, 0)} ms\n`,
      );
    }
    if (!options.has('--no-memory')) {
      walk = await memoryWalk(browser, base, pages);
      churn = await embedChurn(browser, base);
    }
  } finally {
    await browser.close();
    await new Promise((done) => server.httpServer.close(() => done()));
  }

  const { table, failures } = report(rows, walk, churn, floor);
  console.log(`Graphics: --gpu ${gpu}\n`);
  console.log(table);
  mkdirSync(resolve(root, 'bench/results'), { recursive: true });
  writeFileSync(
    resolve(root, 'bench/results/demos.json'),
    JSON.stringify(
      { targets: TARGETS, gpu, floorFirstDrawRuns: floor, pages: rows, walk, churn },
      null,
      2,
    ) + '\n',
  );
  if (failures.length) {
    console.log(`\nMissed: ${failures.join('; ')}`);
    if (options.strict) process.exitCode = 1;
  }
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) await main();
