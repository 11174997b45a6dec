/**
 * The one list of the lesson's slides. It feeds the build's page entries (vite.config.ts), the
 * table of contents on the title page, the previous/next navigation and the end-to-end page list.
 *
 * Adding a slide: create `src/slides/<slug>/main.ts` (the demo's entry) and
 * `src/slides/<slug>/text.md` (its prose in both languages), and add a row here. The slugs and
 * titles come from `CURRICULUM.md`; the order of rows is the order of the lesson.
 */

import type { Bilingual } from '../ui/bilingual';

export type { Bilingual };

/** The three parts the lecture is divided into. */
export type PartId = 'matrices-and-euler' | 'quaternions' | 'interpolation';

export interface Part {
  readonly id: PartId;
  readonly title: Bilingual;
  readonly summary: Bilingual;
}

export interface Slide {
  /** Folder name under `src/slides/` and the page's path: `slides/<slug>/`. */
  readonly slug: string;
  readonly part: PartId;
  readonly title: Bilingual;
  /** One line for the table of contents and the page's description. */
  readonly summary: Bilingual;
}

export const parts: readonly Part[] = [
  {
    id: 'matrices-and-euler',
    title: {
      pt: 'Parte I — Matrizes de rotação e ângulos de Euler',
      en: 'Part I — Rotation matrices and Euler angles',
    },
    summary: {
      pt: 'O que torna uma matriz uma rotação, por que a ordem das rotações importa, as 24 convenções de ângulos de Euler e o travamento do cardã (gimbal lock).',
      en: 'What makes a matrix a rotation, why the order of rotations matters, the 24 Euler-angle conventions and gimbal lock.',
    },
  },
  {
    id: 'quaternions',
    title: {
      pt: 'Parte II — Números complexos e quatérnios',
      en: 'Part II — Complex numbers and quaternions',
    },
    summary: {
      pt: 'Multiplicar por um número complexo gira o plano; os quatérnios de Hamilton fazem o mesmo no espaço. Produto, inversa, rotação de pontos e o arcball.',
      en: 'Multiplying by a complex number turns the plane; Hamilton’s quaternions do the same in space. Product, inverse, rotating points and the arcball.',
    },
  },
  {
    id: 'interpolation',
    title: {
      pt: 'Parte III — A hiperesfera e a interpolação',
      en: 'Part III — The hypersphere and interpolation',
    },
    summary: {
      pt: 'Quatérnios unitários vivem na hiperesfera S³: q e −q são a mesma orientação. Lerp, slerp e splines que passam por várias orientações sem trancos.',
      en: 'Unit quaternions live on the hypersphere S³, where q and −q are the same orientation. Lerp, slerp and splines that pass through several orientations smoothly.',
    },
  },
];

/** The slides built so far, in lesson order. */
export const slides: readonly Slide[] = [
  {
    slug: 'rotations',
    part: 'matrices-and-euler',
    title: { pt: 'Rotações', en: 'Rotations' },
    summary: {
      pt: 'Para que servem: animar objetos e câmeras, mover modelos articulados, orientar corpos rígidos.',
      en: 'What they are for: animating objects and cameras, posing articulated models, orienting rigid bodies.',
    },
  },
  {
    slug: 'representations',
    part: 'matrices-and-euler',
    title: { pt: 'Representando orientações', en: 'Representing orientations' },
    summary: {
      pt: 'Uma orientação em quatro formas: ângulos de Euler, eixo–ângulo, matriz 3×3 e quatérnio.',
      en: 'One orientation in four forms: Euler angles, axis–angle, a 3×3 matrix and a quaternion.',
    },
  },
  {
    slug: 'rotation-matrices',
    part: 'matrices-and-euler',
    title: { pt: 'Rotações em 3D', en: 'Rotations in 3D' },
    summary: {
      pt: 'Matrizes ortogonais com determinante 1: as colunas são a base girada. Edite uma entrada e veja o que quebra.',
      en: 'Orthogonal matrices with determinant 1: the columns are the rotated basis. Edit an entry and see what breaks.',
    },
  },
  {
    slug: 'euler-matrices',
    part: 'matrices-and-euler',
    title: { pt: 'Ângulos de Euler e matrizes', en: 'Euler angles and matrices' },
    summary: {
      pt: 'Três ângulos, três rotações elementares, um produto: a matriz escrita termo a termo nas 24 convenções, e a forma transposta da aula.',
      en: 'Three angles, three elementary rotations, one product: the matrix written out in all 24 conventions, and the lecture’s transposed form.',
    },
  },
  {
    slug: 'euler-sequences',
    part: 'matrices-and-euler',
    title: { pt: 'Sequências de Euler', en: 'Euler sequences' },
    summary: {
      pt: 'As 12 sequências de eixos, cada uma intrínseca ou extrínseca: 24 convenções, e por que XYZ intrínseca é zyx extrínseca ao contrário.',
      en: 'The 12 axis sequences, each intrinsic or extrinsic: 24 conventions, and why intrinsic XYZ is extrinsic zyx backwards.',
    },
  },
  {
    slug: 'complex-numbers',
    part: 'quaternions',
    title: { pt: 'Números complexos', en: 'Complex numbers' },
    summary: {
      pt: 'Pontos a + bi do plano: comprimento, soma pelo paralelogramo e o produto (ac − bd) + (ad + bc)i com números de verdade.',
      en: 'Points a + bi of the plane: length, the sum as a parallelogram and the product (ac − bd) + (ad + bc)i with real numbers.',
    },
  },
  {
    slug: 'euler-formula',
    part: 'quaternions',
    title: { pt: 'A fórmula de Euler', en: 'Euler’s formula' },
    summary: {
      pt: 'e^{iφ} = cos φ + i sin φ percorre o círculo unitário; todo complexo é r e^{iφ}, comprimento e ângulo.',
      en: 'e^{iφ} = cos φ + i sin φ runs round the unit circle; every complex number is r e^{iφ}, a length and an angle.',
    },
  },
  {
    slug: 'complex-product',
    part: 'quaternions',
    title: { pt: 'O produto de complexos', en: 'Multiplying complex numbers' },
    summary: {
      pt: 'Para multiplicar, multiplique os comprimentos e some os ângulos: os arcos e os triângulos semelhantes mostram por quê.',
      en: 'To multiply, multiply the lengths and add the angles: the arcs and the similar triangles show why.',
    },
  },
  {
    slug: 'complex-rotation',
    part: 'quaternions',
    title: { pt: 'Rotação com números complexos', en: 'Rotation with complex numbers' },
    summary: {
      pt: 'Multiplicar por e^{iφ} gira o plano sem esticá-lo: um F girado por um complexo num vertex shader, e as potências cⁿ.',
      en: 'Multiplying by e^{iφ} turns the plane without stretching it: an F turned by a complex number in a vertex shader, and the powers cⁿ.',
    },
  },
];

/** The path of a slide's page relative to the site's base, e.g. `slides/gimbal-lock/`. */
export function slidePath(slug: string): string {
  return `slides/${slug}/`;
}
