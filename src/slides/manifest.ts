/**
 * The one list of the lesson's slides. It feeds the build's page entries (vite.config.ts), the
 * table of contents on the title page, the previous/next navigation and the end-to-end page list.
 *
 * Adding a slide: create `src/slides/<slug>/main.ts` (the demo's entry) and
 * `src/slides/<slug>/text.md` (its prose in both languages), and add a row here. The slugs and
 * titles come from `CURRICULUM.md`; the order of rows is the order of the lesson.
 */

import type { Bilingual } from '../ui/shell/bilingual';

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
    slug: 'commutativity',
    part: 'matrices-and-euler',
    title: { pt: 'Comutatividade', en: 'Commutativity' },
    summary: {
      pt: 'Rx(90°)·Ry(90°) não é Ry(90°)·Rx(90°): as duas ordens lado a lado, passo a passo, com os produtos certos.',
      en: 'Rx(90°)·Ry(90°) is not Ry(90°)·Rx(90°): both orders side by side, step by step, with the true products.',
    },
  },
  {
    slug: 'equivalences',
    part: 'matrices-and-euler',
    title: { pt: 'Equivalências', en: 'Equivalences' },
    summary: {
      pt: 'Sequências diferentes, mesma orientação: Ry(180°)·Rx(180°) = Rz(180°). Monte as suas e compare.',
      en: 'Different sequences, one orientation: Ry(180°)·Rx(180°) = Rz(180°). Build your own and compare.',
    },
  },
  {
    slug: 'rotation-order',
    part: 'matrices-and-euler',
    title: { pt: 'Ordem das rotações', en: 'Order of rotations' },
    summary: {
      pt: 'Os mesmos três ângulos em torno dos eixos fixos do mundo ou dos eixos que giram com o corpo: poses diferentes.',
      en: 'The same three angles about the fixed world axes or about the axes that turn with the body: different poses.',
    },
  },
  {
    slug: 'yaw-pitch-roll',
    part: 'matrices-and-euler',
    title: { pt: 'Guinada, arfagem e rolagem', en: 'Yaw, pitch and roll' },
    summary: {
      pt: 'Os três eixos do avião e o cardã: três anéis encaixados que realizam uma sequência de ângulos de Euler. Arraste cada anel.',
      en: 'The airplane’s three axes and the gimbal: three nested rings that carry out an Euler-angle sequence. Drag each ring.',
    },
  },
  {
    slug: 'gimbal-lock',
    part: 'matrices-and-euler',
    title: { pt: 'Travamento do cardã (gimbal lock)', en: 'Gimbal lock' },
    summary: {
      pt: 'Quando dois eixos do cardã se alinham, um grau de liberdade some por um tempo: α e γ passam a fazer o mesmo giro.',
      en: 'When two of the gimbal’s axes line up, a degree of freedom is lost for a while: α and γ then make the same turn.',
    },
  },
  {
    slug: 'euler-interpolation',
    part: 'matrices-and-euler',
    title: { pt: 'Ângulos de Euler e interpolação', en: 'Euler angles and interpolation' },
    summary: {
      pt: 'Três números, mas interpolá-los um a um dá um caminho diferente para cada sequência, e perto do travamento ele faz uma volta; o slerp vai direto.',
      en: 'Three numbers, but interpolating them one by one gives a different path for each sequence, and near gimbal lock it takes a detour; slerp goes straight.',
    },
  },
  {
    slug: 'matrix-representation',
    part: 'matrices-and-euler',
    title: { pt: 'Representação matricial', en: 'Matrix representation' },
    summary: {
      pt: 'O que a GPU usa, mas em float32 muitas rotações seguidas deixam de ser rotação, e a média de duas matrizes encolhe o modelo.',
      en: 'What the GPU uses, but in float32 many rotations in a row stop being a rotation, and the average of two matrices shrinks the model.',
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
  {
    slug: 'sphere-rotation',
    part: 'quaternions',
    title: { pt: 'Rotações na esfera', en: 'Rotations on the sphere' },
    summary: {
      pt: 'O caminho mais curto de P a P′ é um arco de grande círculo; girar em torno da sua normal P × P′ leva um ponto ao outro.',
      en: 'The shortest way from P to P′ is a great-circle arc; turning about its normal P × P′ takes one point to the other.',
    },
  },
  {
    slug: 'quaternions',
    part: 'quaternions',
    title: { pt: 'Quatérnios', en: 'Quaternions' },
    summary: {
      pt: 'Hamilton, Dublin, 1843: quatro componentes e i² = j² = k² = ijk = −1. A tabela de 1, i, j, k, produto a produto.',
      en: 'Hamilton, Dublin, 1843: four components and i² = j² = k² = ijk = −1. The table of 1, i, j, k, product by product.',
    },
  },
  {
    slug: 'quaternion-properties',
    part: 'quaternions',
    title: { pt: 'Propriedades dos quatérnios', en: 'Properties of quaternions' },
    summary: {
      pt: 'Não comutativo, mas associativo e distributivo; escalares comutam; q⁻¹ = ⟨q₀, −v⟩/|q|². Tudo conferido com números.',
      en: 'Not commutative, but associative and distributive; scalars commute; q⁻¹ = ⟨q₀, −v⟩/|q|². All checked with numbers.',
    },
  },
  {
    slug: 'unit-quaternions',
    part: 'quaternions',
    title: { pt: 'Quatérnios unitários', en: 'Unit quaternions' },
    summary: {
      pt: 'Com |q| = 1 os quatérnios formam a hiperesfera S³; o ângulo entre dois deles em 4D é metade do ângulo da rotação em 3D.',
      en: 'With |q| = 1 quaternions form the hypersphere S³; the 4D angle between two of them is half the 3D rotation angle.',
    },
  },
  {
    slug: 'quaternion-product',
    part: 'quaternions',
    title: { pt: 'O produto de quatérnios', en: 'The quaternion product' },
    summary: {
      pt: 'Uma calculadora: os 16 termos de pq, um a um, reagrupados em ⟨p₀q₀ − p·q, p₀q + q₀p + p × q⟩.',
      en: 'A calculator: the 16 terms of pq, one by one, regrouped into ⟨p₀q₀ − p·q, p₀q + q₀p + p × q⟩.',
    },
  },
  {
    slug: 'quaternion-rotation',
    part: 'quaternions',
    title: { pt: 'Quatérnios e rotações', en: 'Quaternions and rotations' },
    summary: {
      pt: 'Giro de θ em torno do eixo a: q = ⟨cos θ/2, a sin θ/2⟩. Componha duas rotações, q₂q₁, e troque a ordem.',
      en: 'A turn by θ about the axis a: q = ⟨cos θ/2, a sin θ/2⟩. Compose two rotations, q₂q₁, and swap the order.',
    },
  },
  {
    slug: 'arcball',
    part: 'quaternions',
    title: { pt: 'Quatérnios como rotações?', en: 'Quaternions as rotations?' },
    summary: {
      pt: 'O arcball de Shoemake: uma esfera em volta do objeto que você arrasta para girá-lo, q = p₁ p₀*, com o dobro do arco; livre ou preso a um eixo.',
      en: 'Shoemake’s arcball: a sphere around the object that you drag to turn it, q = p₁ p₀*, by twice the arc; free or held to one axis.',
    },
  },
  {
    slug: 'rotating-points',
    part: 'quaternions',
    title: { pt: 'Quatérnios unitários e rotações', en: 'Unit quaternions and rotations' },
    summary: {
      pt: 'p′ = r p r⁻¹ passo a passo: o produto intermediário não é um ponto, o final volta a ter parte escalar zero.',
      en: 'p′ = r p r⁻¹ step by step: the middle product is not a point, the final one has zero scalar part again.',
    },
  },
  {
    slug: 'quaternion-to-matrix',
    part: 'quaternions',
    title: { pt: 'Quatérnio para matriz', en: 'Quaternion to matrix' },
    summary: {
      pt: 'A matriz de rotação de um quatérnio unitário, conferida pelo sanduíche, e a forma transposta da aula.',
      en: 'The rotation matrix of a unit quaternion, checked against the sandwich, and the lecture’s transposed form.',
    },
  },
  {
    slug: 'quaternion-to-axis-angle',
    part: 'quaternions',
    title: { pt: 'Quatérnio para eixo-ângulo', en: 'Quaternion to axis–angle' },
    summary: {
      pt: 'θ = 2 acos q₀ perde a precisão perto de θ = 0, até dar θ = 0 e um eixo v/0 com v ≠ 0; 2 atan2(|v|, q₀) não.',
      en: 'θ = 2 acos q₀ loses precision near θ = 0, down to θ = 0 and an axis v/0 with v ≠ 0; 2 atan2(|v|, q₀) does not.',
    },
  },
  {
    slug: 'spheres',
    part: 'interpolation',
    title: { pt: 'Esferas', en: 'Spheres' },
    summary: {
      pt: 'Um caminhante numa esfera tem duas direções e nenhum polo; cada passo é uma rotação da sua pose, e seguir sempre em frente o traz de volta.',
      en: 'A walker on a sphere has two directions and no pole; every step is a rotation of its pose, and walking straight on brings it home.',
    },
  },
  {
    slug: 'hyperspheres',
    part: 'interpolation',
    title: { pt: 'Hiperesferas', en: 'Hyperspheres' },
    summary: {
      pt: 'S³ desenhada em 3D: andar uma distância s sobre ela gira o objeto por 2s; de q a −q são 360°, e a mesma orientação.',
      en: 'S³ drawn in 3D: walking a distance s on it turns the object by 2s; from q to −q is 360°, and the same orientation.',
    },
  },
  {
    slug: 'quaternion-interpolation',
    part: 'interpolation',
    title: { pt: 'Interpolação de quatérnios', en: 'Quaternion interpolation' },
    summary: {
      pt: 'Dois arcos ligam duas orientações em S³, um de menos e outro de mais de 90°: giros de menos e de mais de 180°; com p · q < 0, troque q por −q.',
      en: 'Two arcs join two orientations on S³, one under and one over 90°: turns under and over 180°; when p · q < 0, use −q instead of q.',
    },
  },
  {
    slug: 'lerp-slerp',
    part: 'interpolation',
    title: { pt: 'Lerp e slerp', en: 'Lerp and slerp' },
    summary: {
      pt: 'Lerp, nlerp e slerp correm entre as mesmas duas chaves: só o slerp gira com velocidade constante, e o lerp sai da esfera.',
      en: 'Lerp, nlerp and slerp race between the same two keys: only slerp turns at a constant speed, and lerp leaves the sphere.',
    },
  },
  {
    slug: 'multi-key-interpolation',
    part: 'interpolation',
    title: {
      pt: 'Interpolando mais que duas rotações',
      en: 'Interpolating more than two rotations',
    },
    summary: {
      pt: 'Slerps em sequência passam por todas as chaves, mas a velocidade angular salta em cada uma; o SQUAD a deixa contínua.',
      en: 'Slerps in a row pass through every key, but the angular velocity jumps at each one; SQUAD keeps it continuous.',
    },
  },
  {
    slug: 'exercise',
    part: 'interpolation',
    title: { pt: 'Tarefa', en: 'Exercise' },
    summary: {
      pt: 'Escreva o vertex shader que gira os vértices por um quatérnio uniforme: editor, prévia ao vivo, avaliação automática e os erros típicos reconhecidos.',
      en: 'Write the vertex shader that turns the vertices by a quaternion uniform: an editor, a live preview, automatic grading and the typical mistakes recognised.',
    },
  },
];

/** The path of a slide's page relative to the site's base, e.g. `slides/gimbal-lock/`. */
export function slidePath(slug: string): string {
  return `slides/${slug}/`;
}
