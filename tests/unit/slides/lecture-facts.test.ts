/**
 * What the slides' prose and summaries say about facts a review found stated wrongly or left out:
 * each line names a slide, a language and what its text (as built, with each formula's TeX kept in
 * its MathML annotation) must hold.
 */
import { describe, expect, it } from 'vitest';
import { readSlideText } from '../../../vite-plugins/slide-text';
import { slides } from '../../../src/slides/manifest';

const built = new Map<string, { pt: string; en: string }>();
const text = (slug: string) => {
  const found = built.get(slug) ?? readSlideText(`src/slides/${slug}/text.md`);
  built.set(slug, found);
  return found;
};
const slide = (slug: string) => {
  const found = slides.find((s) => s.slug === slug);
  if (!found) throw new Error(`no slide ${slug}`);
  return found;
};
const REPORT = 'href="https://web.mit.edu/2.998/www/QuaternionReport1.pdf"';

describe('the slides say what the lecture says, rightly', () => {
  it.each([
    // Two orders of a product: the same quaternion, opposite ones, or different rotations.
    ['quaternion-rotation', 'pt', '2\\,\\mathbf{v}_1 \\times \\mathbf{v}_2'],
    ['quaternion-rotation', 'pt', 'meias-voltas em torno de eixos perpendiculares'],
    ['quaternion-rotation', 'en', 'two half turns about perpendicular axes'],
    // Where acos gives θ = 0, the axis is v/0, not 0/0.
    ['quaternion-to-axis-angle', 'pt', '\\mathbf{v}/0'],
    ['quaternion-to-axis-angle', 'en', '\\mathbf{v}/0'],
    // The lecture's regrouping of the product and its remark on vector calculus.
    [
      'quaternion-product',
      'pt',
      '\\mathbf{p}_v\\mathbf{q}_v = -\\mathbf{p}_v \\cdot \\mathbf{q}_v + \\mathbf{p}_v \\times \\mathbf{q}_v',
    ],
    [
      'quaternion-product',
      'en',
      '\\mathbf{p}_v\\mathbf{q}_v = -\\mathbf{p}_v \\cdot \\mathbf{q}_v + \\mathbf{p}_v \\times \\mathbf{q}_v',
    ],
    ['quaternions', 'pt', 'os quatérnios generalizam o cálculo vetorial'],
    ['quaternions', 'en', 'quaternions generalize vector calculus'],
    // The lecture's further reading, with its address, where the slides draw on it.
    ['quaternion-interpolation', 'pt', REPORT],
    ['quaternion-interpolation', 'en', REPORT],
    ['multi-key-interpolation', 'pt', REPORT],
    ['multi-key-interpolation', 'en', REPORT],
    ['lerp-slerp', 'pt', REPORT],
    ['lerp-slerp', 'en', REPORT],
    ['exercise', 'pt', REPORT],
    ['exercise', 'en', REPORT],
    // Quaternions come in the same part as the complex numbers.
    ['complex-rotation', 'pt', 'o assunto dos próximos slides desta mesma parte'],
    ['complex-rotation', 'en', 'the subject of the next slides in this same part'],
  ] as const)('%s (%s) holds “%s”', (slug, lang, expected) => {
    // A boolean, not toContain: a failure would print the whole page of KaTeX.
    expect(text(slug)[lang].includes(expected)).toBe(true);
  });

  it('complex-rotation and the quaternion slides are one part', () => {
    expect(slide('complex-rotation').part).toBe(slide('quaternions').part);
  });

  it('the summaries: arcs on S³ under and over 90°, turns under and over 180°; v/0, not 0/0', () => {
    const interpolation = slide('quaternion-interpolation').summary;
    expect(interpolation.pt).toContain('um de menos e outro de mais de 90°');
    expect(interpolation.en).toContain('one under and one over 90°: turns under and over 180°');
    const axisAngle = slide('quaternion-to-axis-angle').summary;
    expect(axisAngle.pt).toContain('v/0 com v ≠ 0');
    expect(axisAngle.en).toContain('v/0 with v ≠ 0');
  });
});
