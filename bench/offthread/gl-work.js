/**
 * The GL work of a demo's start, the same on either thread: a WebGL2 context, a program linked
 * (and its status asked, as the site's createProgram does), a 4032-triangle sphere uploaded, one
 * frame drawn. Returns how long each part took, in ms.
 */
export function glWork(canvas, width, height) {
  const t0 = performance.now();
  canvas.width = width;
  canvas.height = height;
  const gl = canvas.getContext('webgl2', { antialias: false, alpha: false });
  const t1 = performance.now();
  const vertex = `#version 300 es
in vec3 p; in vec3 n; uniform mat4 m; out vec3 vn;
void main() { vn = n; gl_Position = m * vec4(p, 1.0); }`;
  const fragment = `#version 300 es
precision mediump float; in vec3 vn; out vec4 c;
void main() { c = vec4(0.5 + 0.5 * normalize(vn), 1.0); }`;
  const shader = (type, source) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    return s;
  };
  const program = gl.createProgram();
  gl.attachShader(program, shader(gl.VERTEX_SHADER, vertex));
  gl.attachShader(program, shader(gl.FRAGMENT_SHADER, fragment));
  gl.bindAttribLocation(program, 0, 'p');
  gl.bindAttribLocation(program, 1, 'n');
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS))
    throw new Error(gl.getProgramInfoLog(program) ?? 'link failed');
  const t2 = performance.now();
  // A UV sphere, 64 × 32 quads as triangle pairs, position and normal interleaved.
  const around = 64;
  const rings = 32;
  const data = [];
  const point = (i, j) => {
    const a = (2 * Math.PI * i) / around;
    const b = Math.PI * (j / rings - 0.5);
    return [Math.cos(b) * Math.cos(a), Math.cos(b) * Math.sin(a), Math.sin(b)];
  };
  for (let i = 0; i < around; i++)
    for (let j = 0; j < rings; j++) {
      const quad = [point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)];
      for (const k of [0, 1, 2, 0, 2, 3]) data.push(...quad[k], ...quad[k]);
    }
  gl.bindVertexArray(gl.createVertexArray());
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(data), gl.STATIC_DRAW);
  gl.enableVertexAttribArray(0);
  gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 24, 0);
  gl.enableVertexAttribArray(1);
  gl.vertexAttribPointer(1, 3, gl.FLOAT, false, 24, 12);
  gl.useProgram(program);
  const scale = new Float32Array([0.6, 0, 0, 0, 0, 0.8, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1]);
  gl.uniformMatrix4fv(gl.getUniformLocation(program, 'm'), false, scale);
  gl.enable(gl.DEPTH_TEST);
  gl.viewport(0, 0, width, height);
  gl.clearColor(0.97, 0.96, 0.95, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.drawArrays(gl.TRIANGLES, 0, data.length / 6);
  const t3 = performance.now();
  return { contextMs: t1 - t0, linkMs: t2 - t1, drawMs: t3 - t2 };
}

/** The demo's canvas, put where the slide's demo goes, and its size in CSS pixels. */
export function demoCanvas() {
  const canvas = document.createElement('canvas');
  canvas.style.cssText = 'display:block;width:100%;aspect-ratio:4/3';
  document.querySelector('.demo-stage')?.append(canvas);
  const box = canvas.getBoundingClientRect();
  return { canvas, width: Math.round(box.width), height: Math.round(box.height) };
}

/** After the page's first paint, as the site's demos start (their module runs after parsing). */
export function afterFirstPaint() {
  return new Promise((done) => requestAnimationFrame(() => setTimeout(done, 0)));
}

/** Records the start's timings where a bench reads them (body[data-offthread]). */
export function report(times) {
  document.body.dataset.offthread = JSON.stringify({ ...times, at: performance.now() });
}
