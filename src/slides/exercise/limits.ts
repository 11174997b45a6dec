/** How big a student's shader may be, in the editor and in a link; read before the editor loads. */

/** The largest source accepted, in bytes of UTF-8. */
export const MAX_SOURCE_BYTES = 20 * 1024;
/** The longest link parameter read: a full-size source never compresses worse than this. */
export const MAX_LINK_CHARS = Math.ceil((MAX_SOURCE_BYTES * 4) / 3) + 64;
