/**
 * The student's OBJ file for the arcball demo: read, parsed and checked, each step and each refusal
 * said in both languages. Loaded at the first file (with the parser), not with the page: most
 * readers never open one.
 */
import { OBJ_MAX_BYTES, type Mesh, type ObjProblem } from '../../gl/geometry';
import { parseObj } from '../../gl/geometry/obj';
import { formatCount, formatNumber } from '../../ui/format/format';
import type { Bilingual } from '../../ui/shell/strings';

/** A problem with the student's file, said in both languages with its line number. */
function objMessage(problem: ObjProblem): Bilingual {
  switch (problem.kind) {
    case 'statement':
      return {
        pt: `Linha ${problem.line}: “${problem.text}” não é uma instrução OBJ (esperava v, vn, vt, f, …).`,
        en: `Line ${problem.line}: “${problem.text}” is not an OBJ statement (expected v, vn, vt, f, …).`,
      };
    case 'numbers':
      return {
        pt: `Linha ${problem.line}: “${problem.text}” não tem os números certos (um vértice é v x y z, com ponto decimal).`,
        en: `Line ${problem.line}: “${problem.text}” does not have the right numbers (a vertex is v x y z, with a decimal point).`,
      };
    case 'corner':
      return {
        pt: `Linha ${problem.line}: o canto de face “${problem.text}” não é v, v/vt, v//vn nem v/vt/vn com índices inteiros.`,
        en: `Line ${problem.line}: the face corner “${problem.text}” is not v, v/vt, v//vn or v/vt/vn with whole indices.`,
      };
    case 'index':
      return {
        pt: `Linha ${problem.line}: a face usa o índice ${problem.index} de ${problem.what}, mas até ali há ${problem.count} (os índices começam em 1, ou contam para trás a partir de −1).`,
        en: `Line ${problem.line}: the face uses ${problem.what} index ${problem.index}, but there are ${problem.count} so far (indices start at 1, or count back from −1).`,
      };
    case 'face':
      return {
        pt: `Linha ${problem.line}: uma face precisa de pelo menos três cantos (“${problem.text}”).`,
        en: `Line ${problem.line}: a face needs at least three corners (“${problem.text}”).`,
      };
    case 'triangles':
      return {
        pt: `Linha ${problem.line}: o modelo passa de ${formatCount(problem.limit, 'pt')} triângulos; simplifique-o (por exemplo com o Decimate do Blender).`,
        en: `Line ${problem.line}: the model goes past ${formatCount(problem.limit, 'en')} triangles; simplify it (Blender’s Decimate, for one).`,
      };
    case 'empty':
      return {
        pt: 'O arquivo não tem nenhuma face (linhas f) para desenhar.',
        en: 'The file has no faces (f lines) to draw.',
      };
    case 'extent':
      return {
        pt: 'Os vértices das faces não têm tamanho (estão todos num ponto) ou têm coordenadas grandes demais.',
        en: 'The faces’ vertices have no size (they are all at one point) or have coordinates too large.',
      };
  }
}

/** A file name as the page shows it: printable and not too long. */
function shownName(name: string): string {
  const chars = Array.from(name.replace(/[\p{Cc}]/gu, ''));
  return chars.length > 40 ? `${chars.slice(0, 39).join('')}…` : chars.join('');
}

/**
 * Reads `file` and gives back its mesh, or null when it is refused; `say` hears what the page shows
 * meanwhile (reading, the refusal with its reason, or what was loaded), `bad` for a refusal.
 */
export async function readObjFile(
  file: File,
  say: (text: Bilingual, bad: boolean) => void,
): Promise<Mesh | null> {
  const name = shownName(file.name);
  if (file.size > OBJ_MAX_BYTES) {
    const size = file.size / (1024 * 1024);
    say(
      {
        pt: `“${name}” tem ${formatNumber(size, 1, 'pt')} MB; o limite é 10 MB. Simplifique o modelo e tente de novo.`,
        en: `“${name}” is ${formatNumber(size, 1, 'en')} MB; the limit is 10 MB. Simplify the model and try again.`,
      },
      true,
    );
    return null;
  }
  say({ pt: `Lendo “${name}”…`, en: `Reading “${name}”…` }, false);
  let text: string;
  try {
    text = await file.text();
  } catch {
    say({ pt: `Não foi possível ler “${name}”.`, en: `Could not read “${name}”.` }, true);
    return null;
  }
  const result = parseObj(text);
  if (!result.ok) {
    const message = objMessage(result.problem);
    say({ pt: `“${name}” recusado. ${message.pt}`, en: `“${name}” refused. ${message.en}` }, true);
    return null;
  }
  const triangles = result.triangles;
  say(
    {
      pt: `“${name}”: ${formatCount(triangles, 'pt')} ${triangles === 1 ? 'triângulo' : 'triângulos'}, ${formatCount(result.vertices, 'pt')} vértices, centrado e ajustado à esfera.`,
      en: `“${name}”: ${formatCount(triangles, 'en')} ${triangles === 1 ? 'triangle' : 'triangles'}, ${formatCount(result.vertices, 'en')} vertices, centred and fitted to the sphere.`,
    },
    false,
  );
  return result.mesh;
}
