/**
 * The limits of the OBJ reader, apart from it: the page states them before any file arrives, and
 * loads the reader itself (obj.ts) only when one does.
 */

/** The largest file the page reads (10 MB). */
export const OBJ_MAX_BYTES = 10 * 1024 * 1024;
/** The most triangles a model may have after triangulation (SwiftShader draws ~10k in 15 ms). */
export const OBJ_MAX_TRIANGLES = 200_000;
