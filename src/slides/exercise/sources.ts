/**
 * The exercise's GLSL: the starter the student fills in, and the reference solutions (the cheaper
 * two-cross-product form, the literal sandwich q p q⁻¹, and a GLSL ES 1.00 one for WebGL1). The
 * code is the same in both languages; only the comments are translated. Attribute and uniform
 * names are the site's own (shaders/quat-rotate.vert, src/gl/buffers.ts ATTRIBUTES), so the
 * student's shader draws the lesson's meshes and pairs with shaders/shade.frag.
 */
import type { Language } from '../../ui/shell/preferences';

interface Words {
  readonly header: string;
  readonly uniforms: readonly [string, string, string, string];
  readonly rotateDoc: string;
  readonly todo: readonly string[];
}

const WORDS: Record<Language, Words> = {
  pt: {
    header: [
      '// Tarefa: gire cada vértice pelo quatérnio u_rotation.',
      '// u_rotation = (x, y, z, w): a parte vetorial em xyz, a escalar em w.',
      '// Ele pode não ser unitário: a resposta certa gira por u_rotation / |u_rotation|.',
    ].join('\n'),
    uniforms: [
      '// o quatérnio da rotação (x, y, z, w), escalar em w',
      '// para onde o modelo vai, no mundo',
      '// o tamanho do modelo',
      '// câmera: mundo -> recorte',
    ],
    rotateDoc: '// Devolve v girado pelo quatérnio q.',
    todo: [
      "  // TODO: gire v por q: p' = q p q^-1, com p = (0, v).",
      '  // Por enquanto devolve v sem girar.',
    ],
  },
  en: {
    header: [
      '// Exercise: rotate each vertex by the quaternion u_rotation.',
      '// u_rotation = (x, y, z, w): the vector part in xyz, the scalar in w.',
      '// It may not be unit: the right answer turns by u_rotation / |u_rotation|.',
    ].join('\n'),
    uniforms: [
      '// the rotation quaternion (x, y, z, w), scalar in w',
      '// where the model goes, in world space',
      "// the model's size",
      '// camera: world -> clip space',
    ],
    rotateDoc: '// Returns v rotated by the quaternion q.',
    todo: [
      "  // TODO: rotate v by q: p' = q p q^-1, with p = (0, v).",
      '  // For now it returns v unrotated.',
    ],
  },
};

function declarations(words: Words, version: '300 es' | '100'): string {
  const [rotation, translation, scale, camera] = words.uniforms;
  const input = version === '300 es' ? 'in' : 'attribute';
  const output = version === '300 es' ? 'out' : 'varying';
  return [
    `uniform vec4 u_rotation;      ${rotation}`,
    `uniform vec3 u_translation;   ${translation}`,
    `uniform float u_scale;        ${scale}`,
    `uniform mat4 u_viewProjection; ${camera}`,
    '',
    `${input} vec3 a_position;`,
    `${input} vec3 a_normal;`,
    `${input} vec3 a_color;`,
    '',
    `${output} vec3 v_normal;`,
    `${output} vec3 v_color;`,
  ].join('\n');
}

const MAIN = `void main() {
  vec3 world = rotate(u_rotation, a_position * u_scale) + u_translation;
  v_normal = rotate(u_rotation, a_normal);
  v_color = a_color;
  gl_Position = u_viewProjection * vec4(world, 1.0);
}`;

function shader(language: Language, version: '300 es' | '100', rotate: string): string {
  const words = WORDS[language];
  return [
    ...(version === '300 es' ? ['#version 300 es'] : []),
    words.header,
    'precision highp float;',
    '',
    declarations(words, version),
    '',
    words.rotateDoc,
    rotate,
    '',
    MAIN,
    '',
  ].join('\n');
}

/** The shader the student starts from: everything but the rotation, which is a TODO. */
export function starterSource(language: Language): string {
  return shader(
    language,
    '300 es',
    ['vec3 rotate(vec4 q, vec3 v) {', ...WORDS[language].todo, '  return v;', '}'].join('\n'),
  );
}

const CROSS_FORM: Record<Language, string> = {
  pt: `vec3 rotate(vec4 q, vec3 v) {
  q = normalize(q);                        // |q| = 1: q^-1 = q* (o conjugado)
  vec3 t = 2.0 * cross(q.xyz, v);          // t = 2 (u x v), u = q.xyz
  return v + q.w * t + cross(q.xyz, t);    // v' = v + w t + u x t
}`,
  en: `vec3 rotate(vec4 q, vec3 v) {
  q = normalize(q);                        // |q| = 1: q^-1 = q* (the conjugate)
  vec3 t = 2.0 * cross(q.xyz, v);          // t = 2 (u x v), u = q.xyz
  return v + q.w * t + cross(q.xyz, t);    // v' = v + w t + u x t
}`,
};

/** The sandwich written out; only its first comment is in the reader's language. */
const SANDWICH_BODY = `vec4 hamilton(vec4 p, vec4 q) {
  return vec4(p.w * q.xyz + q.w * p.xyz + cross(p.xyz, q.xyz), p.w * q.w - dot(p.xyz, q.xyz));
}

vec3 rotate(vec4 q, vec3 v) {
  vec4 inverse = vec4(-q.xyz, q.w) / dot(q, q);   // q^-1 = q* / |q|^2
  return hamilton(hamilton(q, vec4(v, 0.0)), inverse).xyz;   // q p q^-1, p = (v, 0)
}`;

const SANDWICH: Record<Language, string> = {
  pt: `// O produto de Hamilton pq = (p0 q + q0 p + p x q, p0 q0 - p.q), escalar em w.\n${SANDWICH_BODY}`,
  en: `// The Hamilton product pq = (p0 q + q0 p + p x q, p0 q0 - p.q), scalar in w.\n${SANDWICH_BODY}`,
};

/** The reference: the two-cross-product form, after normalizing q. */
export function solutionSource(language: Language): string {
  return shader(language, '300 es', CROSS_FORM[language]);
}

/** The literal sandwich q p q⁻¹, two Hamilton products and the true inverse. */
export function sandwichSource(language: Language): string {
  return shader(language, '300 es', SANDWICH[language]);
}

/** The reference in GLSL ES 1.00 (no #version line), for WebGL1. */
export function solution100Source(language: Language): string {
  return shader(language, '100', CROSS_FORM[language]);
}
