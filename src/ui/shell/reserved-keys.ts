/**
 * Keys every page understands; a demo's schema never claims them and `parse` ignores them. In a
 * module of its own so the `<rotation-demo>` element reads them without loading the URL state code.
 */
export const RESERVED_KEYS = ['lang', 'embed', 'units'] as const;
export type ReservedKey = (typeof RESERVED_KEYS)[number];
