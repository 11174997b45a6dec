/**
 * The GLSL editor: CodeMirror 6 with the C-like GLSL mode ported from CodeMirror 5 (keywords, types
 * and built-ins of GLSL), line numbers, undo, bracket matching, and problems shown at their line
 * (the lint gutter and underline, with the message as text in a tooltip and the lint panel).
 * Loaded only by the exercise page, through a dynamic import, so no other page carries it.
 *
 * Tab indents, as in any code editor; Escape then Tab (or Ctrl-M / Alt-Shift-M to toggle) moves the
 * focus out, CodeMirror's convention, so the keyboard is never trapped.
 */
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import {
  bracketMatching,
  defaultHighlightStyle,
  indentOnInput,
  StreamLanguage,
  syntaxHighlighting,
} from '@codemirror/language';
import { shader } from '@codemirror/legacy-modes/mode/clike';
import { lintGutter, lintKeymap, setDiagnostics, type Diagnostic } from '@codemirror/lint';
import { Compartment, EditorState } from '@codemirror/state';
import {
  drawSelection,
  EditorView,
  highlightActiveLine,
  highlightActiveLineGutter,
  keymap,
  lineNumbers,
} from '@codemirror/view';

export interface EditorLine {
  /** 1-based. */
  readonly line: number;
  /** Plain text (CodeMirror puts it in the DOM as text, never as HTML). */
  readonly message: string;
}

export interface GlslEditor {
  readonly view: EditorView;
  text(): string;
  /** Replaces the whole text (a reset, a solution, a link), as one undoable change. */
  setText(text: string): void;
  /** The problems now, each at its line; [] clears them. */
  setProblems(problems: readonly EditorLine[]): void;
  /** The editor's accessible name, in the page's language. */
  setLabel(label: string): void;
  destroy(): void;
}

const glsl = StreamLanguage.define(shader);

export function createGlslEditor(
  parent: HTMLElement,
  options: { doc: string; label: string; onChange: (text: string) => void },
): GlslEditor {
  const label = new Compartment();
  const attributes = (text: string) =>
    EditorView.contentAttributes.of({ 'aria-label': text, 'aria-multiline': 'true' });
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc: options.doc,
      extensions: [
        lineNumbers(),
        highlightActiveLineGutter(),
        highlightActiveLine(),
        history(),
        drawSelection(),
        indentOnInput(),
        bracketMatching(),
        glsl,
        syntaxHighlighting(defaultHighlightStyle, { fallback: true }),
        lintGutter(),
        EditorState.tabSize.of(2),
        // Long lines wrap and the editor grows with its text: nothing scrolls inside it (a phone
        // has no room for a second scrollbar, and a scroll region needs a keyboard way in).
        EditorView.lineWrapping,
        keymap.of([...defaultKeymap, ...historyKeymap, ...lintKeymap, indentWithTab]),
        label.of(attributes(options.label)),
        EditorView.updateListener.of((update) => {
          if (update.docChanged) options.onChange(update.state.doc.toString());
        }),
      ],
    }),
  });
  return {
    view,
    text: () => view.state.doc.toString(),
    setText(text) {
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
    },
    setProblems(problems) {
      const doc = view.state.doc;
      const diagnostics: Diagnostic[] = problems.map((problem) => {
        const line = doc.line(Math.min(Math.max(1, problem.line), doc.lines));
        return { from: line.from, to: line.to, severity: 'error', message: problem.message };
      });
      view.dispatch(setDiagnostics(view.state, diagnostics));
    },
    setLabel(text) {
      view.dispatch({ effects: label.reconfigure(attributes(text)) });
    },
    destroy: () => view.destroy(),
  };
}
