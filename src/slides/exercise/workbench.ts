/**
 * What the exercise loads once its reference view is up, in one chunk with the editor: the
 * student's view, the checks, the grader, its report and the link codec. None of it is needed to
 * draw the reference, and together they would put the page over its initial JavaScript budget.
 */
export { createGlslEditor } from './editor';
export { StudentView } from './student-view';
export { checkSource } from './glsl-check';
export { diagnose, gradeCases } from './diagnosis';
export { gradeReport } from './grade-report';
export { decodeSource, encodeSource } from './share';
