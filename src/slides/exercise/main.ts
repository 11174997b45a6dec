/**
 * "Tarefa": write a vertex shader that rotates the vertices by the quaternion uniform
 * u_rotation. The student types GLSL (ES 3.00 or 1.00) in an editor; their shader draws the model
 * live in its own WebGL context beside the reference rendering, compile errors show at their
 * line, and a grader runs the shader through transform feedback on 245 cases (random, non-unit and
 * the known poses) and names the typical mistakes by their output. The work is kept in
 * localStorage and in the link (compressed).
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { mat4 } from 'gl-matrix';
import { createGpuMesh } from '../../gl/buffers';
import type { FrameInfo } from '../../gl/frame';
import { createAirplane, createAxisLines, createCube } from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { normalizeQuat, quatFromAxisAngle, rotateVec3 } from '../../math/quat';
import { h } from '../../ui/shell/dom';
import { formatNumber } from '../../ui/format/format';
import { actionButton, fieldset, heading, paragraph } from '../../ui/shell/localized';
import { getLanguage, type Language } from '../../ui/shell/preferences';
import { formatVector } from '../../ui/format/quaternion-text';
import { directionAt, spherePointFor } from '../../ui/pointer/sphere-picker';
import { axisLabels, clearStage, createStage } from '../../ui/scene/stage';
import { t, type Bilingual } from '../../ui/shell/strings';
import { angle, choice, defineState, number, type Field } from '../../ui/demo/url-state';
import { mountDemo, type DemoScope, type DemoView } from '../../ui/demo/runtime';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { choiceFor } from '../../ui/widgets/controls';
import { numberSliderFor } from '../../ui/widgets/number-slider';
import { QuaternionReadout } from '../../ui/widgets/readouts';
import type { GradeCase, Grade } from './diagnosis';
import type { GlslEditor } from './editor';
import type { EditorProblem } from './grader';
import { MAX_LINK_CHARS } from './limits';
import { sandwichSource, solution100Source, solutionSource, starterSource } from './sources';
import type { StudentView } from './student-view';
import type * as WorkbenchModule from './workbench';

/** The editor, the student's view and the grader: one chunk loaded after the reference view. */
type Workbench = typeof WorkbenchModule;

const STORAGE_KEY = 'lesson.exercise.source';
const BACKUP_KEY = 'lesson.exercise.before-link';
/** Wait this long after the last keystroke before compiling. */
const DEBOUNCE_MS = 350;
/** A grade not back after this long (ms) shows "Grading…" instead of the last verdict. */
const SLOW_GRADE_MS = 300;
const MODELS = ['airplane', 'cube'] as const;

/** The shader in the link: base64url of its deflate-raw bytes (share.ts); '' for none. */
const sourceField: Field<string> = {
  type: 'text',
  default: '',
  decode(raw) {
    if (/^[A-Za-z0-9_-]*$/.test(raw) && raw.length <= MAX_LINK_CHARS)
      return { ok: true, value: raw };
    return { ok: false, message: BAD_LINK };
  },
  encode: (value) => value,
};

const BAD_LINK: Bilingual = {
  pt: 'O shader do link está corrompido (talvez cortado ao copiar) e não pôde ser lido; o editor mostra o seu último trabalho salvo.',
  en: 'The shader in the link is corrupted (perhaps cut short when copied) and could not be read; the editor shows your last saved work.',
};

const STATE = defineState({
  th: angle({ default: degToRad(60), min: degToRad(-360), max: degToRad(360) }),
  lon: angle({ default: degToRad(30), min: -Math.PI, max: Math.PI }),
  lat: angle({ default: degToRad(40), min: -Math.PI / 2, max: Math.PI / 2 }),
  len: number({ default: 1, min: 0.5, max: 2, step: 0.05 }),
  model: choice(MODELS, 'airplane'),
  src: sourceField,
});

const CAMERA = {
  azimuth: degToRad(35),
  elevation: degToRad(22),
  distance: 7.5,
  target: [0, 0, 0] as const,
};
const SCALE = { airplane: 1.1, cube: 1.25 };

/** The driver's words as they came; the page's own in the reader's language. */
function say(text: string | Bilingual): string {
  return typeof text === 'string' ? text : t(text);
}

function readStorage(key: string): string | null {
  try {
    return localStorage.getItem(key);
  } catch {
    return null;
  }
}

function writeStorage(key: string, value: string | null): void {
  try {
    if (value === null) localStorage.removeItem(key);
    else localStorage.setItem(key, value);
  } catch {
    // Private mode or full storage: the link still carries the work.
  }
}

function isStarter(source: string): boolean {
  return source === starterSource('pt') || source === starterSource('en');
}

function setupExercise(demo: DemoScope<typeof STATE.schema>): DemoView {
  const { context, values } = demo;
  context.stage.closest('.demo')?.classList.add('exercise-demo');

  // ——— The quaternion sent as u_rotation ———
  const rotation = new Float64Array(4);
  const unitRotation = new Float64Array(4);
  const computeRotation = () => {
    quatFromAxisAngle(unitRotation, directionAt(values.lon, values.lat), values.th);
    for (let i = 0; i < 4; i++) rotation[i] = values.len * (unitRotation[i] as number);
    normalizeQuat(unitRotation, rotation);
  };

  // ——— The two views: the reference (the site's shader) and the student's ———
  const referenceHost = h('div', { className: 'exercise-view' });
  const studentHost = h('div', { className: 'exercise-view' });
  const referenceCaption = h('p', { className: 'exercise-view-caption' });
  const studentCaption = h('p', { className: 'exercise-view-caption' });
  const studentState = h('p', { className: 'exercise-view-state', role: 'status' });
  context.stage.append(h('div', { className: 'exercise-views' }, referenceHost, studentHost));

  const geometry = { airplane: createAirplane(), cube: createCube(1), axes: createAxisLines(1.6) };
  referenceHost.append(referenceCaption);
  const stage = demo.view(
    createStage(
      referenceHost,
      {
        pt: 'A referência: o modelo girado pelo shader do site, com os eixos do mundo.',
        en: 'The reference: the model turned by the site’s shader, with the world axes.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          meshes: {
            airplane: createGpuMesh(gl, geometry.airplane),
            cube: createGpuMesh(gl, geometry.cube),
            axes: createGpuMesh(gl, geometry.axes),
          },
        }),
        (gl, { renderer, meshes }, _frame: FrameInfo, viewProjection: mat4) => {
          clearStage(gl);
          renderer.begin(viewProjection, { ambient: 0.6 });
          renderer.draw(meshes.axes);
          renderer.begin(viewProjection);
          renderer.draw(meshes[values.model], unitRotation, [0, 0, 0], SCALE[values.model]);
          // The student's view follows the camera; a frame of the reference alone (a resize, a
          // label) leaves it as it is.
          if (!mat4.exactEquals(studentViewProjection, viewProjection)) {
            mat4.copy(studentViewProjection, viewProjection);
            student?.requestRender();
          }
        },
      ),
      { ...CAMERA, target: [...CAMERA.target] },
    ),
  );
  stage?.setLabels(axisLabels(1.6));

  const studentViewProjection = mat4.create();
  let student: StudentView | null = null;
  // The student's view keeps its place while its code loads.
  const studentSlot = h('div', { className: 'stage-frame student-frame' });
  const createStudent = (kit: Workbench) =>
    new kit.StudentView(
      () => ({
        viewProjection: studentViewProjection,
        model: values.model,
        rotation,
        scale: SCALE,
      }),
      {
        onLost(blamed) {
          lostMessage = blamed
            ? {
                pt: 'O contexto WebGL do seu shader foi perdido logo depois de ele entrar (um shader que demora demais faz o navegador reiniciar a GPU). Ele foi deixado de lado até você editar; a vista volta com o shader anterior.',
                en: 'Your shader’s WebGL context was lost right after it went in (a shader that takes too long makes the browser reset the GPU). It was set aside until you edit; the view comes back with the previous shader.',
              }
            : {
                pt: 'O contexto WebGL do seu shader foi perdido; a vista está sendo refeita.',
                en: 'Your shader’s WebGL context was lost; the view is being rebuilt.',
              };
          renderStudentState();
          context.announce(t(lostMessage));
        },
        onRecovered(source) {
          lostMessage = {
            pt: 'A vista do seu shader voltou depois da perda do contexto WebGL.',
            en: 'Your shader’s view is back after the WebGL context was lost.',
          };
          if (!student) return;
          studentHost.querySelector('.student-frame')?.replaceChildren(student.canvas);
          labelStudentCanvas();
          if (source === null) lastGood = null;
          renderStudentState();
          student?.requestRender();
          // The blamed source is still in the editor: show why it is not drawn.
          check();
        },
      },
    );
  studentHost.append(studentCaption, studentSlot, studentState);
  if (stage) stage.onCameraChange = () => stage.requestRender();
  let lostMessage: Bilingual | null = null;
  /** The source drawing in the student's view, or null. */
  let lastGood: string | null = null;

  const labelStudentCanvas = () =>
    student?.canvas.setAttribute(
      'aria-label',
      t({
        pt: 'O seu shader: o mesmo modelo, girado pelo vertex shader do editor.',
        en: 'Your shader: the same model, turned by the editor’s vertex shader.',
      }),
    );
  const renderCaptions = () => {
    referenceCaption.textContent = t({
      pt: 'Referência (shader do site)',
      en: 'Reference (the site’s shader)',
    });
    studentCaption.textContent = t({ pt: 'O seu shader', en: 'Your shader' });
    labelStudentCanvas();
  };

  // ——— Controls: the quaternion (axis, angle, length) and the model ———
  const angleSlider = angleSliderFor(demo, 'th', { label: { pt: 'Ângulo θ', en: 'Angle θ' } });
  const axisSliders = spherePointFor(
    demo,
    ['lon', 'lat'],
    { pt: 'Eixo a', en: 'Axis a' },
    {
      title: { pt: 'Eixo a da rotação', en: 'Rotation axis a' },
    },
  );
  const lengthSlider = numberSliderFor(demo, 'len', {
    label: { pt: 'Comprimento |q|', en: 'Length |q|' },
    digits: 2,
  });
  const models = choiceFor(demo, 'model', { pt: 'Modelo', en: 'Model' }, [
    { value: 'airplane', label: { pt: 'Avião', en: 'Airplane' } },
    { value: 'cube', label: { pt: 'Cubo com letras', en: 'Lettered cube' } },
  ]);
  context.controls.append(
    fieldset(
      { pt: 'O quatérnio u_rotation', en: 'The quaternion u_rotation' },
      angleSlider.element,
      lengthSlider.element,
    ),
    axisSliders.element,
    models.element,
  );

  // ——— Readouts: what the shader receives, and where +X must land ———
  const quaternionReadout = demo.own(new QuaternionReadout(4));
  const uniformLine = h('p', { className: 'readout-line uniform-line' });
  const lengthLine = h('p', { className: 'readout-line length-line' });
  const markerLine = h('p', { className: 'readout-line marker-line' });
  context.readouts.append(
    heading({ pt: 'O que o shader recebe', en: 'What the shader receives' }),
    quaternionReadout.element,
    uniformLine,
    lengthLine,
    markerLine,
  );
  const marker = new Float64Array(3);
  function renderReadouts(): void {
    quaternionReadout.set(rotation);
    const language = getLanguage();
    const parts = Array.from(rotation, (c) => formatNumber(c, 4, language));
    uniformLine.textContent = `u_rotation = vec4(${parts.join(language === 'pt' ? '; ' : ', ')})`;
    lengthLine.textContent = t(
      {
        pt: '|q| = {length}: a rotação certa é por q/|q|, o mesmo giro de q unitário.',
        en: '|q| = {length}: the right rotation is by q/|q|, the same turn as the unit q.',
      },
      { length: formatNumber(values.len, 2) },
    );
    rotateVec3(marker, unitRotation, [1, 0, 0]);
    markerLine.textContent = t(
      {
        pt: 'O vértice (1; 0; 0) deve ir para {p}.',
        en: 'The vertex (1, 0, 0) must go to {p}.',
      },
      { p: formatVector(marker, 4) },
    );
  }

  // ——— The editor, its status, the grader ———
  const editorHost = h('div', { className: 'exercise-editor', 'data-loading': 'true' });
  const status = h('p', { className: 'exercise-status', role: 'status' });
  const keyHelp = paragraph(
    {
      pt: 'No editor, Tab indenta. Para sair dele com o teclado, aperte Esc e depois Tab (ou Ctrl+M, no Mac Alt+Shift+M, para que Tab passe a mover o foco).',
      en: 'In the editor, Tab indents. To leave it by keyboard, press Esc then Tab (or Ctrl+M, Alt+Shift+M on a Mac, to make Tab move the focus).',
    },
    'key-help',
  );
  const gradeBox = h('section', { className: 'exercise-grade', 'aria-live': 'polite' });
  const confirmBox = h('div', { className: 'exercise-confirm', role: 'group', hidden: true });
  const restoreButton = actionButton(
    { pt: 'Voltar ao meu shader salvo', en: 'Back to my saved shader' },
    () => {
      const saved = readStorage(BACKUP_KEY);
      if (saved === null) return;
      writeStorage(BACKUP_KEY, null);
      restoreButton.hidden = true;
      editor?.setText(saved);
      if (!editor) setSource(saved);
    },
  );
  restoreButton.hidden = readStorage(BACKUP_KEY) === null;
  const resetButton = actionButton({ pt: 'Recomeçar do modelo…', en: 'Reset to starter…' }, () =>
    askFirst(
      {
        pt: 'Trocar o seu shader pelo modelo inicial? O texto atual se perde (dá para desfazer com Ctrl+Z no editor).',
        en: 'Replace your shader with the starter? The current text is lost (Ctrl+Z in the editor undoes it).',
      },
      { pt: 'Sim, recomeçar', en: 'Yes, reset' },
      () => editor?.setText(starterSource(getLanguage())),
    ),
  );
  const solution = solutionPanel();
  const toolbar = h(
    'div',
    { className: 'button-row exercise-toolbar' },
    resetButton,
    restoreButton,
  );
  context.wide.append(
    h(
      'section',
      { className: 'exercise-work' },
      heading({ pt: 'O seu vertex shader', en: 'Your vertex shader' }),
      keyHelp,
      toolbar,
      confirmBox,
      editorHost,
      status,
      gradeBox,
      solution.details,
    ),
  );

  /** An in-page "are you sure?" that takes the focus and gives it back. */
  function askFirst(question: Bilingual, yes: Bilingual, action: () => void): void {
    const opener = document.activeElement as HTMLElement | null;
    const id = 'exercise-confirm-question';
    const text = h('p', { id }, t(question));
    const close = () => {
      confirmBox.hidden = true;
      confirmBox.replaceChildren();
      opener?.focus();
    };
    const yesButton = h('button', { type: 'button', className: 'danger' }, t(yes));
    const noButton = h('button', { type: 'button' }, t({ pt: 'Cancelar', en: 'Cancel' }));
    yesButton.addEventListener('click', () => {
      close();
      action();
    });
    noButton.addEventListener('click', close);
    confirmBox.onkeydown = (event) => {
      if (event.key === 'Escape') {
        event.stopPropagation();
        close();
      }
    };
    confirmBox.setAttribute('aria-labelledby', id);
    confirmBox.replaceChildren(text, h('div', { className: 'button-row' }, yesButton, noButton));
    confirmBox.hidden = false;
    noButton.focus();
  }

  let editor: GlslEditor | null = null;
  let source = readStorage(STORAGE_KEY) ?? starterSource(getLanguage());
  let timer = 0;
  let encodeTurn = 0;
  let problems: EditorProblem[] = [];
  let statusText: Bilingual = { pt: 'Carregando o editor…', en: 'Loading the editor…' };
  let grade: Grade | null = null;
  let gradeOutputs: number[][] = [];
  /** Counts checks: a grade that comes back after a newer check is dropped. */
  let gradeTurn = 0;
  /** A grade is on its way: the box keeps the last one until it comes. */
  let grading = false;
  let gradeNote: Bilingual | null = null;
  let kit: Workbench | null = null;
  let cases: readonly GradeCase[] = [];

  function setSource(next: string): void {
    source = next;
    writeStorage(STORAGE_KEY, isStarter(next) ? null : next);
    window.clearTimeout(timer);
    timer = window.setTimeout(check, DEBOUNCE_MS);
    void updateLink(next);
  }

  async function updateLink(next: string): Promise<void> {
    const turn = ++encodeTurn;
    if (!kit) return;
    const encoded = isStarter(next) ? '' : await kit.encodeSource(next);
    if (turn !== encodeTurn) return;
    demo.set({ src: encoded.length <= MAX_LINK_CHARS ? encoded : '' });
  }

  /** Checks, compiles and grades the source now in the editor. */
  function check(): void {
    window.clearTimeout(timer);
    if (!kit || !student) return;
    const text = source;
    const checked = kit.checkSource(text);
    gradeTurn++;
    grading = false;
    gradeBox.removeAttribute('aria-busy');
    grade = null;
    gradeNote = null;
    if (checked.problems.length > 0) {
      problems = checked.problems.map((p) => ({ line: p.line, text: p.message }));
      statusText = {
        pt: 'Recusado antes de compilar (veja as marcas no editor). O último shader bom continua na tela.',
        en: 'Refused before compiling (see the marks in the editor). The last good shader stays on screen.',
      };
      gradeNote = { pt: 'Não avaliado.', en: 'Not graded.' };
    } else if (student.hung.has(text)) {
      problems = [
        {
          line: 1,
          text: {
            pt: 'Este shader fez o contexto WebGL se perder; edite-o para tentar de novo.',
            en: 'This shader made the WebGL context get lost; edit it to try again.',
          },
        },
      ];
      statusText = {
        pt: 'Deixado de lado: o contexto se perdeu com este shader.',
        en: 'Set aside: the context was lost with this shader.',
      };
    } else if (!student.available) {
      problems = [];
      statusText = {
        pt: 'Sem WebGL2 para o seu shader neste navegador.',
        en: 'No WebGL2 for your shader in this browser.',
      };
    } else {
      const built = student.install(text, checked.version);
      if (!built.ok) {
        problems = [...built.problems];
        statusText = {
          pt: 'Erro de compilação (veja as marcas no editor). O último shader bom continua na tela.',
          en: 'Compile error (see the marks in the editor). The last good shader stays on screen.',
        };
        gradeNote = { pt: 'Não avaliado.', en: 'Not graded.' };
      } else {
        problems = [];
        lastGood = text;
        lostMessage = null;
        const version = checked.version === '300 es' ? 'GLSL ES 3.00' : 'GLSL ES 1.00';
        statusText = {
          pt: `Compilou (${version}) e está na tela.`,
          en: `Compiled (${version}) and on screen.`,
        };
        void gradeLive(kit, student, gradeTurn);
      }
    }
    renderWork();
  }

  /**
   * Grades the shader just made live. The outputs come back a few frames later; until then the
   * grade box keeps what it showed (marked busy, so a screen reader waits for the new verdict),
   * and a newer check makes this one's result stale.
   */
  async function gradeLive(bench: Workbench, view: StudentView, turn: number): Promise<void> {
    grading = true;
    gradeBox.setAttribute('aria-busy', 'true');
    // Usually the outputs are back within a few frames; when they are slow (a background tab's
    // timers, a busy GPU), the box stops showing the previous shader's verdict.
    const slow = window.setTimeout(() => {
      if (turn !== gradeTurn || !grading) return;
      gradeNote = { pt: 'Avaliando…', en: 'Grading…' };
      renderGrade();
    }, SLOW_GRADE_MS);
    const outputs = await view.grade(cases).catch(() => null);
    window.clearTimeout(slow);
    if (turn !== gradeTurn || disposed) return;
    grading = false;
    gradeBox.removeAttribute('aria-busy');
    try {
      grade = outputs ? bench.diagnose(cases, outputs) : null;
      gradeOutputs = outputs ?? [];
      gradeNote = null;
    } catch {
      grade = null;
      gradeNote = { pt: 'Não avaliado.', en: 'Not graded.' };
    }
    renderGrade();
  }

  function renderWork(): void {
    // The page's words first, the driver's message (English) beside them.
    const driverSaid = t({ pt: 'o driver disse', en: 'the driver said' });
    editor?.setProblems(
      problems.map((p) => ({
        line: p.line,
        message: say(p.text) + (p.driver ? ` (${driverSaid}: ${p.driver})` : ''),
      })),
    );
    const items = problems.map((p) =>
      h(
        'li',
        {},
        `${t({ pt: 'Linha', en: 'Line' })} ${p.line}: ${say(p.text)}`,
        ...(p.driver
          ? [
              h(
                'span',
                { className: 'exercise-driver' },
                ` (${driverSaid}: `,
                h('span', { lang: 'en' }, p.driver),
                ')',
              ),
            ]
          : []),
      ),
    );
    status.replaceChildren(
      h('strong', {}, t(statusText)),
      ...(items.length > 0 ? [h('ul', { className: 'exercise-problems' }, ...items)] : []),
    );
    status.classList.toggle('bad', problems.length > 0);
    renderStudentState();
    // While a grade is on its way the box keeps the last one (no flash of "not graded").
    if (!grading) renderGrade();
  }

  function renderStudentState(): void {
    studentState.textContent = lostMessage
      ? t(lostMessage)
      : lastGood === null
        ? t({
            pt: 'Nenhum shader seu compilou ainda.',
            en: 'None of your shaders has compiled yet.',
          })
        : '';
    studentState.hidden = studentState.textContent === '';
  }

  function renderGrade(): void {
    const title = heading({ pt: 'Avaliação', en: 'Grade' });
    if (!grade || !kit) {
      const note = t(gradeNote ?? { pt: 'Ainda não avaliado.', en: 'Not graded yet.' });
      gradeBox.replaceChildren(title, h('p', {}, note));
      // The announcer would otherwise still hold the last verdict, which no longer stands.
      if (gradeNote) context.announce(note);
      return;
    }
    const [verdict, ...details] = kit.gradeReport(grade, cases, gradeOutputs);
    gradeBox.replaceChildren(title, verdict, ...details);
    context.announce(verdict.textContent ?? '');
  }

  function solutionPanel(): { details: HTMLElement; render: () => void } {
    const details = h('details', { className: 'exercise-solution' });
    const summary = h('summary', {});
    const body = h('div', {});
    details.append(summary, body);
    const render = () => {
      const language = getLanguage();
      summary.textContent = t({ pt: 'Mostrar a solução', en: 'Show solution' });
      const use = (text: string) => {
        const button = h(
          'button',
          { type: 'button' },
          t({ pt: 'Pôr no editor…', en: 'Put in the editor…' }),
        );
        button.addEventListener('click', () =>
          askFirst(
            {
              pt: 'Trocar o seu shader por esta solução? (Ctrl+Z no editor desfaz.)',
              en: 'Replace your shader with this solution? (Ctrl+Z in the editor undoes it.)',
            },
            { pt: 'Sim, trocar', en: 'Yes, replace' },
            () => editor?.setText(text),
          ),
        );
        return button;
      };
      body.replaceChildren(
        h(
          'p',
          {},
          t({
            pt: 'A forma barata: com u = q.xyz e w = q.w, t = 2 (u × v) e v′ = v + w t + u × t. São dois produtos vetoriais: 18 multiplicações ao todo, contra 24 a 32 dos dois produtos de Hamilton do sanduíche (24 quando se aproveitam os zeros de p = ⟨0, v⟩). Ela vale só para |q| = 1, por isso o normalize na primeira linha.',
            en: 'The cheap form: with u = q.xyz and w = q.w, t = 2 (u × v) and v′ = v + w t + u × t. That is two cross products: 18 multiplications in all, against 24 to 32 for the sandwich’s two Hamilton products (24 when the zeros of p = ⟨0, v⟩ are used). It holds only for |q| = 1, hence the normalize on the first line.',
          }),
        ),
        h(
          'pre',
          { className: 'exercise-code', tabindex: 0 },
          h('code', {}, solutionSource(language)),
        ),
        use(solutionSource(language)),
        h(
          'p',
          {},
          t({
            pt: 'O sanduíche literal, p′ = q p q⁻¹ com p = ⟨0, v⟩: dois produtos de Hamilton e a inversa de verdade q⁻¹ = q*/|q|², que vale para qualquer q ≠ 0 (a escala de q se cancela). Expandindo esses produtos com |q| = 1 chega-se à forma barata.',
            en: 'The literal sandwich, p′ = q p q⁻¹ with p = ⟨0, v⟩: two Hamilton products and the true inverse q⁻¹ = q*/|q|², which holds for any q ≠ 0 (the scale of q cancels). Expanding those products with |q| = 1 gives the cheap form.',
          }),
        ),
        h(
          'pre',
          { className: 'exercise-code', tabindex: 0 },
          h('code', {}, sandwichSource(language)),
        ),
        use(sandwichSource(language)),
        h(
          'p',
          {},
          t({
            pt: 'Para WebGL1 (GLSL ES 1.00): sem a linha #version, attribute no lugar de in e varying no lugar de out.',
            en: 'For WebGL1 (GLSL ES 1.00): no #version line, attribute instead of in and varying instead of out.',
          }),
        ),
        h(
          'pre',
          { className: 'exercise-code', tabindex: 0 },
          h('code', {}, solution100Source(language)),
        ),
        use(solution100Source(language)),
      );
    };
    return { details, render };
  }

  // ——— Start: the link's shader, or the saved one, or the starter ———
  const linked = values.src;
  const start = async (loaded: Workbench) => {
    kit = loaded;
    cases = kit.gradeCases();
    student = createStudent(kit);
    studentSlot.replaceWith(student.element);
    labelStudentCanvas();
    student.requestRender();
    if (linked !== '') {
      const decoded = await kit.decodeSource(linked);
      if (decoded.ok) {
        const saved = readStorage(STORAGE_KEY);
        if (saved !== null && saved !== decoded.source) {
          writeStorage(BACKUP_KEY, saved);
          restoreButton.hidden = false;
        }
        source = decoded.source;
        writeStorage(STORAGE_KEY, isStarter(source) ? null : source);
      } else {
        const notices = STATE.parse(location.search).notices.map((n) => n.message);
        context.showNotices([...notices, BAD_LINK]);
        demo.set({ src: '' });
        void updateLink(source);
      }
    }
    check();
    if (disposed) return;
    editor = kit.createGlslEditor(editorHost, {
      doc: source,
      label: t({ pt: 'Código do vertex shader (GLSL)', en: 'Vertex shader source (GLSL)' }),
      onChange: setSource,
    });
    editorHost.removeAttribute('data-loading');
    renderWork();
  };
  /** Set when the demo is left: a compile or grade still on its way is dropped. */
  let disposed = false;
  demo.own(() => {
    disposed = true;
    window.clearTimeout(timer);
    editor?.destroy();
    student?.dispose();
  });
  demo.load(import('./workbench'), (loaded) => void start(loaded));

  /** The language the words below were written in: its change may share a frame with a state's. */
  let wordsIn: Language | null = null;
  return {
    render({ cause, changed }) {
      computeRotation();
      renderReadouts();
      student?.requestRender();
      if (cause !== 'state' || getLanguage() !== wordsIn) {
        // The words that follow the preferences only.
        wordsIn = getLanguage();
        renderCaptions();
        solution.render();
        editor?.setLabel(
          t({ pt: 'Código do vertex shader (GLSL)', en: 'Vertex shader source (GLSL)' }),
        );
        renderWork();
      } else if (['th', 'lon', 'lat', 'len'].some((key) => changed.has(key)))
        context.announce(quaternionReadout.summary());
    },
  };
}

mountDemo(STATE, setupExercise);
