/**
 * The grader's verdicts on a failing shader, in the page's words: what each typical mistake
 * (diagnosis.ts) computes and how to fix it. Loaded with the workbench, the only place a grade
 * comes from, which keeps them off the page's first download.
 */
import type { Bilingual } from '../../ui/shell/bilingual';
import type { Grade } from './diagnosis';

export const MISTAKE_TEXT: Record<NonNullable<Grade['mistake']>, Bilingual> = {
  inverse: {
    pt: 'As saídas são a rotação inversa: o produto foi feito na ordem trocada, q⁻¹ p q em vez de q p q⁻¹ (ou o sinal do produto vetorial está trocado).',
    en: 'The outputs are the inverse rotation: the product is in the wrong order, q⁻¹ p q instead of q p q⁻¹ (or the cross product has the wrong sign).',
  },
  'no-conjugate': {
    pt: 'As saídas batem com q p q: falta o conjugado à direita (q p q*, ou q⁻¹ se |q| ≠ 1). E q p q não é uma rotação: para q = (cos(θ/2), sin(θ/2) n) unitário, sua parte vetorial é v − (1 − cos θ)(n·v) n, ou seja, a parte de v ao longo do eixo n é multiplicada por cos θ e o resto fica como está. O modelo se achata ao longo do eixo, vira um plano a 90° e, passando de 90°, é espelhado (a 180°, a reflexão no plano perpendicular a n); nada gira. A parte escalar, −sin θ (n·v), nem é zero.',
    en: 'The outputs match q p q: the conjugate on the right is missing (q p q*, or q⁻¹ when |q| ≠ 1). And q p q is not a rotation: for a unit q = (cos(θ/2), sin(θ/2) n) its vector part is v − (1 − cos θ)(n·v) n, that is, the part of v along the axis n is multiplied by cos θ and the rest stays as it is. The model is squashed along the axis, flattened onto a plane at 90° and, past 90°, mirrored (at 180°, the reflection in the plane perpendicular to n); nothing turns. The scalar part, −sin θ (n·v), is not even zero.',
  },
  'scalar-first': {
    pt: 'As saídas batem com q lido com a parte escalar na primeira componente. Aqui u_rotation guarda (x, y, z, w): a escalar é u_rotation.w e a parte vetorial u_rotation.xyz.',
    en: 'The outputs match q read with the scalar as the first component. Here u_rotation holds (x, y, z, w): the scalar is u_rotation.w and the vector part u_rotation.xyz.',
  },
  'no-factor-2': {
    pt: 'As saídas batem com t = u × v sem o fator 2. A forma certa é t = 2 (u × v), v′ = v + w t + u × t.',
    en: 'The outputs match t = u × v without the factor 2. The right form is t = 2 (u × v), v′ = v + w t + u × t.',
  },
  'not-normalized': {
    pt: 'Certo para q unitário, errado para |q| ≠ 1: normalize q antes (q = normalize(q)) ou use a inversa de verdade, q⁻¹ = q* / |q|².',
    en: 'Right for a unit q, wrong for |q| ≠ 1: normalize q first (q = normalize(q)) or use the true inverse, q⁻¹ = q* / |q|².',
  },
  'ignores-uniform': {
    pt: 'As saídas são os próprios vértices, sem girar: o shader não usa u_rotation.',
    en: 'The outputs are the vertices themselves, unrotated: the shader does not use u_rotation.',
  },
  'not-finite': {
    pt: 'Algumas saídas não são números finitos (NaN ou infinito): há uma divisão por zero ou uma raiz de negativo?',
    en: 'Some outputs are not finite numbers (NaN or infinity): is there a division by zero or the root of a negative?',
  },
  unknown: {
    pt: 'As saídas não batem com a rotação nem com nenhum dos erros típicos que o avaliador conhece. Compare o pior caso abaixo com a conta feita à mão.',
    en: 'The outputs match neither the rotation nor any typical mistake the grader knows. Compare the worst case below with the calculation done by hand.',
  },
};
