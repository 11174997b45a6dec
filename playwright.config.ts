import { defineConfig } from '@playwright/test';
import { CHROMIUM_FLAGS, findChromium } from './tests/e2e/browser.mjs';

const browser = findChromium();
/** E2E_PORT lets two checkouts run their end-to-end tests side by side. */
const port = Number(process.env.E2E_PORT ?? 4173);

export default defineConfig({
  testDir: 'tests/e2e',
  testMatch: '**/*.spec.ts',
  fullyParallel: true,
  workers: 2,
  forbidOnly: !!process.env.CI,
  retries: 0,
  // SwiftShader on two cores: a slide's walk (axe included) can take tens of seconds. These are
  // tolerances for a slow machine, not speed checks (speed is measured by `npm run bench`).
  timeout: 120_000,
  expect: { timeout: 15_000 },
  reporter: process.env.CI ? [['list']] : [['list'], ['html', { open: 'never' }]],
  use: {
    baseURL: `http://localhost:${port}/`,
    viewport: { width: 1280, height: 800 },
    // The built site registers a service worker that precaches every file: only the offline test
    // (offline.spec.ts) lets it run, so no other test pays for the download or reads a cache.
    serviceWorkers: 'block',
    launchOptions: {
      ...(browser.executablePath ? { executablePath: browser.executablePath } : {}),
      args: CHROMIUM_FLAGS,
    },
  },
  // The built site (`npm run test:e2e` builds first), as a static host would serve it.
  webServer: {
    command: `npx vite preview --mode test --port ${port} --strictPort --bypass-lock`,
    url: `http://localhost:${port}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 30_000,
  },
});
