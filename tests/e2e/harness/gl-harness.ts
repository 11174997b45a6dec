/**
 * The WebGL layer under test, driven from Playwright through `window.glHarness`. Everything here
 * uses the site's own modules (src/gl, src/math, shaders/), so the tests prove what the demos run.
 */
import { mat4, type quat } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../../src/gl/buffers';
import { createContext, showNoWebGL } from '../../../src/gl/context';
import { FrameLoop, type Scene } from '../../../src/gl/frame';
import {
  createAirplane,
  createArrow,
  createAxes,
  createCube,
  createGreatCircle,
  createSphere,
  createTorus,
  MeshBuilder,
  type Mesh,
} from '../../../src/gl/geometry';
import { ATTRIBUTES } from '../../../src/gl/buffers';
import { createProgram, resolveIncludes } from '../../../src/gl/program';
import quatVertex100 from '../../../shaders/quat-rotate-100.vert?raw';
import shadeFragment100 from '../../../shaders/shade-100.frag?raw';
import { lookAtPerspective, MeshRenderer } from '../../../src/gl/renderer';
import {
  hamilton,
  normalizeQuat,
  quatFromAxisAngle,
  randomUnitQuat,
  rotateVec3,
  seededRandom,
} from '../../../src/math';

const MAGENTA: [number, number, number] = [1, 0, 1];
const CLEAR: [number, number, number] = [0.1, 0.1, 0.12];

/** The same cases on every run: the library's seeded generator, rotations uniform on S³. */
const random = seededRandom;
const randomQuat = (next: () => number): quat => randomUnitQuat(new Float64Array(4), next);

function offscreen(width: number, height: number): WebGL2RenderingContext {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const gl = createContext(canvas, { antialias: false, preserveDrawingBuffer: true });
  if (!gl) throw new Error('no WebGL2');
  return gl;
}

function readPixels(gl: WebGL2RenderingContext): Uint8Array {
  const pixels = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
  gl.readPixels(
    0,
    0,
    gl.drawingBufferWidth,
    gl.drawingBufferHeight,
    gl.RGBA,
    gl.UNSIGNED_BYTE,
    pixels,
  );
  return pixels;
}

const EYE = [3.4, 2.6, 2.2] as const;

function camera(width: number, height: number): mat4 {
  return lookAtPerspective(mat4.create(), EYE, [0, 0, 0], width / height);
}

/** 1. quatRotate (shaders/quat.glsl) on the GPU against rotateVec3 on the CPU, by transform feedback. */
function feedback(count: number, seed: number) {
  const gl = offscreen(1, 1);
  const program = createProgram(gl, {
    name: 'quat-feedback.vert',
    vertex: `#version 300 es
      precision highp float;
      #include "quat.glsl"
      in vec4 a_q;
      in vec3 a_v;
      out vec3 v_rotated;
      void main() { v_rotated = quatRotate(a_q, a_v); gl_Position = vec4(0.0); }`,
    fragment: `#version 300 es
      precision mediump float;
      out vec4 color;
      void main() { color = vec4(1.0); }`,
    feedbackVaryings: ['v_rotated'],
  });
  const next = random(seed);
  const qs = new Float32Array(count * 4);
  const vs = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) {
    qs.set(randomQuat(next), i * 4);
    for (let k = 0; k < 3; k++) vs[i * 3 + k] = (next() * 2 - 1) * 2;
  }
  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  for (const [name, data, size] of [
    ['a_q', qs, 4],
    ['a_v', vs, 3],
  ] as const) {
    const location = gl.getAttribLocation(program, name);
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
  }
  const output = gl.createBuffer();
  gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, output);
  gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, count * 3 * 4, gl.STATIC_READ);
  const tf = gl.createTransformFeedback();
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, tf);
  gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, output);
  gl.useProgram(program);
  gl.enable(gl.RASTERIZER_DISCARD);
  gl.beginTransformFeedback(gl.POINTS);
  gl.drawArrays(gl.POINTS, 0, count);
  gl.endTransformFeedback();
  gl.disable(gl.RASTERIZER_DISCARD);
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
  const got = new Float32Array(count * 3);
  gl.getBufferSubData(gl.TRANSFORM_FEEDBACK_BUFFER, 0, got);

  let maxError = 0;
  let worst = {
    q: [] as number[],
    v: [] as number[],
    expected: [] as number[],
    got: [] as number[],
  };
  const expected = new Float64Array(3);
  for (let i = 0; i < count; i++) {
    const q = qs.subarray(i * 4, i * 4 + 4);
    const v = vs.subarray(i * 3, i * 3 + 3);
    // The CPU reference in double precision on the very float32 inputs the GPU received.
    rotateVec3(expected, Float64Array.from(q), Float64Array.from(v));
    for (let k = 0; k < 3; k++) {
      const error = Math.abs((got[i * 3 + k] as number) - (expected[k] as number));
      if (error > maxError) {
        maxError = error;
        worst = {
          q: [...q],
          v: [...v],
          expected: [...expected],
          got: [...got.subarray(i * 3, i * 3 + 3)],
        };
      }
    }
  }
  return { count, maxError, worst, glError: gl.getError() };
}

/** 2. The airplane through the quaternion shader and through the matrix shader, pixel by pixel. */
function renderParity(count: number, seed: number, size = 256) {
  const gl = offscreen(size, size);
  const plane = createGpuMesh(gl, createAirplane());
  const quaternion = new MeshRenderer(gl, 'quaternion');
  const matrix = new MeshRenderer(gl, 'matrix');
  const viewProjection = camera(size, size);
  const next = random(seed);
  const draw = (renderer: MeshRenderer, rotation: quat) => {
    gl.clearColor(...CLEAR, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    renderer.begin(viewProjection);
    renderer.draw(plane, rotation, [0, 0, 0], 1.2);
    return readPixels(gl);
  };
  const results: { differing: number; maxDifference: number; covered: number }[] = [];
  for (let i = 0; i < count; i++) {
    const rotation = randomQuat(next);
    const a = draw(quaternion, rotation);
    const b = draw(matrix, rotation);
    let differing = 0,
      maxDifference = 0,
      covered = 0;
    for (let p = 0; p < a.length; p += 4) {
      let pixelDifference = 0;
      for (let c = 0; c < 3; c++)
        pixelDifference = Math.max(
          pixelDifference,
          Math.abs((a[p + c] as number) - (b[p + c] as number)),
        );
      if (pixelDifference > 1) differing++;
      maxDifference = Math.max(maxDifference, pixelDifference);
      if (Math.abs((a[p] as number) - Math.round(CLEAR[0] * 255)) > 2) covered++;
    }
    results.push({
      differing: differing / (size * size),
      maxDifference,
      covered: covered / (size * size),
    });
  }
  return { results, glError: gl.getError() };
}

/** A magenta ball around the point (1, 0, 0) of model space: the +X marker. */
function markerMesh(): Mesh {
  const ball = createSphere(0.06, MAGENTA, 16, 8);
  return new MeshBuilder().append(ball, (p, n) => [[p[0] + 1, p[1], p[2]], n]).build();
}

/** 3. Where the +X marker lands after a rotation, on the GPU and by the CPU's math. */
function markerPose(rotation: number[], width = 320, height = 240) {
  const gl = offscreen(width, height);
  const marker = createGpuMesh(gl, markerMesh());
  const renderer = new MeshRenderer(gl);
  const viewProjection = camera(width, height);
  gl.clearColor(...CLEAR, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  renderer.begin(viewProjection, { ambient: 1 });
  const q = Float64Array.from(rotation);
  renderer.draw(marker, q);
  const pixels = readPixels(gl);
  let sx = 0,
    sy = 0,
    n = 0;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const p = (y * width + x) * 4;
      if (
        (pixels[p] as number) > 200 &&
        (pixels[p + 1] as number) < 60 &&
        (pixels[p + 2] as number) > 200
      ) {
        sx += x + 0.5;
        sy += y + 0.5;
        n++;
      }
    }
  }
  // CPU: rotate +X, project, to window coordinates (origin at the bottom left, as readPixels).
  const p = rotateVec3(new Float64Array(3), q, [1, 0, 0]);
  const clip = [0, 1, 2, 3].map((r) =>
    [0, 1, 2, 3].reduce(
      (sum, c) => sum + (viewProjection[c * 4 + r] as number) * (c < 3 ? (p[c] as number) : 1),
      0,
    ),
  );
  const expected = [
    ((clip[0]! / clip[3]! + 1) / 2) * width,
    ((clip[1]! / clip[3]! + 1) / 2) * height,
  ];
  return {
    expected,
    found: n > 0 ? [sx / n, sy / n] : null,
    pixels: n,
    rotated: [...p],
    glError: gl.getError(),
  };
}

/** A scene on the page's visible canvas, through the frame loop, for the loss and idle drills. */
let loop: FrameLoop | undefined;
function startScene() {
  const canvas = document.getElementById('view') as HTMLCanvasElement;
  const gl = createContext(canvas, { antialias: false, preserveDrawingBuffer: true });
  if (!gl) throw new Error('no WebGL2');
  let renderer: MeshRenderer | undefined;
  let plane: GpuMesh | undefined;
  let setups = 0;
  const scene: Scene = {
    setup(context) {
      setups++;
      renderer = new MeshRenderer(context);
      plane = createGpuMesh(context, createAirplane());
    },
    draw(context, frame) {
      context.clearColor(...CLEAR, 1);
      context.clear(context.COLOR_BUFFER_BIT | context.DEPTH_BUFFER_BIT);
      if (!renderer || !plane) return;
      renderer.begin(camera(frame.width, frame.height), { ambient: 1 });
      renderer.draw(plane, [0, 0, 0, 1], [0, 0, 0], 1.3);
    },
    teardown() {
      renderer?.dispose();
      plane?.dispose();
    },
  };
  loop = new FrameLoop(canvas, gl, scene);
  const loseExtension = gl.getExtension('WEBGL_lose_context');
  return {
    frames: () => loop?.framesDrawn ?? 0,
    setups: () => setups,
    request: () => loop?.requestRender(),
    lost: () => loop?.isContextLost ?? false,
    size: () => [canvas.width, canvas.height],
    /** Is the centre pixel drawn (not the clear colour)? Reads the visible canvas's buffer. */
    centreDrawn: () => {
      const pixel = new Uint8Array(4);
      gl.readPixels(
        Math.floor(canvas.width / 2),
        Math.floor(canvas.height / 2),
        1,
        1,
        gl.RGBA,
        gl.UNSIGNED_BYTE,
        pixel,
      );
      return Math.abs((pixel[0] as number) - Math.round(CLEAR[0] * 255)) > 10;
    },
    // Taken before the loss: a lost context hands out no extensions.
    loseContext: () => loseExtension?.loseContext(),
    restoreContext: () => loseExtension?.restoreContext(),
    dispose: () => loop?.dispose(),
  };
}

/** Every mesh of the lesson side by side, to look at (the screenshot test and a person). */
function gallery(width = 960, height = 540) {
  const canvas = document.createElement('canvas');
  canvas.id = 'gallery';
  canvas.width = width;
  canvas.height = height;
  canvas.style.width = `${width}px`;
  canvas.style.height = `${height}px`;
  document.body.prepend(canvas);
  const gl = createContext(canvas, { antialias: true, preserveDrawingBuffer: true });
  if (!gl) throw new Error('no WebGL2');
  const renderer = new MeshRenderer(gl);
  const tilt = normalizeQuat(new Float64Array(4), [0.1, -0.05, 0.35, 0.93]);
  const items: [Mesh, quat, number][] = [
    [createCube(), tilt, 1.4],
    [createAirplane(), normalizeQuat(new Float64Array(4), [0.05, 0.08, 0.5, 0.86]), 0.9],
    [createAxes(), [0, 0, 0, 1], 1],
    [
      createTorus(1, 0.06, [0.85, 0.2, 0.2]),
      normalizeQuat(new Float64Array(4), [0.5, 0, 0, 0.87]),
      0.9,
    ],
    [createSphere(1, [0.55, 0.65, 0.8]), [0, 0, 0, 1], 0.8],
    [createGreatCircle([0.3, 0.2, 1], 1, [0.9, 0.6, 0.1]), [0, 0, 0, 1], 0.9],
    [createArrow(1.6, [0.9, 0.5, 0.1]), normalizeQuat(new Float64Array(4), [0.3, 0.3, 0, 0.9]), 1],
  ];
  gl.clearColor(0.97, 0.96, 0.94, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  const columns = 4,
    cell = width / columns;
  items.forEach(([mesh, rotation, scale], i) => {
    const x = (i % columns) * cell,
      y = height - (Math.floor(i / columns) + 1) * (height / 2);
    gl.viewport(x, y, cell, height / 2);
    renderer.begin(camera(cell, height / 2));
    const gpu = createGpuMesh(gl, mesh);
    renderer.draw(gpu, rotation, [0, 0, 0], scale);
    gpu.dispose();
  });
  return gl.getError();
}

/**
 * Frame time of a scene at 800×600 (the median over batches of 10 frames, each frame ended by a
 * 1-pixel readPixels, which waits for the GPU where gl.finish() does not), through the quaternion
 * and the matrix shader, batch by batch in turn so both see the same machine state.
 */
function frameTimes(
  sceneName: 'airplane' | 'gimbal' | 'rings' | 'empty',
  frames = 60,
  width = 800,
  height = 600,
  antialias: boolean | 'auto' = 'auto',
) {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const gl = createContext(canvas, { antialias });
  if (!gl) throw new Error('no WebGL2');
  const routes = {
    quaternion: new MeshRenderer(gl, 'quaternion'),
    matrix: new MeshRenderer(gl, 'matrix'),
  };
  const plane = createGpuMesh(gl, createAirplane());
  const rings = [
    createGpuMesh(gl, createTorus(1.7, 0.05, [0.85, 0.2, 0.2])),
    createGpuMesh(gl, createTorus(1.5, 0.05, [0.2, 0.7, 0.3])),
    createGpuMesh(gl, createTorus(1.3, 0.05, [0.2, 0.4, 0.9])),
  ];
  const axes = createGpuMesh(gl, createAxes(1.2));
  const triangles =
    sceneName === 'airplane'
      ? plane.count / 3
      : (plane.count + axes.count + rings.reduce((sum, r) => sum + r.count, 0)) / 3;
  const viewProjection = camera(width, height);
  const pixel = new Uint8Array(4);
  const yaw = new Float64Array(4),
    pitch = new Float64Array(4),
    roll = new Float64Array(4);
  const draw = (renderer: MeshRenderer, frame: number) => {
    const t = frame * 0.05;
    quatFromAxisAngle(yaw, [0, 0, 1], t);
    hamilton(pitch, yaw, quatFromAxisAngle(pitch, [0, 1, 0], 0.7 * t));
    hamilton(roll, pitch, quatFromAxisAngle(roll, [1, 0, 0], 0.4 * t));
    gl.viewport(0, 0, width, height);
    gl.clearColor(...CLEAR, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    renderer.begin(viewProjection);
    if (sceneName === 'empty') {
      // Clear and read back only: the fixed cost of a frame.
    } else if (sceneName === 'rings') {
      for (const ring of rings) renderer.draw(ring, yaw);
    } else if (sceneName === 'gimbal') {
      renderer.draw(axes);
      // Outer ring turns with yaw, the middle with yaw·pitch, the inner with yaw·pitch·roll.
      renderer.draw(rings[0]!, yaw);
      renderer.draw(
        rings[1]!,
        hamilton(
          new Float64Array(4),
          pitch,
          quatFromAxisAngle(new Float64Array(4), [1, 0, 0], Math.PI / 2),
        ),
      );
      renderer.draw(
        rings[2]!,
        hamilton(
          new Float64Array(4),
          roll,
          quatFromAxisAngle(new Float64Array(4), [0, 1, 0], Math.PI / 2),
        ),
      );
      renderer.draw(plane, roll, [0, 0, 0], 0.5);
    } else {
      renderer.draw(plane, roll, [0, 0, 0], 1.2);
    }
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  };
  const times = { quaternion: [] as number[], matrix: [] as number[] };
  for (let f = 0; f < 10; f++) {
    draw(routes.quaternion, f);
    draw(routes.matrix, f);
  }
  // Batches of 10 frames per route, in alternating order: performance.now() is coarsened to
  // 0.1 ms in the browser, too coarse for one frame; the batch's mean is not.
  const batch = 10;
  for (let b = 0; b < frames / batch; b++) {
    for (const route of b % 2
      ? (['matrix', 'quaternion'] as const)
      : (['quaternion', 'matrix'] as const)) {
      const start = performance.now();
      for (let f = 0; f < batch; f++) draw(routes[route], b * batch + f);
      times[route].push((performance.now() - start) / batch);
    }
  }
  const median = (values: number[]) => {
    const sorted = [...values].sort((a, b) => a - b);
    return sorted[Math.floor(sorted.length / 2)] as number;
  };
  return {
    scene: sceneName,
    antialias: gl.getContextAttributes()?.antialias ?? false,
    triangles,
    width,
    height,
    frames,
    quaternionMs: median(times.quaternion),
    matrixMs: median(times.matrix),
    glError: gl.getError(),
  };
}

/**
 * The GLSL ES 1.00 twins on a WebGL1 context: they compile, link and draw the airplane, rotated by
 * the same quaternion, onto the same pixels as the 3.00 shaders on WebGL2.
 */
function webgl1Twins(size = 128) {
  const rotation = normalizeQuat(new Float64Array(4), [0.2, -0.3, 0.4, 0.8]);
  const mesh = createAirplane();
  const viewProjection = camera(size, size);

  const canvas1 = document.createElement('canvas');
  canvas1.width = canvas1.height = size;
  const gl1 = canvas1.getContext('webgl', { antialias: false, preserveDrawingBuffer: true });
  if (!gl1) return { webgl1: false, linked: false, log: 'no WebGL1', matching: 0, covered: 0 };
  const compile = (type: number, source: string) => {
    const shader = gl1.createShader(type) as WebGLShader;
    gl1.shaderSource(shader, resolveIncludes(source));
    gl1.compileShader(shader);
    return shader;
  };
  const program = gl1.createProgram() as WebGLProgram;
  const vs = compile(gl1.VERTEX_SHADER, quatVertex100);
  const fs = compile(gl1.FRAGMENT_SHADER, shadeFragment100);
  gl1.attachShader(program, vs);
  gl1.attachShader(program, fs);
  for (const [name, location] of Object.entries(ATTRIBUTES))
    gl1.bindAttribLocation(program, location, name);
  gl1.linkProgram(program);
  const linked = gl1.getProgramParameter(program, gl1.LINK_STATUS) as boolean;
  const log = [gl1.getShaderInfoLog(vs), gl1.getShaderInfoLog(fs), gl1.getProgramInfoLog(program)]
    .join('')
    .trim();
  if (!linked) return { webgl1: true, linked, log, matching: 0, covered: 0 };
  gl1.useProgram(program);
  for (const [name, data] of [
    ['a_position', mesh.positions],
    ['a_normal', mesh.normals],
    ['a_color', mesh.colors],
  ] as const) {
    const buffer = gl1.createBuffer();
    gl1.bindBuffer(gl1.ARRAY_BUFFER, buffer);
    gl1.bufferData(gl1.ARRAY_BUFFER, data, gl1.STATIC_DRAW);
    const location = ATTRIBUTES[name];
    gl1.enableVertexAttribArray(location);
    gl1.vertexAttribPointer(location, 3, gl1.FLOAT, false, 0, 0);
  }
  const indices = gl1.createBuffer();
  gl1.bindBuffer(gl1.ELEMENT_ARRAY_BUFFER, indices);
  gl1.bufferData(gl1.ELEMENT_ARRAY_BUFFER, mesh.indices, gl1.STATIC_DRAW);
  const uniform = (name: string) => gl1.getUniformLocation(program, name);
  gl1.uniform4fv(uniform('u_rotation'), Float32Array.from(rotation));
  gl1.uniform3f(uniform('u_translation'), 0, 0, 0);
  gl1.uniform1f(uniform('u_scale'), 1.2);
  gl1.uniformMatrix4fv(uniform('u_viewProjection'), false, viewProjection);
  gl1.uniform3f(uniform('u_lightDirection'), 0, 0, 1);
  gl1.uniform1f(uniform('u_ambient'), 1);
  gl1.viewport(0, 0, size, size);
  gl1.enable(gl1.DEPTH_TEST);
  gl1.enable(gl1.CULL_FACE);
  gl1.clearColor(...CLEAR, 1);
  gl1.clear(gl1.COLOR_BUFFER_BIT | gl1.DEPTH_BUFFER_BIT);
  gl1.drawElements(gl1.TRIANGLES, mesh.indices.length, gl1.UNSIGNED_SHORT, 0);
  const a = new Uint8Array(size * size * 4);
  gl1.readPixels(0, 0, size, size, gl1.RGBA, gl1.UNSIGNED_BYTE, a);

  const gl2 = offscreen(size, size);
  const renderer = new MeshRenderer(gl2);
  gl2.clearColor(...CLEAR, 1);
  gl2.clear(gl2.COLOR_BUFFER_BIT | gl2.DEPTH_BUFFER_BIT);
  renderer.begin(viewProjection, { ambient: 1, direction: [0, 0, 1] });
  renderer.draw(createGpuMesh(gl2, mesh), rotation, [0, 0, 0], 1.2);
  const b = readPixels(gl2);
  let matching = 0,
    covered = 0;
  for (let p = 0; p < a.length; p += 4) {
    let difference = 0;
    for (let c = 0; c < 3; c++)
      difference = Math.max(difference, Math.abs((a[p + c] as number) - (b[p + c] as number)));
    if (difference <= 1) matching++;
    if (Math.abs((a[p] as number) - Math.round(CLEAR[0] * 255)) > 2) covered++;
  }
  return {
    webgl1: true,
    linked,
    log,
    matching: matching / (size * size),
    covered: covered / (size * size),
    error: gl1.getError(),
  };
}

/** 5. What a student sees for a shader with a syntax error. */
function brokenShader(): string {
  const gl = offscreen(1, 1);
  try {
    createProgram(gl, {
      name: 'broken.vert',
      vertex:
        '#version 300 es\nin vec3 a_position;\nvoid main() {\n  gl_Position = vec4(a_position, 1.0) +;\n}\n',
      fragment:
        '#version 300 es\nprecision mediump float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n',
    });
  } catch (error) {
    return error instanceof Error ? error.message : String(error);
  }
  return 'compiled without error';
}

/** The message a page shows where a demo would be, when there is no WebGL2. */
function noWebGL(language: 'pt' | 'en') {
  const canvas = document.createElement('canvas');
  document.body.append(canvas);
  const fake = Object.assign(canvas, { getContext: () => null });
  const context = createContext(fake);
  const box = context ? null : showNoWebGL(canvas, language);
  return {
    context: context !== null,
    text: box?.textContent ?? '',
    inPage: box?.isConnected ?? false,
  };
}

declare global {
  interface Window {
    glHarness: unknown;
  }
}

/** The shared plot widget, on this page: data in, a drawn chart and a text summary out. */
async function plot() {
  const { createPlot } = await import('../../../src/ui/widgets/plot');
  const chart = await createPlot({
    title: { pt: 'Velocidade angular', en: 'Angular speed' },
    x: { pt: 'tempo (s)', en: 'time (s)' },
    y: { pt: '|ω| (rad/s)', en: '|ω| (rad/s)' },
    series: [
      { label: { pt: 'slerp', en: 'slerp' }, color: '#1f5fbf' },
      { label: { pt: 'SQUAD', en: 'SQUAD' }, color: '#c0392b' },
    ],
    marks: [1, 2],
  });
  chart.element.id = 'plot';
  chart.element.style.width = '480px';
  document.body.prepend(chart.element);
  const x = Array.from({ length: 61 }, (_, i) => i / 20);
  chart.setData(x, [
    x.map((t) => (t < 1 ? 1 : t < 2 ? 2 : 0.5)),
    x.map((t) => 1 + 0.5 * Math.sin(t)),
  ]);
  await new Promise((resolve) => requestAnimationFrame(resolve));
  return {
    canvases: chart.element.querySelectorAll('canvas').length,
    summary: chart.element.querySelector('.visually-hidden')?.textContent ?? '',
    caption: chart.element.querySelector('figcaption')?.textContent ?? '',
  };
}

const harness = {
  plot,
  feedback,
  renderParity,
  markerPose,
  brokenShader,
  noWebGL,
  gallery,
  frameTimes,
  webgl1Twins,
  scene: undefined as ReturnType<typeof startScene> | undefined,
  /** Starts the frame-loop scene on the visible canvas; drive it through `glHarness.scene`. */
  startScene() {
    harness.scene = startScene();
    return true;
  },
};
export type GlHarness = typeof harness;
window.glHarness = harness;
document.body.dataset.ready = 'true';
