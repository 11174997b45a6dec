import { expect, test } from '@playwright/test';

/**
 * The gate for every pixel test that follows: the test browser must really have WebGL2 and draw with
 * it. A triangle covering the canvas is drawn in a known colour by a real shader program and read back.
 */
test('the test browser renders with WebGL2', async ({ page }) => {
  await page.goto('./');
  const result = await page.evaluate(() => {
    const canvas = document.createElement('canvas');
    canvas.width = 4;
    canvas.height = 4;
    const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true });
    if (!gl) return { ok: false as const, reason: 'canvas.getContext("webgl2") returned null' };

    const compile = (type: number, source: string): WebGLShader => {
      const shader = gl.createShader(type);
      if (!shader) throw new Error('createShader failed');
      gl.shaderSource(shader, source);
      gl.compileShader(shader);
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
        throw new Error(gl.getShaderInfoLog(shader) ?? 'compile failed');
      }
      return shader;
    };
    const program = gl.createProgram();
    gl.attachShader(
      program,
      compile(
        gl.VERTEX_SHADER,
        `#version 300 es
        in vec2 a_position;
        void main() { gl_Position = vec4(a_position, 0.0, 1.0); }`,
      ),
    );
    gl.attachShader(
      program,
      compile(
        gl.FRAGMENT_SHADER,
        `#version 300 es
        precision mediump float;
        out vec4 color;
        void main() { color = vec4(1.0, 0.5, 0.25, 1.0); }`,
      ),
    );
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      return { ok: false as const, reason: gl.getProgramInfoLog(program) ?? 'link failed' };
    }
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 3, -1, -1, 3]), gl.STATIC_DRAW);
    const location = gl.getAttribLocation(program, 'a_position');
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, 2, gl.FLOAT, false, 0, 0);
    gl.viewport(0, 0, 4, 4);
    gl.clearColor(0, 0, 1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.useProgram(program);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    const pixel = new Uint8Array(4);
    gl.readPixels(1, 2, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    return {
      ok: true as const,
      pixel: Array.from(pixel),
      error: gl.getError(),
      version: String(gl.getParameter(gl.VERSION)),
      renderer: String(gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER)),
    };
  });

  if (!result.ok) {
    throw new Error(
      `WebGL2 is not available in the test browser (${result.reason}). Chromium must be started ` +
        'with --enable-unsafe-swiftshader --use-angle=swiftshader (and --no-sandbox as root); ' +
        'see playwright.config.ts.',
    );
  }
  test.info().annotations.push({ type: 'renderer', description: result.renderer });
  expect(result.version).toContain('WebGL 2.0');
  expect(result.pixel).toEqual([255, 128, 64, 255]);
  expect(result.error).toBe(0);
});
