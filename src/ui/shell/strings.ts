/**
 * Every string of the shared interface, in both languages. The type makes a missing translation a
 * compile error; tests/unit/ui/strings.test.ts also checks none is empty.
 */
import type { Language } from './preferences';
import { getLanguage } from './preferences';
import type { Bilingual } from './bilingual';

export type { Bilingual };

export const STRINGS = {
  lessonTitle: { pt: 'Rotações e quatérnios', en: 'Rotations and quaternions' },
  next: { pt: 'Próximo', en: 'Next' },
  degrees: { pt: 'graus', en: 'degrees' },
  radians: { pt: 'radianos', en: 'radians' },
  copyLink: { pt: 'Copiar link', en: 'Copy link' },
  linkCopied: { pt: 'Link copiado', en: 'Link copied' },
  copyEmbed: { pt: 'Copiar código para incorporar', en: 'Copy embed code' },
  embedCopied: { pt: 'Código copiado', en: 'Code copied' },
  copyFailed: {
    pt: 'Não foi possível copiar; selecione o texto e copie à mão.',
    en: 'Could not copy; select the text and copy it by hand.',
  },
  present: { pt: 'Apresentar (f)', en: 'Present (f)' },
  leavePresent: { pt: 'Sair da apresentação (Esc)', en: 'Leave presentation (Esc)' },
  updateReady: {
    pt: 'Há uma versão nova da aula.',
    en: 'A new version of the lesson is ready.',
  },
  updateReload: { pt: 'Recarregar', en: 'Reload' },
  updateLater: { pt: 'Agora não', en: 'Not now' },
  openLesson: { pt: 'Abrir na aula completa', en: 'Open in the full lesson' },
  play: { pt: 'Animar', en: 'Play' },
  pause: { pt: 'Pausar', en: 'Pause' },
  demo: { pt: 'Demonstração', en: 'Demo' },
  urlNotice: {
    pt: 'Alguns parâmetros do endereço foram ajustados:',
    en: 'Some parameters in the address were adjusted:',
  },
  dismiss: { pt: 'Fechar', en: 'Dismiss' },
  quaternionOrder: {
    pt: 'Ordem da aula: q0 (escalar); q1, q2, q3 (vetor)',
    en: 'Lecture order: q0 (scalar); q1, q2, q3 (vector)',
  },
  orthogonalityError: { pt: '‖R Rᵀ − I‖ = {value}', en: '‖R Rᵀ − I‖ = {value}' },
  determinant: { pt: 'det R = {value}', en: 'det R = {value}' },
  isRotation: { pt: 'é uma rotação', en: 'is a rotation' },
  notRotation: { pt: 'não é uma rotação', en: 'is not a rotation' },
  roundedRotation: {
    pt: 'uma rotação, a menos do arredondamento',
    en: 'a rotation, up to rounding',
  },
  dragHint: {
    pt: 'Arraste para girar a câmera; o resto se faz nos controles, com o mouse ou o teclado.',
    en: 'Drag to orbit the camera; the controls do the rest, by mouse or keyboard.',
  },
} as const satisfies Record<string, Bilingual>;

export type StringKey = keyof typeof STRINGS;

/** The string in the current (or given) language, with `{name}` placeholders filled. */
export function t(
  key: StringKey | Bilingual,
  values: Record<string, string | number> = {},
  language: Language = getLanguage(),
): string {
  const entry = typeof key === 'string' ? STRINGS[key] : key;
  return entry[language].replace(/\{(\w+)\}/g, (match, name: string) =>
    name in values ? String(values[name]) : match,
  );
}
