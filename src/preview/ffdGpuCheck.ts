import type * as THREE from 'three';
import type { DeformedMesh } from '../document/index';
import { ffdGlsl, type GpuBinding } from './ffdGpu';

/**
 * The GPU deformation read back (transform feedback, WebGL 2): the same GLSL the preview's
 * material runs (ffdGlsl), over the geometry's rest positions, normals and ffdStu, written
 * into buffers instead of drawn. For the browser test that checks the GPU path against the
 * engine; the renderer's GL state is reset afterwards.
 */
export function readBackFfd(renderer: THREE.WebGLRenderer, geometry: THREE.BufferGeometry, binding: GpuBinding): { positions: Float32Array; normals: Float32Array } {
  const gl = renderer.getContext() as WebGL2RenderingContext;
  const [l, m, n] = binding.divisions;
  const vertex = `#version 300 es
precision highp float;
${ffdGlsl(l, m, n)}
in vec3 position; in vec3 normal; in vec3 ffdStu;
out vec3 outPosition; out vec3 outNormal;
void main() {
  vec3 move; vec3 turned = normal;
  ffdDeform(ffdStu, move, turned);
  outPosition = position + move; outNormal = turned;
  gl_Position = vec4(0.0);
}`;
  const fragment = '#version 300 es\nprecision highp float;\nout vec4 colour;\nvoid main() { colour = vec4(0.0); }';
  const shader = (type: number, source: string) => {
    const s = gl.createShader(type)!;
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(`FFD read-back shader: ${gl.getShaderInfoLog(s)}`);
    return s;
  };
  const program = gl.createProgram()!;
  const vs = shader(gl.VERTEX_SHADER, vertex), fs = shader(gl.FRAGMENT_SHADER, fragment);
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.transformFeedbackVaryings(program, ['outPosition', 'outNormal'], gl.SEPARATE_ATTRIBS);
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(`FFD read-back program: ${gl.getProgramInfoLog(program)}`);
  gl.useProgram(program);
  gl.uniform3fv(gl.getUniformLocation(program, 'ffdD'), binding.uniforms.ffdD.value);
  gl.uniformMatrix3fv(gl.getUniformLocation(program, 'ffdR'), false, binding.uniforms.ffdR.value.elements);

  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  const buffers: WebGLBuffer[] = [];
  for (const name of ['position', 'normal', 'ffdStu']) {
    const at = gl.getAttribLocation(program, name);
    const attribute = geometry.getAttribute(name) as THREE.BufferAttribute;
    const buffer = gl.createBuffer()!;
    buffers.push(buffer);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, attribute.array as Float32Array, gl.STATIC_DRAW);
    if (at < 0) continue;
    gl.enableVertexAttribArray(at);
    gl.vertexAttribPointer(at, 3, gl.FLOAT, false, 0, 0);
  }
  const count = geometry.getAttribute('position').count;
  const outputs = [0, 1].map(() => {
    const buffer = gl.createBuffer()!;
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buffer);
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, count * 12, gl.STREAM_READ);
    return buffer;
  });
  const feedback = gl.createTransformFeedback();
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, feedback);
  for (let i = 0; i < 2; i++) gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, i, outputs[i]!);
  gl.enable(gl.RASTERIZER_DISCARD);
  gl.beginTransformFeedback(gl.POINTS);
  gl.drawArrays(gl.POINTS, 0, count);
  gl.endTransformFeedback();
  gl.disable(gl.RASTERIZER_DISCARD);
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
  const read = (buffer: WebGLBuffer) => {
    const out = new Float32Array(3 * count);
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buffer);
    gl.getBufferSubData(gl.TRANSFORM_FEEDBACK_BUFFER, 0, out);
    return out;
  };
  const result = { positions: read(outputs[0]!), normals: read(outputs[1]!) };
  for (let i = 0; i < 2; i++) gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, i, null);
  gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, null);
  gl.bindVertexArray(null);
  gl.deleteVertexArray(vao);
  gl.deleteTransformFeedback(feedback);
  for (const buffer of [...buffers, ...outputs]) gl.deleteBuffer(buffer);
  gl.deleteProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  renderer.resetState();
  return result;
}

/** How the GPU's deformation compares with the engine's (the CPU path's), for the browser test. */
export interface FfdGpuComparison {
  readonly vertices: number;
  /** The largest |GPU - CPU| over every coordinate, and the largest move of a vertex from its rest place (CPU). */
  readonly maxPositionError: number;
  readonly maxMove: number;
  /** Angles in degrees between the GPU's normals (the Jacobian's) and the CPU's (from the deformed faces). */
  readonly meanNormalDeg: number;
  readonly p99NormalDeg: number;
}

export function compareWithCpu(gpu: { positions: Float32Array; normals: Float32Array }, cpu: DeformedMesh, rest: Float64Array): FfdGpuComparison {
  let maxPositionError = 0, maxMove = 0;
  const angles: number[] = [];
  for (let o = 0; o < rest.length; o += 3) {
    let dot = 0, a = 0, b = 0;
    for (let c = 0; c < 3; c++) {
      maxPositionError = Math.max(maxPositionError, Math.abs(gpu.positions[o + c]! - cpu.positions[o + c]!));
      maxMove = Math.max(maxMove, Math.abs(cpu.positions[o + c]! - rest[o + c]!));
      dot += gpu.normals[o + c]! * cpu.normals[o + c]!; a += gpu.normals[o + c]! ** 2; b += cpu.normals[o + c]! ** 2;
    }
    if (a > 0 && b > 0) angles.push((Math.acos(Math.max(-1, Math.min(1, dot / Math.sqrt(a * b)))) * 180) / Math.PI);
  }
  angles.sort((x, y) => x - y);
  const mean = angles.reduce((s, x) => s + x, 0) / Math.max(1, angles.length);
  return { vertices: rest.length / 3, maxPositionError, maxMove, meanNormalDeg: mean, p99NormalDeg: angles[Math.floor(0.99 * (angles.length - 1))] ?? 0 };
}
