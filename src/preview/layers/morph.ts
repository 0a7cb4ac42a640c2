import * as THREE from 'three';
import { InvalidInputError, morphImages, type Image2D } from '../../engine/index';
import { firstMorph, morphFrameAt, type EvaluatedProject, type MorphDoc, type MorphFrame, type Project, type SessionState } from '../../document/index';
import type { LayerContext, PreviewLayer } from '../layer';
import { MorphGpu, readMorphPixels, type Picture8 } from '../morphGl';
import { softwareWebGl, webGlRendererName } from '../scene';
import { loadPicture, pictureUrl, toImage2D, toPicture8 } from '../morphPictures';

/**
 * The view setting that picks the in-between's path: 'auto' (default: the GPU shaders, unless
 * WebGL runs on a software renderer, SwiftShader or llvmpipe, where the CPU engine is several
 * times faster at this size), 'gpu' or 'cpu'.
 */
export const MORPH_PATH_SETTING = 'morph.path';
export type MorphPathMode = 'auto' | 'gpu' | 'cpu';

/** The path the layer draws with now, for the preview's button (a small store outside React). */
export const morphPathShown = (() => {
  let path: 'gpu' | 'cpu' = 'gpu', renderer = '';
  const listeners = new Set<() => void>();
  return {
    get: () => path,
    renderer: () => renderer,
    set(next: 'gpu' | 'cpu', name: string) {
      if (next === path && name === renderer) return;
      path = next; renderer = name;
      for (const l of listeners) l();
    },
    subscribe(l: () => void) { listeners.add(l); return () => { listeners.delete(l); }; },
  };
})();

/** The WebGL renderer's name (WEBGL_debug_renderer_info), and whether it is a software one. */
function rendererOf(renderer: THREE.WebGLRenderer): { name: string; software: boolean } {
  return { name: webGlRendererName(renderer.getContext()), software: softwareWebGl() };
}
/** The world size of the picture's longer side in the preview. */
const SIDE = 4;

/** How the GPU's in-between differs from the engine's, per channel in 8-bit levels. */
export interface MorphComparison {
  readonly mode: MorphDoc['mode'];
  readonly width: number;
  readonly height: number;
  readonly t: number;
  readonly maxDiff: number;
  readonly meanDiff: number;
  /** The share of pixels with some channel more than one level apart. */
  readonly overOne: number;
  /** The same share among pixels away from edges (all neighbours within 8 levels of each other in the engine's result). */
  readonly overOneSmooth: number;
}

type Hooks = {
  inbetweenMorphCheck?: () => MorphComparison | null;
  /** ms a frame of the GPU morph at side x side (the pictures and the setup scaled up), `frames` frames each finished before the next. */
  inbetweenMorphGpuTiming?: (side: number, frames: number) => { side: number; frames: number; msPerFrame: number; mode: string } | null;
  /** What the layer would draw now (its pictures loaded), without drawing it: for a test to wait on cheaply. */
  inbetweenMorphShown?: () => { mode: string; t: number; dissolve: number } | null;
  /** The in-between now, RGBA bytes as base64 (a million numbers would be slow to hand over one by one). */
  inbetweenMorphPixels?: (path?: 'gpu' | 'cpu') => { width: number; height: number; base64: string } | null;
};

/** Pictures A and B of a morph, decoded at its working size, 8-bit and as engine images. */
interface Loaded { key: string; a: Picture8; b: Picture8; a2d: Image2D; b2d: Image2D }

const keyOf = (m: MorphDoc) => `${m.width}x${m.height} ${pictureUrl(m.imageA).slice(-64)} ${pictureUrl(m.imageA).length} ${pictureUrl(m.imageB).slice(-64)} ${pictureUrl(m.imageB).length}`;

/** The engine's in-between of a frame, as 8-bit RGBA. */
export function morphOnCpu(a: Image2D, b: Image2D, frame: MorphFrame): Picture8 {
  const out = { width: a.width, height: a.height, data: new Float32Array(a.data.length) };
  return toPicture8(morphImages(a, b, frame.setup, frame.t, out, { dissolve: frame.dissolve }));
}

/** A setup's grid points or line ends scaled by (sx, sy) (the same morph on a larger picture). */
export function scaleSetup(setup: MorphFrame['setup'], sx: number, sy: number): MorphFrame['setup'] {
  const scaled = (g: Float64Array) => g.map((v, k) => v * (k % 2 === 0 ? sx : sy));
  if (setup.kind === 'mesh') return { ...setup, gridA: scaled(setup.gridA), gridB: scaled(setup.gridB) };
  const line = (l: { p: readonly [number, number]; q: readonly [number, number] }) => ({ p: [l.p[0] * sx, l.p[1] * sy] as const, q: [l.q[0] * sx, l.q[1] * sy] as const });
  return { ...setup, linesA: setup.linesA.map(line), linesB: setup.linesB.map(line) };
}

/** Per channel differences of two RGBA byte pictures (see MorphComparison). */
export function comparePictures(gpu: ArrayLike<number>, cpu: ArrayLike<number>, width: number, height: number): Omit<MorphComparison, 'mode' | 't'> {
  let max = 0, sum = 0, over = 0, smooth = 0, overSmooth = 0;
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const k = 4 * (j * width + i);
      let worst = 0;
      for (let c = 0; c < 4; c++) { const d = Math.abs(gpu[k + c]! - cpu[k + c]!); worst = Math.max(worst, d); sum += d; }
      max = Math.max(max, worst);
      if (worst > 1) over++;
      // away from edges: the engine's 3 x 3 neighbourhood within 8 levels in every channel
      let flat = i > 0 && j > 0 && i < width - 1 && j < height - 1;
      for (let dj = -1; flat && dj <= 1; dj++) for (let di = -1; flat && di <= 1; di++) for (let c = 0; c < 3; c++) if (Math.abs(cpu[k + 4 * (dj * width + di) + c]! - cpu[k + c]!) > 8) flat = false;
      if (flat) { smooth++; if (worst > 1) overSmooth++; }
    }
  }
  return { width, height, maxDiff: max, meanDiff: sum / (4 * width * height), overOne: over / (width * height), overOneSmooth: smooth ? overSmooth / smooth : 0 };
}

/**
 * The in-between at the playhead as a picture standing on the floor of the preview (x-y
 * plane, 4 units across): drawn by the GPU shaders (morphGl.ts) while dragging and playing,
 * or by the CPU engine (MORPH_PATH_SETTING). The pictures are decoded when the morph
 * names new ones; until then the last in-between stays.
 */
export function morphLayer({ scene }: LayerContext): PreviewLayer {
  const gpu = new MorphGpu(scene.renderer), cpuView = new MorphGpu(scene.renderer);
  const holder = new THREE.Group();
  scene.scene.add(holder);
  let project: Project | null = null, morph: MorphDoc | null = null, path: 'gpu' | 'cpu' = 'gpu', timeSec = 0;
  let loaded: Loaded | null = null, loading = '';
  const hooks = globalThis as Hooks;
  const gl = rendererOf(scene.renderer);

  const place = (m: MorphDoc) => {
    const s = SIDE / Math.max(m.width, m.height);
    holder.scale.set(s, s, s);
    holder.position.set(-(m.width * s) / 2, (m.height * s) + 0.05, 0);
  };
  const frameNow = (): MorphFrame | null => (project && morph ? morphFrameAt(project, morph, timeSec) : null);

  const draw = () => {
    const frame = frameNow();
    holder.visible = !!frame && !!loaded && loaded.key === keyOf(frame.morph);
    if (!frame || !holder.visible || !loaded) return;
    holder.clear();
    try {
      if (path === 'gpu') {
        gpu.setSetup(frame.setup, frame.t, frame.dissolve);
        holder.add(gpu.object);
      } else {
        const picture = morphOnCpu(loaded.a2d, loaded.b2d, frame);
        cpuView.setImages(picture, picture);
        cpuView.setSetup({ kind: 'features', linesA: [], linesB: [], a: 1, b: 1, p: 0 }, 0, 0);
        holder.add(cpuView.object);
      }
    } catch (error) {
      // a grid the engine refuses at this time (a keyed point that crossed its neighbour): nothing to show then
      if (!(error instanceof InvalidInputError)) throw error;
      holder.visible = false;
    }
  };

  const load = (m: MorphDoc) => {
    const key = keyOf(m);
    if (loaded?.key === key || loading === key) return;
    loading = key;
    void Promise.all([loadPicture(m.imageA, m.width, m.height), loadPicture(m.imageB, m.width, m.height)]).then(([a, b]) => {
      if (loading !== key) return;
      loaded = { key, a, b, a2d: toImage2D(a), b2d: toImage2D(b) };
      gpu.setImages(a, b);
      loading = '';
      draw();
      scene.render();
    }, () => { if (loading === key) loading = ''; });
  };

  hooks.inbetweenMorphShown = () => {
    const frame = frameNow();
    return frame && loaded && loaded.key === keyOf(frame.morph) ? { mode: frame.morph.mode, t: frame.t, dissolve: frame.dissolve } : null;
  };
  hooks.inbetweenMorphPixels = (which = path) => {
    const frame = frameNow();
    if (!frame || !loaded || loaded.key !== keyOf(frame.morph)) return null;
    const picture = which === 'cpu' ? morphOnCpu(loaded.a2d, loaded.b2d, frame) : (gpu.setSetup(frame.setup, frame.t, frame.dissolve), { width: gpu.width, height: gpu.height, data: readMorphPixels(scene.renderer, gpu) });
    let text = '';
    for (let k = 0; k < picture.data.length; k += 0x8000) text += String.fromCharCode(...picture.data.subarray(k, k + 0x8000));
    return { width: picture.width, height: picture.height, base64: btoa(text) };
  };
  hooks.inbetweenMorphGpuTiming = (side, count) => {
    const frame = frameNow();
    if (!frame || !loaded || loaded.key !== keyOf(frame.morph)) return null;
    const big = new MorphGpu(scene.renderer), scaleUp = (p: Picture8) => {
      const c = document.createElement('canvas'), d = document.createElement('canvas');
      c.width = p.width; c.height = p.height; d.width = d.height = side;
      c.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(p.data), p.width, p.height), 0, 0);
      const g = d.getContext('2d')!;
      g.drawImage(c, 0, 0, side, side);
      return { width: side, height: side, data: g.getImageData(0, 0, side, side).data };
    };
    big.setImages(scaleUp(loaded.a), scaleUp(loaded.b));
    big.setSetup(scaleSetup(frame.setup, side / frame.morph.width, side / frame.morph.height), frame.t, frame.dissolve);
    const target = new THREE.WebGLRenderTarget(side, side, { depthBuffer: false });
    const camera = new THREE.OrthographicCamera(0, side, 0, -side, -1, 1), one = new THREE.Scene();
    one.add(big.object);
    const renderer = scene.renderer, before = renderer.getRenderTarget(), pixel = new Uint8Array(4);
    renderer.setRenderTarget(target);
    renderer.render(one, camera);
    renderer.readRenderTargetPixels(target, 0, 0, 1, 1, pixel);          // compiled and warm
    const start = performance.now();
    for (let f = 0; f < count; f++) {
      big.setSetup(scaleSetup(frame.setup, side / frame.morph.width, side / frame.morph.height), frame.t, frame.dissolve);
      renderer.render(one, camera);
      renderer.readRenderTargetPixels(target, 0, 0, 1, 1, pixel);        // waits for the frame to be drawn
    }
    const ms = (performance.now() - start) / count;
    renderer.setRenderTarget(before);
    target.dispose();
    big.dispose();
    return { side, frames: count, msPerFrame: ms, mode: frame.morph.mode };
  };
  hooks.inbetweenMorphCheck = () => {
    const frame = frameNow();
    if (!frame || !loaded || loaded.key !== keyOf(frame.morph)) return null;
    gpu.setSetup(frame.setup, frame.t, frame.dissolve);
    const onGpu = readMorphPixels(scene.renderer, gpu), onCpu = morphOnCpu(loaded.a2d, loaded.b2d, frame);
    return { mode: frame.morph.mode, t: frame.t, ...comparePictures(onGpu, onCpu.data, gpu.width, gpu.height) };
  };

  return {
    update(evaluated: EvaluatedProject, state: SessionState) {
      project = evaluated.project;
      morph = firstMorph(project) ?? null;
      const mode = state.view[MORPH_PATH_SETTING];
      path = mode === 'cpu' || mode === 'gpu' ? mode : gl.software ? 'cpu' : 'gpu';
      morphPathShown.set(path, gl.name);
      timeSec = state.playback.timeSec;
      if (morph) { place(morph); load(morph); }
      draw();
    },
    setTime(t: number) {
      timeSec = t;
      draw();
    },
    expandBounds(box) {
      if (!morph) return;
      const s = SIDE / Math.max(morph.width, morph.height);
      box.expandByPoint(new THREE.Vector3(-(morph.width * s) / 2, 0, 0)).expandByPoint(new THREE.Vector3((morph.width * s) / 2, morph.height * s + 0.05, 0));
    },
    dispose() {
      scene.scene.remove(holder);
      gpu.dispose();
      cpuView.dispose();
      delete hooks.inbetweenMorphCheck;
      delete hooks.inbetweenMorphShown;
      delete hooks.inbetweenMorphPixels;
      delete hooks.inbetweenMorphGpuTiming;
    },
  };
}
