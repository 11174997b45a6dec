import { defineConfig } from 'vite';
import { slidePages } from './build/slide-pages.ts';

const root = import.meta.dirname;

/** `BASE=/repo-name/ npm run build` hosts the site under a sub-folder (GitHub Pages). */
function base(): string {
  const value = process.env.BASE ?? '/';
  return value.endsWith('/') ? value : `${value}/`;
}

export default defineConfig({
  root,
  base: base(),
  plugins: [slidePages(root)],
  build: { target: 'es2022', sourcemap: true },
  server: { port: 5173 },
  preview: { port: 4173, strictPort: true },
});
