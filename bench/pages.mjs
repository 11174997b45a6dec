/** The site's pages and the command line of the page benches (demos.mjs, lighthouse.mjs). */
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

/** In the lesson's order: the slugs of src/slides/manifest.ts, then the playground. */
export function demoPages() {
  const manifest = readFileSync(resolve(root, 'src/slides/manifest.ts'), 'utf8');
  const slugs = [...manifest.matchAll(/^\s+slug: '([a-z0-9-]+)'/gm)].map((m) => m[1]);
  return [
    ...slugs.map((slug) => ({ name: slug, path: `slides/${slug}/` })),
    { name: 'playground', path: 'playground/' },
  ];
}

/**
 * `--strict` (exit code 1 on a missed target), `--only a,b` (those pages only) and any other flag,
 * with or without a value (`--runs 3`), from argv.
 */
export function benchOptions(argv = process.argv.slice(2)) {
  /** The word after `flag`, or undefined when the flag is absent. */
  const value = (flag) => {
    const at = argv.indexOf(flag);
    return at >= 0 ? (argv[at + 1] ?? '') : undefined;
  };
  const listed = value('--only');
  const only = listed === undefined ? null : new Set(listed.split(',').filter(Boolean));
  return {
    strict: argv.includes('--strict'),
    has: (flag) => argv.includes(flag),
    value,
    pick: (pages) => pages.filter((page) => !only || only.has(page.name)),
  };
}
