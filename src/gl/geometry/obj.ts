/**
 * A small reader for Wavefront OBJ files, enough for the student's own model on the arcball:
 * vertices (`v x y z [w]`, or `v x y z r g b` with colours), optional normals (`vn`), texture
 * coordinates (`vt`, read only so indices can be checked), and faces (`f`) in the forms `v`,
 * `v/vt`, `v//vn` and `v/vt/vn`, with negative (relative) indices. Polygons become triangle fans.
 * Statements that draw nothing here (objects, groups, materials, smoothing, lines, free-form
 * curves) are skipped; anything else is refused with its line number, so a file that is not OBJ
 * never turns into a wrong picture.
 *
 * The mesh comes out flat-shaded like the lesson's own (each triangle its own vertices), centred on
 * its bounding box and scaled to a bounding radius of 1; without colours in the file, each face is
 * tinted by its normal in the model's own frame (x red, y green, z blue), so its orientation reads.
 * No DOM and no language here: problems are data, the page words them.
 */
import type { Mesh } from './mesh';
import { OBJ_MAX_TRIANGLES } from './obj-limits';

export { OBJ_MAX_BYTES, OBJ_MAX_TRIANGLES } from './obj-limits';

export type ObjProblem =
  /** A line that is not an OBJ statement. */
  | { readonly kind: 'statement'; readonly line: number; readonly text: string }
  /** A `v`, `vn` or `vt` whose numbers are missing, extra or not numbers. */
  | { readonly kind: 'numbers'; readonly line: number; readonly text: string }
  /** A face corner that is not `v`, `v/vt`, `v//vn` or `v/vt/vn` with whole, non-zero indices. */
  | { readonly kind: 'corner'; readonly line: number; readonly text: string }
  /** A face index pointing at no vertex (yet): OBJ indices count from 1, or back from −1. */
  | {
      readonly kind: 'index';
      readonly line: number;
      readonly index: number;
      readonly what: 'v' | 'vt' | 'vn';
      readonly count: number;
    }
  /** A face with fewer than three corners. */
  | { readonly kind: 'face'; readonly line: number; readonly text: string }
  /** More triangles than `OBJ_MAX_TRIANGLES`, found at this line. */
  | { readonly kind: 'triangles'; readonly line: number; readonly limit: number }
  /** No face at all. */
  | { readonly kind: 'empty' }
  /** The faces' vertices have no size (all one point) or coordinates too large to scale. */
  | { readonly kind: 'extent' };

export type ObjResult =
  | {
      readonly ok: true;
      readonly mesh: Mesh;
      /** Triangles after triangulation (degenerate ones included, as the file has them). */
      readonly triangles: number;
      /** `v` statements read. */
      readonly vertices: number;
    }
  | { readonly ok: false; readonly problem: ObjProblem };

/** Statements that draw nothing on the arcball, skipped silently. */
const SKIPPED = new Set([
  'o',
  'g',
  's',
  'mg',
  'usemtl',
  'mtllib',
  'usemap',
  'maplib',
  'lod',
  'bevel',
  'c_interp',
  'd_interp',
  'shadow_obj',
  'trace_obj',
  'l',
  'p',
  'vp',
  'cstype',
  'deg',
  'bmat',
  'step',
  'curv',
  'curv2',
  'surf',
  'parm',
  'trim',
  'hole',
  'scrv',
  'sp',
  'end',
  'con',
]);

const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;
const CORNER = /^([+-]?\d+)(?:\/([+-]?\d*)(?:\/([+-]?\d+))?)?$/;

/** A line as a message may quote it: printable, at most 60 characters. */
function excerpt(line: string): string {
  const printable = line.replace(/[\p{Cc}\ufffd]/gu, '').trim();
  const chars = Array.from(printable);
  return chars.length > 60 ? `${chars.slice(0, 60).join('')}…` : printable;
}

function readNumbers(tokens: readonly string[], out: number[]): boolean {
  for (const token of tokens) {
    if (!NUMBER.test(token)) return false;
    const value = Number(token);
    if (!Number.isFinite(value)) return false;
    out.push(value);
  }
  return true;
}

/** An OBJ index (1-based, or negative counting back from the last) as a 0-based one, or −1. */
function resolve(index: number, count: number): number {
  const resolved = index > 0 ? index - 1 : count + index;
  return index !== 0 && resolved >= 0 && resolved < count ? resolved : -1;
}

/** Reads OBJ text into a centred, unit-radius, flat-shaded mesh, or says what is wrong, and where. */
export function parseObj(text: string, maxTriangles = OBJ_MAX_TRIANGLES): ObjResult {
  const positions: number[] = [];
  /** Per `v`: its colour, or NaN in the first slot when the file gave none. */
  const vertexColors: number[] = [];
  const normals: number[] = [];
  let textureCount = 0;
  /** Per triangle corner: position index, normal index (−1 for none). */
  const cornerPositions: number[] = [];
  const cornerNormals: number[] = [];
  let triangles = 0;
  let anyColor = false;
  const numbers: number[] = [];
  const face: { v: number; vn: number }[] = [];

  const lines = text.split(/\r\n|\n|\r/);
  for (let i = 0; i < lines.length; i++) {
    const lineNumber = i + 1;
    let line = lines[i] as string;
    // A backslash at the end of a line continues the statement on the next one.
    while (line.endsWith('\\') && i + 1 < lines.length) {
      i++;
      line = `${line.slice(0, -1)} ${lines[i] as string}`;
    }
    const hash = line.indexOf('#');
    const body = (hash >= 0 ? line.slice(0, hash) : line).trim();
    if (body === '') continue;
    const tokens = body.split(/\s+/);
    const keyword = tokens[0] as string;
    const rest = tokens.slice(1);
    numbers.length = 0;
    switch (keyword) {
      case 'v': {
        // x y z, x y z w, or x y z r g b (a common extension for vertex colours).
        if (![3, 4, 6].includes(rest.length) || !readNumbers(rest, numbers))
          return fail({ kind: 'numbers', line: lineNumber, text: excerpt(body) });
        const w = rest.length === 4 ? (numbers[3] as number) : 1;
        if (w === 0) return fail({ kind: 'numbers', line: lineNumber, text: excerpt(body) });
        positions.push(
          (numbers[0] as number) / w,
          (numbers[1] as number) / w,
          (numbers[2] as number) / w,
        );
        if (rest.length === 6) {
          anyColor = true;
          vertexColors.push(...numbers.slice(3, 6).map((c) => Math.min(1, Math.max(0, c))));
        } else vertexColors.push(NaN, NaN, NaN);
        break;
      }
      case 'vn':
        if (rest.length !== 3 || !readNumbers(rest, numbers))
          return fail({ kind: 'numbers', line: lineNumber, text: excerpt(body) });
        normals.push(...numbers);
        break;
      case 'vt':
        if (rest.length < 1 || rest.length > 3 || !readNumbers(rest, numbers))
          return fail({ kind: 'numbers', line: lineNumber, text: excerpt(body) });
        textureCount++;
        break;
      case 'f': {
        if (rest.length < 3) return fail({ kind: 'face', line: lineNumber, text: excerpt(body) });
        face.length = 0;
        const vertexCount = positions.length / 3;
        const normalCount = normals.length / 3;
        for (const corner of rest) {
          const match = CORNER.exec(corner);
          if (!match) return fail({ kind: 'corner', line: lineNumber, text: excerpt(corner) });
          const [, vText = '', vtText, vnText] = match;
          // `1/` names a texture coordinate and gives none.
          if (vtText === '' && vnText === undefined)
            return fail({ kind: 'corner', line: lineNumber, text: excerpt(corner) });
          // Each index given must point at something read before this line.
          const references = [
            ['v', vText, vertexCount],
            ['vt', vtText, textureCount],
            ['vn', vnText, normalCount],
          ] as const;
          const resolved = [-1, -1, -1];
          for (const [k, [what, text, count]] of references.entries()) {
            if (text === undefined || text === '') continue;
            resolved[k] = resolve(Number(text), count);
            if ((resolved[k] as number) < 0)
              return fail({ kind: 'index', line: lineNumber, index: Number(text), what, count });
          }
          face.push({ v: resolved[0] as number, vn: resolved[2] as number });
        }
        if (triangles + face.length - 2 > maxTriangles)
          return fail({ kind: 'triangles', line: lineNumber, limit: maxTriangles });
        // A fan from the first corner.
        const first = face[0] as { v: number; vn: number };
        for (let k = 1; k + 1 < face.length; k++) {
          const b = face[k] as { v: number; vn: number };
          const c = face[k + 1] as { v: number; vn: number };
          cornerPositions.push(first.v, b.v, c.v);
          cornerNormals.push(first.vn, b.vn, c.vn);
          triangles++;
        }
        break;
      }
      default:
        if (!SKIPPED.has(keyword))
          return fail({ kind: 'statement', line: lineNumber, text: excerpt(body) });
    }
  }
  if (triangles === 0) return fail({ kind: 'empty' });
  const mesh = buildMesh(positions, anyColor ? vertexColors : null, normals, {
    positions: cornerPositions,
    normals: cornerNormals,
  });
  if (!mesh) return fail({ kind: 'extent' });
  return { ok: true, mesh, triangles, vertices: positions.length / 3 };
}

function fail(problem: ObjProblem): ObjResult {
  return { ok: false, problem };
}

/**
 * The triangles as a flat-shaded mesh, centred on the bounding box of the vertices they use and
 * scaled to bounding radius 1. A triangle whose file normals point against its winding is turned
 * over, so culling keeps the side the file meant to show. Null when there is no size to scale.
 */
function buildMesh(
  positions: readonly number[],
  colors: readonly number[] | null,
  normals: readonly number[],
  corners: { positions: readonly number[]; normals: readonly number[] },
): Mesh | null {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (const index of corners.positions) {
    for (let k = 0; k < 3; k++) {
      const value = positions[3 * index + k] as number;
      if (value < (min[k] as number)) min[k] = value;
      if (value > (max[k] as number)) max[k] = value;
    }
  }
  const centre = [0, 1, 2].map((k) => ((min[k] as number) + (max[k] as number)) / 2);
  let radius = 0;
  for (const index of corners.positions) {
    const dx = (positions[3 * index] as number) - (centre[0] as number);
    const dy = (positions[3 * index + 1] as number) - (centre[1] as number);
    const dz = (positions[3 * index + 2] as number) - (centre[2] as number);
    radius = Math.max(radius, Math.sqrt(dx * dx + dy * dy + dz * dz));
  }
  if (!(radius > 0) || !Number.isFinite(radius)) return null;

  const count = corners.positions.length;
  const outPositions = new Float32Array(3 * count);
  const outNormals = new Float32Array(3 * count);
  const outColors = new Float32Array(3 * count);
  const unit = new Float64Array(positions.length);
  for (let i = 0; i < positions.length; i++)
    unit[i] = ((positions[i] as number) - (centre[i % 3] as number)) / radius;
  const at = (array: ArrayLike<number>, i: number) => array[i] as number;
  for (let t = 0; t < count; t += 3) {
    const a = 3 * at(corners.positions, t),
      b = 3 * at(corners.positions, t + 1),
      c = 3 * at(corners.positions, t + 2);
    const ux = at(unit, b) - at(unit, a),
      uy = at(unit, b + 1) - at(unit, a + 1),
      uz = at(unit, b + 2) - at(unit, a + 2);
    const vx = at(unit, c) - at(unit, a),
      vy = at(unit, c + 1) - at(unit, a + 1),
      vz = at(unit, c + 2) - at(unit, a + 2);
    let nx = uy * vz - uz * vy,
      ny = uz * vx - ux * vz,
      nz = ux * vy - uy * vx;
    const length = Math.sqrt(nx * nx + ny * ny + nz * nz);
    if (length > 0) {
      nx /= length;
      ny /= length;
      nz /= length;
    } else {
      nx = 0;
      ny = 0;
      nz = 1;
    }
    // The file's normals, when every corner has one: they decide which side is the front.
    const fileNormals = [0, 1, 2].every((k) => at(corners.normals, t + k) >= 0);
    let order = [0, 1, 2];
    if (fileNormals) {
      let sx = 0,
        sy = 0,
        sz = 0;
      for (let k = 0; k < 3; k++) {
        const n = 3 * at(corners.normals, t + k);
        sx += at(normals, n);
        sy += at(normals, n + 1);
        sz += at(normals, n + 2);
      }
      if (sx * nx + sy * ny + sz * nz < 0) {
        order = [0, 2, 1];
        nx = -nx;
        ny = -ny;
        nz = -nz;
      }
    }
    for (let k = 0; k < 3; k++) {
      const corner = t + (order[k] as number);
      const out = 3 * (t + k);
      const index = at(corners.positions, corner);
      outPositions.set(unit.subarray(3 * index, 3 * index + 3), out);
      // Smooth normals from the file where given (normalized: files do not always), else the face's.
      let mx = nx,
        my = ny,
        mz = nz;
      if (fileNormals) {
        const n = 3 * at(corners.normals, corner);
        const fx = at(normals, n),
          fy = at(normals, n + 1),
          fz = at(normals, n + 2);
        const fileLength = Math.sqrt(fx * fx + fy * fy + fz * fz);
        if (fileLength > 0 && Number.isFinite(fileLength)) {
          mx = fx / fileLength;
          my = fy / fileLength;
          mz = fz / fileLength;
        }
      }
      outNormals[out] = mx;
      outNormals[out + 1] = my;
      outNormals[out + 2] = mz;
      if (colors && !Number.isNaN(at(colors, 3 * index))) {
        outColors[out] = at(colors, 3 * index);
        outColors[out + 1] = at(colors, 3 * index + 1);
        outColors[out + 2] = at(colors, 3 * index + 2);
      } else {
        outColors[out] = 0.55 + 0.35 * nx;
        outColors[out + 1] = 0.55 + 0.35 * ny;
        outColors[out + 2] = 0.55 + 0.35 * nz;
      }
    }
  }
  const indices = count > 65535 ? new Uint32Array(count) : new Uint16Array(count);
  for (let i = 0; i < count; i++) indices[i] = i;
  return {
    positions: outPositions,
    normals: outNormals,
    colors: outColors,
    indices,
    mode: 'triangles',
  };
}
