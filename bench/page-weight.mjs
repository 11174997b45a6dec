#!/usr/bin/env node
/**
 * What each page of the built site (`dist/`, from `vite build`) makes a browser download before its
 * demo can run: the classic scripts, the module entry with every module it imports statically
 * (followed through the chunks, not only the `modulepreload` hints), and the style sheets. Each file
 * is measured gzipped at level 9, as a static host would serve it, and summed per page. Fonts,
 * models and the chunks a page loads later (`import()`) are not initial weight and are left out.
 *
 *   node bench/page-weight.mjs            # the Markdown table
 *   node bench/page-weight.mjs --strict   # the same, exit code 1 if a page is over budget
 *   node bench/page-weight.mjs --json out.json
 *
 * Budgets (issue 10): JavaScript ≤ 40 KB gzip, CSS ≤ 15 KB gzip per page.
 */
import { readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, posix, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

export const BUDGET = { js: 40 * 1024, css: 15 * 1024 };

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..', 'dist');

function htmlPages(dir) {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return name === 'assets' ? [] : htmlPages(path);
    return name === 'index.html' ? [path] : [];
  });
}

const gzipCache = new Map();
function gzipped(file) {
  if (!gzipCache.has(file)) gzipCache.set(file, gzipSync(readFileSync(file), { level: 9 }).length);
  return gzipCache.get(file);
}

/** A URL path of the site (`/assets/x.js`, or relative to the page) as a file in dist/. */
function fileOf(url, fromFile) {
  const clean = url.split(/[?#]/)[0];
  if (clean.startsWith('/')) return join(root, clean);
  return resolve(dirname(fromFile), clean);
}

/** The relative specifiers a built module imports statically: `import … from "./x.js"`, `import "./x.js"`. */
export function staticImports(source) {
  const found = new Set();
  // Minified Rolldown output: import{a as b}from"./x.js"; import"./x.js"; export{…}from"./x.js".
  const pattern =
    /(?:^|[^\w$.])(?:import|export)\s*(?:[\w$*{}\s,]+?\s*from\s*)?["'](\.{1,2}\/[^"']+)["']/g;
  for (const match of source.matchAll(pattern)) found.add(match[1]);
  return [...found];
}

function moduleClosure(entry) {
  const seen = new Set();
  const walk = (file) => {
    if (seen.has(file)) return;
    seen.add(file);
    for (const specifier of staticImports(readFileSync(file, 'utf8'))) {
      walk(resolve(dirname(file), specifier));
    }
  };
  walk(entry);
  return seen;
}

export function pageWeight(page) {
  const html = readFileSync(page, 'utf8');
  const js = new Set();
  const css = new Set();
  for (const [tag] of html.matchAll(/<(?:script|link)\b[^>]*>/g)) {
    const src = /\b(?:src|href)="([^"]+)"/.exec(tag)?.[1];
    if (!src || /^[a-z]+:/i.test(src)) continue;
    const file = fileOf(src, page);
    if (tag.startsWith('<script')) {
      if (/type="module"/.test(tag)) moduleClosure(file).forEach((f) => js.add(f));
      else js.add(file);
    } else if (/rel="stylesheet"/.test(tag)) {
      css.add(file);
    } else if (/rel="modulepreload"/.test(tag)) {
      moduleClosure(file).forEach((f) => js.add(f));
    }
  }
  const sum = (files) => [...files].reduce((total, f) => total + gzipped(f), 0);
  return {
    page: posix
      .join('/', relative(root, dirname(page)).split('\\').join('/'), '/')
      .replace(/\/+$/, '/'),
    jsFiles: js.size,
    js: sum(js),
    css: sum(css),
  };
}

const kb = (bytes) => (bytes / 1024).toFixed(1);

function main(args) {
  let pages;
  try {
    pages = htmlPages(root).sort().map(pageWeight);
  } catch (error) {
    console.error(`No built site in ${root} (run \`npx vite build\` first): ${error.message}`);
    process.exit(2);
  }
  const over = pages.filter((p) => p.js > BUDGET.js || p.css > BUDGET.css);
  console.log(
    `\n### Initial weight per page (gzip), budget JS ≤ ${kb(BUDGET.js)} KB, CSS ≤ ${kb(BUDGET.css)} KB\n`,
  );
  console.log('| page | JS files | JS (KB) | CSS (KB) | within budget |');
  console.log('| --- | ---: | ---: | ---: | --- |');
  for (const p of pages) {
    const ok = p.js <= BUDGET.js && p.css <= BUDGET.css;
    console.log(
      `| ${p.page} | ${p.jsFiles} | ${kb(p.js)} | ${kb(p.css)} | ${ok ? 'yes' : '**no**'} |`,
    );
  }
  const largest = (key) => pages.reduce((a, b) => (b[key] > a[key] ? b : a));
  console.log(
    `\n${pages.length} pages; largest JS ${kb(largest('js').js)} KB (${largest('js').page}), ` +
      `largest CSS ${kb(largest('css').css)} KB (${largest('css').page}).`,
  );
  const jsonAt = args.indexOf('--json');
  if (jsonAt >= 0)
    writeFileSync(args[jsonAt + 1], JSON.stringify({ budget: BUDGET, pages }, null, 2));
  if (args.includes('--strict') && over.length > 0) {
    console.error(`Over budget: ${over.map((p) => p.page).join(', ')}`);
    process.exit(1);
  }
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main(process.argv.slice(2));
}
