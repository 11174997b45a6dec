#!/usr/bin/env node
/**
 * Lighthouse 12 on every page of the production build (`dist/`, from `vite build`), served by
 * `vite preview`, with the desktop preset, in the Chromium the end-to-end tests use (headless, WebGL
 * on SwiftShader). Prints the four category scores per page and the audits that fall short, and
 * writes bench/results/lighthouse.json (issue 10: performance ≥ 95, accessibility 100, best
 * practices ≥ 95).
 *
 *   npm run bench:lighthouse                       # every page: about half a minute each
 *   node bench/lighthouse.mjs --only rotations,arcball,title
 *   node bench/lighthouse.mjs --strict             # exit code 1 when a page misses a target
 *   node bench/lighthouse.mjs --runs 3             # each page 3 times, the median run kept
 *   node bench/lighthouse.mjs --paths offthread/main/,offthread/worker/   # any paths of dist/
 *   node bench/lighthouse.mjs --gpu driver         # SwiftShader as the GPU, as the tests run it
 *
 * Chromium runs as it does for a person on a machine without a GPU: software compositing, WebGL on
 * SwiftShader (`--gpu fallback`, the default; bench/chromium.mjs explains both modes).
 *
 * One browser serves every run: it is started with a remote-debugging port, and Lighthouse opens
 * a fresh tab per page through it (what its CLI does per run, without a browser start each time).
 */
import { spawn } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import lighthouse, { desktopConfig } from 'lighthouse';
import { preview } from 'vite';
import { benchFlags, chromiumExecutable, gpuMode } from './chromium.mjs';
import { benchOptions, demoPages } from './pages.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const options = benchOptions();
/** How Chromium draws: `--gpu fallback` (the default, as for a person without a GPU) or `driver`. */
const gpu = gpuMode();
const port = Number(process.env.BENCH_PORT ?? 4424);
const debuggingPort = port + 1;

export const TARGETS = { performance: 95, accessibility: 100, 'best-practices': 95 };
const CATEGORIES = ['performance', 'accessibility', 'best-practices', 'seo'];

/** `--paths a/,b/`: those paths of dist/ instead of the site's pages (bench/offthread.mjs uses it). */
const paths = options.value('--paths')?.split(',').filter(Boolean);
const pages = paths
  ? paths.map((path) => ({ name: path, path }))
  : options.pick([{ name: 'title', path: '' }, ...demoPages()]);
/**
 * Runs per page (`--runs N`, default 1). On a shared machine one page's performance score moves by
 * up to 25 points from run to run; Lighthouse's own advice is the median of several runs.
 */
const runs = Math.max(1, Math.floor(Number(options.value('--runs') ?? 1)) || 1);

/** Chromium with a debugging port, as Lighthouse's own launcher starts it; resolves once it listens. */
async function startChromium() {
  const profile = mkdtempSync(join(tmpdir(), 'lighthouse-'));
  const child = spawn(
    chromiumExecutable(),
    [
      '--headless=new',
      ...benchFlags(gpu),
      `--remote-debugging-port=${debuggingPort}`,
      `--user-data-dir=${profile}`,
      '--disable-extensions',
      '--no-default-browser-check',
      'about:blank',
    ],
    { stdio: ['ignore', 'ignore', 'pipe'] },
  );
  await new Promise((done, fail) => {
    let log = '';
    child.stderr.on('data', (chunk) => {
      log += chunk;
      if (log.includes('DevTools listening on')) done();
    });
    child.on('exit', (code) => fail(new Error(`Chromium exited (${code}):\n${log}`)));
  });
  return {
    async stop() {
      const exited = new Promise((done) => child.once('exit', done));
      child.kill();
      await exited;
      try {
        rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 200 });
      } catch {
        // Chromium's helper processes can outlive it and keep writing; the OS clears tmp later.
      }
    },
  };
}

/** One row of an audit's details, without the screenshots and long snippets. */
function brief(item) {
  const out = {};
  for (const [key, value] of Object.entries(item)) {
    if (value && typeof value === 'object') {
      if (value.type === 'node') out[key] = value.selector ?? value.snippet?.slice(0, 120);
      else if (value.type === 'source-location') out[key] = `${value.url}:${value.line}`;
      else if (!Array.isArray(value)) continue;
    } else out[key] = value;
  }
  return out;
}

function summary(lhr) {
  const scores = Object.fromEntries(
    CATEGORIES.map((id) => [id, Math.round((lhr.categories[id]?.score ?? 0) * 100)]),
  );
  // The audits that count in a category and did not pass, with what Lighthouse says of them.
  const failing = [];
  for (const id of CATEGORIES) {
    for (const ref of lhr.categories[id]?.auditRefs ?? []) {
      const audit = lhr.audits[ref.id];
      if (!audit || audit.score === null || audit.score >= 0.9) continue;
      if (audit.scoreDisplayMode === 'notApplicable' || audit.scoreDisplayMode === 'manual')
        continue;
      failing.push({
        category: id,
        id: ref.id,
        weight: ref.weight,
        score: audit.score,
        value: audit.displayValue ?? '',
        title: audit.title,
        // What it points at (the elements that shifted, the scripts that ran…), first few rows.
        items: (audit.details?.items ?? []).slice(0, 6).map(brief),
      });
    }
  }
  const metrics = Object.fromEntries(
    [
      'first-contentful-paint',
      'largest-contentful-paint',
      'total-blocking-time',
      'cumulative-layout-shift',
      'speed-index',
    ].map((id) => [id, lhr.audits[id]?.numericValue ?? null]),
  );
  // Where the main thread's time went, whatever the scores (the tasks over 50 ms make the TBT).
  const longTasks = (lhr.audits['long-tasks']?.details?.items ?? []).slice(0, 8).map(brief);
  const bootup = (lhr.audits['bootup-time']?.details?.items ?? []).slice(0, 6).map(brief);
  const mainThread = (lhr.audits['mainthread-work-breakdown']?.details?.items ?? []).map(brief);
  return { scores, failing, metrics, longTasks, bootup, mainThread, warnings: lhr.runWarnings };
}

const server = await preview({ root, logLevel: 'warn', preview: { port, strictPort: false } });
const base = server.resolvedUrls?.local[0] ?? `http://localhost:${port}/`;
const browser = await startChromium();
const rows = [];
try {
  // One unscored run first: the browser's first page also pays for starting its GPU process
  // (SwiftShader here), a long task of about a second that would land on whichever page came first.
  await lighthouse(
    base,
    { port: debuggingPort, output: 'json', logLevel: 'error', onlyCategories: ['performance'] },
    desktopConfig,
  );
  for (const page of pages) {
    const started = Date.now();
    const results = [];
    for (let run = 0; run < runs; run++) {
      const result = await lighthouse(
        base + page.path,
        { port: debuggingPort, output: 'json', logLevel: 'error', onlyCategories: CATEGORIES },
        desktopConfig,
      );
      if (!result) throw new Error(`Lighthouse gave no result for ${page.name}`);
      results.push(summary(result.lhr));
    }
    // The run with the median performance score stands for the page; every run's score is kept.
    const ranked = [...results].sort((a, b) => a.scores.performance - b.scores.performance);
    const median = ranked[Math.floor((ranked.length - 1) / 2)];
    const performanceRuns = results.map((r) => r.scores.performance);
    const row = { page: page.name, url: base + page.path, performanceRuns, ...median };
    rows.push(row);
    process.stderr.write(
      `${page.name}: ${CATEGORIES.map((c) => row.scores[c]).join(' / ')}` +
        `${runs > 1 ? ` (performance runs ${performanceRuns.join(', ')})` : ''}` +
        ` (${((Date.now() - started) / 1000).toFixed(0)} s)\n`,
    );
  }
} finally {
  await browser.stop();
  await new Promise((done) => server.httpServer.close(() => done()));
}

const lines = [
  `| page | performance${runs > 1 ? ` (median of ${runs}; runs)` : ''} | accessibility | best practices | SEO | LCP (ms) | TBT (ms) | CLS | pass |`,
  '| ---- | ----------: | ------------: | -------------: | --: | -------: | -------: | --: | :--: |',
];
const missed = [];
for (const row of rows) {
  const short = Object.entries(TARGETS).filter(([id, min]) => row.scores[id] < min);
  if (short.length) missed.push(row.page);
  const m = row.metrics;
  lines.push(
    `| ${row.page} | ${row.scores.performance}${runs > 1 ? ` (${row.performanceRuns.join(', ')})` : ''} | ${row.scores.accessibility} | ${row.scores['best-practices']} | ${row.scores.seo} | ` +
      `${Math.round(m['largest-contentful-paint'] ?? 0)} | ${Math.round(m['total-blocking-time'] ?? 0)} | ` +
      `${(m['cumulative-layout-shift'] ?? 0).toFixed(3)} | ${short.length ? `**${short.map(([id]) => id).join(', ')}**` : 'yes'} |`,
  );
}
console.log(`Graphics: --gpu ${gpu}\n`);
console.log(lines.join('\n'));
const audits = new Map();
for (const row of rows) {
  for (const audit of row.failing) {
    const key = `${audit.category}: ${audit.title} (${audit.id})`;
    audits.set(key, [
      ...(audits.get(key) ?? []),
      `${row.page}${audit.value ? ` ${audit.value}` : ''}`,
    ]);
  }
}
if (audits.size) {
  console.log('\nAudits below 0.9:');
  for (const [key, where] of audits) console.log(`- ${key}: ${where.join(', ')}`);
}
mkdirSync(resolve(root, 'bench/results'), { recursive: true });
writeFileSync(
  resolve(root, paths ? 'bench/results/lighthouse-paths.json' : 'bench/results/lighthouse.json'),
  JSON.stringify({ targets: TARGETS, gpu, runs, pages: rows }, null, 2) + '\n',
);
if (missed.length) {
  console.log(`\nMissed: ${missed.join(', ')}`);
  if (options.strict) process.exitCode = 1;
}
