/**
 * A demo's state in the address: read once when the page opens (what could not be used is shown as
 * a notice, never a broken page), then written back, debounced, as the reader changes things.
 */
import type { DemoContext } from '../shell/shell';
import type { Schema, UrlState, Values } from './url-state';
import { readUrl, writeUrl } from './url-state-dom';

type Mutable<T> = { -readonly [K in keyof T]: T[K] };

declare global {
  interface Window {
    /**
     * Set in test builds (`--mode test`) only: each bound state's keys and field types, so the
     * end-to-end drills can write malformed values for the keys a page really reads.
     */
    urlStateTest?: Record<string, string>[];
  }
}

export interface BoundState<S extends Schema> {
  /** The current values; the demo changes them, then calls `save`. */
  readonly values: Mutable<Values<S>>;
  /** Writes the values into the address (replaceState, at most every 150 ms). */
  save(): void;
}

export function bindUrlState<S extends Schema>(
  state: UrlState<S>,
  context: DemoContext,
): BoundState<S> {
  if (import.meta.env.MODE === 'test' && typeof window !== 'undefined') {
    const fields = Object.entries(state.schema).map(([key, field]) => [key, field.type]);
    (window.urlStateTest ??= []).push(Object.fromEntries(fields));
  }
  const { values, notices } = readUrl(state);
  if (notices.length > 0) context.showNotices(notices.map((notice) => notice.message));
  const current = { ...values } as Mutable<Values<S>>;
  let timer = 0;
  const write = () => {
    window.clearTimeout(timer);
    pending.delete(write);
    writeUrl(state, current);
  };
  return {
    values: current,
    save() {
      window.clearTimeout(timer);
      pending.add(write);
      timer = window.setTimeout(write, 150);
    },
  };
}

/** Writes still waiting out their 150 ms, by demo. */
const pending = new Set<() => void>();

/**
 * Writes every waiting change into the address now: whatever reads `location.href` (the copy-link
 * button) must see the last change, even one made a moment ago.
 */
export function flushUrlState(): void {
  [...pending].forEach((write) => write());
}
