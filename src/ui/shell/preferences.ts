/**
 * The reader's preferences, shared by every page: language (pt-BR by default, or English) and angle
 * units (degrees by default, or radians). Set by `?lang=` / `?units=`, remembered in localStorage,
 * and announced to whoever listens, so text and readouts follow at once. `public/boot.js` applies the
 * language before the first paint with the same rules.
 */

export type Language = 'pt' | 'en';
export type AngleUnits = 'deg' | 'rad';

const LANG_KEY = 'lesson.lang';
const UNITS_KEY = 'lesson.units';

type Listener = () => void;
const listeners = new Set<Listener>();

function stored(key: string): string | null {
  if (typeof localStorage === 'undefined') return null;
  try {
    return localStorage.getItem(key);
  } catch {
    return null;
  }
}

function store(key: string, value: string): void {
  try {
    localStorage.setItem(key, value);
  } catch {
    // Private mode or storage disabled: the choice lasts for this page only.
  }
}

function query(key: string): string | null {
  return typeof location === 'undefined' ? null : new URLSearchParams(location.search).get(key);
}

function initialLanguage(): Language {
  const asked = query('lang');
  // A language asked for by a link is remembered, so the next page (by any link) keeps it.
  if (asked === 'pt' || asked === 'en') {
    store(LANG_KEY, asked);
    return asked;
  }
  return stored(LANG_KEY) === 'en' ? 'en' : 'pt';
}

function initialUnits(): AngleUnits {
  const asked = query('units');
  if (asked === 'deg' || asked === 'rad') {
    store(UNITS_KEY, asked);
    return asked;
  }
  return stored(UNITS_KEY) === 'rad' ? 'rad' : 'deg';
}

// Read on first use (so the module also loads where there is no page, as in unit tests).
let language: Language | undefined;
let units: AngleUnits | undefined;

function applyLanguage(): void {
  if (typeof document !== 'undefined') {
    document.documentElement.lang = language === 'en' ? 'en' : 'pt-BR';
  }
}

export function getLanguage(): Language {
  if (language === undefined) {
    language = initialLanguage();
    applyLanguage();
  }
  return language;
}

export function getUnits(): AngleUnits {
  units ??= initialUnits();
  return units;
}

export function setLanguage(next: Language): void {
  if (next === getLanguage()) return;
  language = next;
  store(LANG_KEY, next);
  applyLanguage();
  for (const listener of listeners) listener();
}

export function setUnits(next: AngleUnits): void {
  if (next === getUnits()) return;
  units = next;
  store(UNITS_KEY, next);
  for (const listener of listeners) listener();
}

/** Calls `listener` whenever the language or the units change; returns the unsubscribe. */
export function onPreferencesChange(listener: Listener): () => void {
  listeners.add(listener);
  return () => listeners.delete(listener);
}

/** How many listeners are subscribed now (tests check that a disposed demo leaves none). */
export function preferenceListenerCount(): number {
  return listeners.size;
}
