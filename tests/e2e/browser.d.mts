/** Types of browser.mjs. */
export declare const CHROMIUM_FLAGS: string[];

export interface FoundBrowser {
  /** undefined means Playwright's own browser. */
  readonly executablePath: string | undefined;
  readonly source: string;
}

export declare function findChromium(env?: NodeJS.ProcessEnv): FoundBrowser;
