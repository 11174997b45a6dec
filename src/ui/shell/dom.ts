/** Small DOM helpers: elements built from code, text set as text (never parsed as HTML). */

type Attributes = Record<string, string | number | boolean | undefined>;

/** An element with attributes and children; strings become text nodes. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attributes: Attributes = {},
  ...children: (Node | string | null | undefined | false)[]
): HTMLElementTagNameMap[K] {
  const element = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (value === undefined || value === false) continue;
    if (name === 'className') element.className = String(value);
    else element.setAttribute(name, value === true ? '' : String(value));
  }
  for (const child of children) {
    if (child === null || child === undefined || child === false) continue;
    element.append(typeof child === 'string' ? document.createTextNode(child) : child);
  }
  return element;
}

const SVG_NAMESPACE = 'http://www.w3.org/2000/svg';

/** An SVG element with attributes and, optionally, text (figures drawn in the readouts). */
export function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attributes: Record<string, string | number>,
  text?: string,
): SVGElementTagNameMap[K] {
  const element = document.createElementNS(SVG_NAMESPACE, tag);
  for (const [name, value] of Object.entries(attributes)) element.setAttribute(name, String(value));
  if (text !== undefined) element.textContent = text;
  return element;
}

let counter = 0;
/** A unique id for label/aria wiring. */
export function uid(prefix: string): string {
  counter += 1;
  return `${prefix}-${counter}`;
}

/** One line of a readout: its label, then its value (`readout-line`, plus any extra classes). */
export function readoutLine(label: string, value: string, className = ''): HTMLParagraphElement {
  return h(
    'p',
    { className: `readout-line ${className}`.trim() },
    h('span', { className: 'readout-label' }, label),
    ' ',
    value,
  );
}

/** What takes the keys a page would otherwise use (typing, choosing). */
export const EDITABLE = 'input, select, textarea, [contenteditable=""], [contenteditable="true"]';
