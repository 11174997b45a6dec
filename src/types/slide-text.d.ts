/** A slide's prose, converted at build time by `build/slide-text.ts` (HTML with typeset math). */
declare module '*.md?slide-text' {
  const text: { readonly pt: string; readonly en: string };
  export default text;
}
