/**
 * A grade as the page shows it: the verdict, the groups, the mistake the outputs match, the worst
 * case and the known poses one by one. Loaded with the workbench, the only place a grade comes
 * from, which keeps it off the page's first download.
 */
import { formatNumber, formatSmall } from '../../ui/format/format';
import { h } from '../../ui/shell/dom';
import { getLanguage } from '../../ui/shell/preferences';
import { t, type Bilingual } from '../../ui/shell/strings';
import {
  expectedRotation,
  positionError,
  TOLERANCE,
  type Grade,
  type GradeCase,
} from './diagnosis';
import { MISTAKE_TEXT } from './mistake-text';

/** The report's elements, the verdict first (what is announced); `outputs` in `cases`' order. */
export function gradeReport(
  g: Grade,
  cases: readonly GradeCase[],
  outputs: readonly (readonly number[])[],
): [HTMLElement, ...HTMLElement[]] {
  const language = getLanguage();
  const n = (x: number) => formatNumber(x, 4, language);
  const vec = (v: readonly number[]) => `(${v.map(n).join(language === 'pt' ? '; ' : ', ')})`;
  const verdict = h(
    'p',
    { className: `exercise-verdict ${g.pass ? 'good' : 'bad'}` },
    g.pass
      ? t(
          {
            pt: '✓ Passou: {passed} de {total} casos certos.',
            en: '✓ Pass: {passed} of {total} cases right.',
          },
          { passed: g.passed, total: g.total },
        )
      : t(
          {
            pt: '✗ Não passou: {passed} de {total} casos certos.',
            en: '✗ Fail: {passed} of {total} cases right.',
          },
          { passed: g.passed, total: g.total },
        ),
  );
  const groups = h(
    'p',
    { className: 'exercise-groups' },
    t(
      {
        pt: 'q unitários aleatórios: {r}; q não unitários: {s}; poses conhecidas: {p}. Tolerância 2 × 10⁻⁴ em gl_Position, capturado por transform feedback.',
        en: 'Random unit q: {r}; non-unit q: {s}; known poses: {p}. Tolerance 2 × 10⁻⁴ on gl_Position, captured by transform feedback.',
      },
      {
        r: `${g.groups.random.passed}/${g.groups.random.total}`,
        s: `${g.groups.scaled.passed}/${g.groups.scaled.total}`,
        p: `${g.groups.pose.passed}/${g.groups.pose.total}`,
      },
    ),
  );
  const report: [HTMLElement, ...HTMLElement[]] = [verdict, groups];
  if (g.mistake)
    report.push(
      h(
        'p',
        { className: 'exercise-mistake', 'data-mistake': g.mistake },
        t(MISTAKE_TEXT[g.mistake]),
      ),
    );
  const w = g.worst;
  const row = (label: Bilingual, value: string) =>
    h('tr', {}, h('th', { scope: 'row' }, t(label)), h('td', {}, value));
  report.push(
    h(
      'table',
      { className: 'exercise-worst' },
      h('caption', {}, t({ pt: 'O pior caso', en: 'The worst case' })),
      h(
        'tbody',
        {},
        row(
          { pt: 'u_rotation (x, y, z; w escalar)', en: 'u_rotation (x, y, z; scalar w)' },
          vec(w.q),
        ),
        row({ pt: 'a_position', en: 'a_position' }, vec(w.v)),
        row({ pt: 'esperado (xyz, w = 1)', en: 'expected (xyz, w = 1)' }, vec(w.expected)),
        row({ pt: 'gl_Position obtido', en: 'gl_Position got' }, vec(w.got)),
        row({ pt: 'erro', en: 'error' }, Number.isFinite(w.error) ? formatSmall(w.error) : '∞'),
      ),
    ),
  );
  // The known poses of the WebGL tests, one by one.
  const poses = cases.flatMap((c, i) => (c.kind === 'pose' ? [{ c, got: outputs[i] ?? [] }] : []));
  report.push(
    h(
      'p',
      { className: 'exercise-poses-title' },
      t({ pt: 'Poses conhecidas:', en: 'Known poses:' }),
    ),
    h(
      'ul',
      { className: 'exercise-poses' },
      ...poses.map(({ c, got }) => {
        const expected = expectedRotation(c.q, c.v);
        const right = positionError(got, expected) <= TOLERANCE;
        // A wrong pose says what it should have been.
        const should = right
          ? ''
          : t({ pt: '; esperado {v}', en: '; expected {v}' }, { v: vec(expected) });
        return h(
          'li',
          { className: right ? 'good' : 'bad' },
          `${right ? '✓' : '✗'} ${c.name ?? ''}, v = ${vec(c.v)} → ${vec(got.slice(0, 3))}${should}`,
        );
      }),
    ),
  );
  return report;
}
