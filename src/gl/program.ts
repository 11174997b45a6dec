/**
 * Building shader programs with errors a student can act on: the shader's name, its source with
 * line numbers, and the driver's message under the line it is about (as twgl and PicoGL do).
 */
import quatChunk from '../../shaders/quat.glsl?raw';
import { ATTRIBUTES } from './buffers';

/** Chunks a shader may pull in with a line `#include "name"` (GLSL has no includes of its own). */
const CHUNKS: Readonly<Record<string, string>> = { 'quat.glsl': quatChunk };

/** Pastes `#include "name"` lines with their chunk, so the driver sees one plain source. */
export function resolveIncludes(
  source: string,
  chunks: Readonly<Record<string, string>> = CHUNKS,
): string {
  return source.replace(/^[ \t]*#include\s+"([^"]+)"[ \t]*$/gm, (_, name: string) => {
    const chunk = chunks[name];
    if (chunk === undefined) throw new Error(`Unknown shader include "${name}".`);
    return chunk.trimEnd();
  });
}

/** A compile or link failure, with everything needed to find the mistake. */
export class ShaderError extends Error {
  override readonly name = 'ShaderError';
  constructor(
    /** Which shader or program failed, e.g. "quat-rotate.vert". */
    readonly shaderName: string,
    /** 'vertex', 'fragment' or 'link'. */
    readonly stage: 'vertex' | 'fragment' | 'link',
    /** The driver's log, as it came. */
    readonly log: string,
    /** The source the driver compiled (after includes), or '' for a link error. */
    readonly source: string,
    /** Line numbers (1-based) the log points at. */
    readonly lines: readonly number[],
  ) {
    super(formatShaderError(shaderName, stage, log, source));
  }
}

/**
 * The line numbers a driver log refers to. ANGLE and most drivers write "ERROR: 0:12: …"; some
 * write "0(12) : error …".
 */
export function errorLines(log: string): number[] {
  const lines = new Set<number>();
  for (const match of log.matchAll(/(?:ERROR|WARNING):\s*\d+:(\d+):|^\s*\d+\((\d+)\)\s*:/gim)) {
    const line = Number(match[1] ?? match[2]);
    if (line > 0) lines.add(line);
  }
  return [...lines].sort((a, b) => a - b);
}

/** The message of a ShaderError: name, then the source numbered, each log entry under its line. */
export function formatShaderError(
  shaderName: string,
  stage: 'vertex' | 'fragment' | 'link',
  log: string,
  source: string,
): string {
  const heading =
    stage === 'link'
      ? `Shader program "${shaderName}" failed to link:`
      : `The ${stage} shader "${shaderName}" failed to compile:`;
  if (!source) return `${heading}\n${log.trim()}`;
  const byLine = new Map<number, string[]>();
  const unplaced: string[] = [];
  const lineCount = source.split('\n').length;
  for (const entry of log.split('\n').filter((l) => l.trim() !== '')) {
    const [line] = errorLines(entry);
    if (line === undefined || line > lineCount) unplaced.push(entry.trim());
    else byLine.set(line, [...(byLine.get(line) ?? []), entry.trim()]);
  }
  const width = String(source.split('\n').length).length;
  const numbered = source.split('\n').flatMap((text, index) => {
    const number = index + 1;
    const marked = byLine.has(number);
    const row = `${marked ? '>' : ' '} ${String(number).padStart(width)} | ${text}`;
    const notes = (byLine.get(number) ?? []).map((m) => `${' '.repeat(width + 3)}^ ${m}`);
    return [row, ...notes];
  });
  return [heading, ...numbered, ...unplaced].join('\n');
}

export interface ProgramSources {
  /** Shown in errors, e.g. the file name. */
  readonly name: string;
  readonly vertex: string;
  readonly fragment: string;
  /** Names of `out` variables to capture with transform feedback, interleaved. */
  readonly feedbackVaryings?: readonly string[];
  /** Whether `#include` lines are pasted (default true); false for a student's own source. */
  readonly includes?: boolean;
}

/**
 * Compiles and links a program. The link status is checked first (one round trip when all is well);
 * only on failure are the two shaders asked which of them failed.
 * @throws ShaderError naming the shader, with the numbered source and the driver's message.
 */
export function createProgram(gl: WebGL2RenderingContext, sources: ProgramSources): WebGLProgram {
  const includes = sources.includes ?? true;
  const vertexSource = includes ? resolveIncludes(sources.vertex) : sources.vertex;
  const fragmentSource = includes ? resolveIncludes(sources.fragment) : sources.fragment;
  const program = gl.createProgram();
  let vertex: WebGLShader | null = null;
  let fragment: WebGLShader | null = null;
  let linked = false;
  try {
    vertex = compile(gl, gl.VERTEX_SHADER, vertexSource);
    fragment = compile(gl, gl.FRAGMENT_SHADER, fragmentSource);
    gl.attachShader(program, vertex);
    gl.attachShader(program, fragment);
    // The same locations in every program, so one vertex array serves them all.
    for (const [name, location] of Object.entries(ATTRIBUTES)) {
      gl.bindAttribLocation(program, location, name);
    }
    if (sources.feedbackVaryings?.length) {
      gl.transformFeedbackVaryings(program, [...sources.feedbackVaryings], gl.INTERLEAVED_ATTRIBS);
    }
    gl.linkProgram(program);
    linked = gl.getProgramParameter(program, gl.LINK_STATUS) === true;
    if (linked) return program;
    // A lost context answers null to every query: say so, not "failed to compile".
    if (gl.isContextLost()) {
      throw new ShaderError(sources.name, 'link', 'The WebGL context was lost.', '', []);
    }
    for (const [shader, stage, source] of [
      [vertex, 'vertex', vertexSource],
      [fragment, 'fragment', fragmentSource],
    ] as const) {
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
        const log = gl.getShaderInfoLog(shader) ?? '';
        throw new ShaderError(sources.name, stage, log, source, errorLines(log));
      }
    }
    const log = gl.getProgramInfoLog(program) ?? '';
    throw new ShaderError(sources.name, 'link', log, '', []);
  } finally {
    for (const shader of [vertex, fragment]) {
      if (!shader) continue;
      if (linked) gl.detachShader(program, shader);
      gl.deleteShader(shader);
    }
    if (!linked) gl.deleteProgram(program);
  }
}

function compile(gl: WebGL2RenderingContext, type: number, source: string): WebGLShader {
  const shader = gl.createShader(type);
  if (!shader) throw new Error('gl.createShader returned null (is the context lost?)');
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  return shader;
}

/** Every active uniform's location, by name (arrays under their base name). */
export function uniformLocations(
  gl: WebGL2RenderingContext,
  program: WebGLProgram,
): Map<string, WebGLUniformLocation> {
  const locations = new Map<string, WebGLUniformLocation>();
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
  for (let i = 0; i < count; i++) {
    const info = gl.getActiveUniform(program, i);
    if (!info) continue;
    const name = info.name.replace(/\[0\]$/, '');
    const location = gl.getUniformLocation(program, info.name);
    if (location) locations.set(name, location);
  }
  return locations;
}
