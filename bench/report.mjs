#!/usr/bin/env node
/**
 * Prints the Markdown table of `npm run bench`: per operation, ours vs gl-matrix as a time ratio
 * (mean time ours / mean time gl-matrix; below 1 means ours is faster), then the allocation check.
 *
 * Reads bench/results/bench.json (written by `vitest bench --run --outputJson bench/results/bench.json`)
 * and bench/results/allocations.json (written by bench/allocations.bench.ts). Plain Node ESM with no
 * imports from src/, so it runs with `node bench/report.mjs` on Node 20.
 *
 *   node bench/report.mjs            print the tables
 *   node bench/report.mjs --strict   also exit 1 when a ratio exceeds the target or a call allocates
 *   node bench/report.mjs --target 1.25 --json results/bench.json   (the defaults)
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : fallback;
};
const strict = args.includes('--strict');
const target = Number(option('--target', '1.25'));
const benchPath = resolve(here, option('--json', 'results/bench.json'));
const allocationsPath = resolve(here, 'results/allocations.json');

/** Calls per bench iteration: POOL_SIZE in bench/pool.ts. */
const CALLS_PER_ITERATION = 1024;

if (!existsSync(benchPath)) {
  console.error(`No ${benchPath}: run "vitest bench --run --outputJson ${benchPath}" first.`);
  process.exit(2);
}
const report = JSON.parse(readFileSync(benchPath, 'utf8'));
const nsPerCall = (b) => (b.mean * 1e6) / CALLS_PER_ITERATION; // mean is in ms
const fmt = (x, digits = 2) => (Number.isFinite(x) ? x.toFixed(digits) : '–');

let failures = 0;
const lines = [];
let baseline;
lines.push(
  `| operation | ours (ns/call) | gl-matrix (ns/call) | ratio ours/gl-matrix | ≤ ${target}? |`,
  '| --- | ---: | ---: | ---: | :---: |',
);
for (const file of report.files) {
  for (const group of file.groups) {
    const byName = Object.fromEntries(group.benchmarks.map((b) => [b.name, b]));
    if (byName.baseline) baseline = byName.baseline;
    const ours = byName.ours;
    const theirs = byName['gl-matrix'];
    if (!ours || !theirs) continue;
    const ratio = ours.mean / theirs.mean;
    // The ratio's relative error, from the two relative margins of error (rme, in %).
    const ratioError = Math.hypot(ours.rme, theirs.rme);
    const pass = ratio <= target;
    if (!pass) failures++;
    const operation = group.fullName.split(' > ').pop();
    lines.push(
      `| ${operation} | ${fmt(nsPerCall(ours))} ±${fmt(ours.rme, 1)}% | ` +
        `${fmt(nsPerCall(theirs))} ±${fmt(theirs.rme, 1)}% | ` +
        `**${fmt(ratio)}** ±${fmt(ratioError, 1)}% | ${pass ? 'yes' : 'NO'} |`,
    );
  }
}
console.log('\n## Time per call, ours vs gl-matrix (Float64Array in and out)\n');
console.log(lines.join('\n'));
if (baseline) {
  console.log(
    `\nLoop overhead (two pool reads and an add, no call): ${fmt(nsPerCall(baseline))} ns/call, ` +
      'included in every figure above.',
  );
}

if (existsSync(allocationsPath)) {
  const allocations = JSON.parse(readFileSync(allocationsPath, 'utf8'));
  const allocating = allocations.rows.filter((row) => row.allocates && !row.name.startsWith('('));
  console.log(
    `\n## Heap allocation (${allocations.calls} calls per function, Node ${allocations.node})\n`,
  );
  console.log('| function | bytes/call | GCs during the calls | allocates? |');
  console.log('| --- | ---: | ---: | :---: |');
  for (const row of allocations.rows) {
    console.log(
      `| ${row.name} | ${fmt(row.bytesPerCall, 1)} | ${row.gcDuringCalls} | ${row.allocates ? 'YES' : 'no'} |`,
    );
  }
  console.log(
    allocating.length
      ? `\n${allocating.length} of ${allocations.rows.filter((row) => !row.name.startsWith('(')).length} out-first functions allocate.`
      : '\nNo out-first function allocates.',
  );
  failures += allocating.length;
} else {
  console.log(`\n(No ${allocationsPath}: the allocation check did not run.)`);
}

const framesPath = resolve(here, 'results/frames.json');
if (existsSync(framesPath)) {
  const frames = JSON.parse(readFileSync(framesPath, 'utf8'));
  console.log(`\n## Frame time at 800×600 (${frames[0]?.renderer ?? 'unknown renderer'})\n`);
  console.log(
    '| scene | multisampling | triangles | quaternion shader (ms) | matrix shader (ms) | ratio | < 8 ms? |',
  );
  console.log('| --- | --- | ---: | ---: | ---: | ---: | :---: |');
  for (const row of frames) {
    const ratio = row.quaternionMs / row.matrixMs;
    const fast = row.quaternionMs < 8;
    // The goals apply to what the site does (mode 'auto'); the forced-MSAA rows are for scale.
    if (row.mode === 'auto' && (!fast || ratio > 1.05)) failures++;
    const sampling = `${row.antialias ? '4× MSAA' : 'none'} (${row.mode === 'auto' ? 'site setting' : 'forced'})`;
    console.log(
      `| ${row.scene} | ${sampling} | ${row.triangles} | ` +
        `${fmt(row.quaternionMs)} | ${fmt(row.matrixMs)} | ${fmt(ratio, 3)} | ${fast ? 'yes' : 'NO'} |`,
    );
  }
  console.log('\nMedian over batches of 10 frames, each frame ended by a 1-pixel readPixels.');
} else {
  console.log(`\n(No ${framesPath}: the frame-time bench did not run.)`);
}

if (strict && failures > 0) process.exit(1);
