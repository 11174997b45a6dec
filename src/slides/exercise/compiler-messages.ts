/**
 * The driver's compile errors in the page's words: the common ANGLE messages (syntax error,
 * undeclared identifier, no matching overloaded function, cannot convert, wrong operand types…)
 * translated, with the driver's types written as GLSL types, and the line where the mistake most
 * likely is. The parser reports a missing `;` at the token after it, often the first of the next
 * line, so a syntax error at the start of a line after one that ends without `;`, `{` or `}` is put
 * on that previous line. Pure: no DOM, no WebGL. The strings matched are ANGLE's (Chromium,
 * Firefox, Safari: the translator every WebGL implementation runs before the driver).
 */
import type { Bilingual } from '../../ui/shell/bilingual';
import { stripComments } from './glsl-check';

export interface Explained {
  /** 1-based line where the mistake most likely is. */
  readonly line: number;
  readonly text: Bilingual;
}

const QUALIFIERS =
  /^(?:(?:const|in|out|inout|uniform|attribute|varying|highp|mediump|lowp|smooth|flat|centroid|invariant)\s+)+/;

/** A type as ANGLE writes it ('in highp 3-component vector of float') as GLSL writes it (vec3). */
export function glslType(driverType: string): string {
  const type = driverType.trim().replace(QUALIFIERS, '');
  const vector = /^(\d)-component vector of (float|int|uint|bool)$/.exec(type);
  if (vector) {
    const prefix = { float: '', int: 'i', uint: 'u', bool: 'b' }[vector[2] as string] ?? '';
    return `${prefix}vec${vector[1]}`;
  }
  const matrix = /^(\d)X(\d) matrix of float$/.exec(type);
  if (matrix) return matrix[1] === matrix[2] ? `mat${matrix[1]}` : `mat${matrix[1]}x${matrix[2]}`;
  return type;
}

/** Whether the types mix int and float, which GLSL ES never converts between on its own. */
function mixesIntAndFloat(types: readonly string[]): boolean {
  const kinds = types.map((type) =>
    /^(?:int|ivec\d)$/.test(type) ? 'int' : /^(?:float|vec\d|mat)/.test(type) ? 'float' : '',
  );
  return kinds.includes('int') && kinds.includes('float');
}

const INT_FLOAT: Bilingual = {
  pt: ' Em GLSL ES, 2 é int e 2.0 é float, e um não vira o outro sozinho: escreva 2.0.',
  en: ' In GLSL ES, 2 is an int and 2.0 a float, and neither turns into the other by itself: write 2.0.',
};

const both = (pt: string, en: string): Bilingual => ({ pt, en });
const plus = (a: Bilingual, b: Bilingual | null): Bilingual =>
  b ? { pt: a.pt + b.pt, en: a.en + b.en } : a;

/**
 * Where a syntax error at `token` on `line` most likely is: the previous line with code, when the
 * token starts its line and that line ends where a `;` would go (a name, a number, `)` or `]`);
 * else `line` itself. `code` is the source without comments, split into lines.
 */
function missingSemicolonLine(token: string, line: number, code: readonly string[]): number | null {
  const here = (code[line - 1] ?? '').trim();
  if (token === '' || !here.startsWith(token)) return null;
  for (let i = line - 2; i >= 0; i--) {
    const before = (code[i] ?? '').trim();
    if (before === '') continue;
    if (before.startsWith('#')) return null;
    return /[\w)\]]$/.test(before) ? i + 1 : null;
  }
  return null;
}

/**
 * The page's words for one of the driver's messages (`message` is what follows "ERROR: 0:12: "),
 * reported at `line` of `source`; null for a message it does not know, shown as the driver wrote it.
 */
export function explainCompilerMessage(
  message: string,
  line: number,
  source: string,
): Explained | null {
  const text = message.trim();
  const entry = /^'((?:[^']|'(?! :))*)' : (.*)$/.exec(text);
  if (!entry) return null;
  const token = entry[1] as string;
  const said = (entry[2] as string).trim();
  const quoted = [...said.matchAll(/'([^']*)'/g)].map((m) => glslType(m[1] as string));

  if (said === 'syntax error') {
    if (token === '')
      return {
        line,
        text: both(
          'O código acaba no meio de algo: falta fechar uma chave ‘}’ ou um parêntese ‘)’?',
          'The source ends in the middle of something: is a closing ‘}’ or ‘)’ missing?',
        ),
      };
    const previous = missingSemicolonLine(token, line, stripComments(source).split('\n'));
    if (previous !== null)
      return {
        line: previous,
        text: both(
          `Falta um ‘;’ no fim desta linha? O compilador só tropeçou depois, em ‘${token}’, no começo da linha ${line}.`,
          `Is a ‘;’ missing at the end of this line? The compiler only stumbled after it, on ‘${token}’ at the start of line ${line}.`,
        ),
      };
    return {
      line,
      text: both(
        `Erro de sintaxe em ‘${token}’: o código deixa de fazer sentido aí. Falta ou sobra um ‘;’, uma vírgula ou um parêntese logo antes?`,
        `Syntax error at ‘${token}’: the code stops making sense there. Is a ‘;’, a comma or a bracket missing or extra just before it?`,
      ),
    };
  }
  if (said === 'undeclared identifier')
    return {
      line,
      text: both(
        `‘${token}’ não foi declarado: falta declarar a variável, ou o nome está escrito diferente?`,
        `‘${token}’ is not declared: is a declaration missing, or is the name spelt differently?`,
      ),
    };
  if (said === 'no matching overloaded function found')
    return {
      line,
      text: both(
        `Nenhuma função ‘${token}’ aceita estes argumentos: confira quantos são e os tipos (vec3 ou vec4?), e o nome.`,
        `No function ‘${token}’ takes these arguments: check how many there are and their types (vec3 or vec4?), and the name.`,
      ),
    };
  if (said.startsWith('cannot convert from') && quoted.length === 2) {
    const [from, to] = quoted as [string, string];
    return {
      line,
      text: plus(
        both(
          `Tipos incompatíveis: um ${from} não pode virar ${to} (em ‘${token}’).`,
          `Type mismatch: a ${from} cannot become a ${to} (at ‘${token}’).`,
        ),
        mixesIntAndFloat(quoted) ? INT_FLOAT : null,
      ),
    };
  }
  if (said.startsWith('wrong operand types') && quoted.length >= 2) {
    const operands = quoted.slice(1).join(' e ');
    const operandsEn = quoted.slice(1).join(' and ');
    return {
      line,
      text: plus(
        both(
          `Tipos incompatíveis: ‘${token}’ não se aplica a ${operands}.`,
          `Type mismatch: ‘${token}’ does not apply to ${operandsEn}.`,
        ),
        mixesIntAndFloat(quoted.slice(1)) ? INT_FLOAT : null,
      ),
    };
  }
  if (said === 'dimension mismatch')
    return {
      line,
      text: both(
        `Tamanhos diferentes dos dois lados de ‘${token}’ (um vec3 e um vec4, por exemplo).`,
        `Different sizes on the two sides of ‘${token}’ (a vec3 and a vec4, say).`,
      ),
    };
  if (said.startsWith('function return is not matching type'))
    return {
      line,
      text: both(
        'O valor devolvido não é do tipo que a função declara.',
        'The value returned is not of the type the function declares.',
      ),
    };
  if (said === 'not enough data provided for construction')
    return {
      line,
      text: both(
        'Componentes de menos para o construtor: um vec4 precisa de 4, por exemplo vec4(v, 1.0).',
        'Too few components for the constructor: a vec4 needs 4, e.g. vec4(v, 1.0).',
      ),
    };
  if (said === 'redefinition')
    return {
      line,
      text: both(
        `‘${token}’ já foi declarado aqui: use outro nome ou tire o tipo para só atribuir.`,
        `‘${token}’ is already declared here: use another name, or drop the type to just assign.`,
      ),
    };
  if (said === 'Illegal use of reserved word' && (token === 'attribute' || token === 'varying'))
    return {
      line,
      text: both(
        `‘${token}’ é do GLSL ES 1.00; com #version 300 es escreva ‘${token === 'attribute' ? 'in' : 'out'}’.`,
        `‘${token}’ is GLSL ES 1.00; with #version 300 es write ‘${token === 'attribute' ? 'in' : 'out'}’.`,
      ),
    };
  if (said === 'Illegal use of reserved word')
    return {
      line,
      text: both(
        `‘${token}’ é uma palavra reservada do GLSL: escolha outro nome.`,
        `‘${token}’ is a reserved word in GLSL: choose another name.`,
      ),
    };
  return null;
}
