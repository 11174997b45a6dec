/**
 * The DOM side of url-state.ts, kept apart so the parsing stays pure: read the page's state from
 * `location.search`, write it back with `history.replaceState` (no new history entry), keeping the
 * site-wide keys (lang, embed, units) and the hash. Both take the window as an optional last
 * argument, for tests.
 */
import type { ParseResult, Schema, UrlState, Values } from './url-state';
import { mergeSearch } from './url-state';

export interface UrlWindow {
  readonly location: Pick<Location, 'href'>;
  readonly history: Pick<History, 'replaceState' | 'state'>;
}

/** `state.parse(location.search)`. */
export function readUrl<S extends Schema>(
  state: UrlState<S>,
  win: Pick<UrlWindow, 'location'> = window,
): ParseResult<S> {
  return state.parse(new URL(win.location.href).search);
}

/**
 * Replaces the page's query string with the reserved keys it had plus `state.serialize(values)`;
 * does nothing when the URL would not change. Returns the new relative URL.
 */
export function writeUrl<S extends Schema>(
  state: UrlState<S>,
  values: Partial<Values<S>>,
  win: UrlWindow = window,
): string {
  const url = new URL(win.location.href);
  const current = `${url.pathname}${url.search}${url.hash}`;
  const next = `${url.pathname}${mergeSearch(url.search, state.serialize(values))}${url.hash}`;
  if (next !== current) win.history.replaceState(win.history.state, '', next);
  return next;
}
