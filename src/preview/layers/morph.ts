import * as THREE from 'three';
import { morphImages, type Image2D } from '../../engine/index';
import { firstMorph, morphFrameAt, type EvaluatedProject, type MorphDoc, type MorphFrame, type Project, type SessionState } from '../../document/index';
import type { LayerContext, PreviewLayer } from '../layer';
import { MorphGpu, readMorphPixels, type Picture8 } from '../morphGl';
import { loadPicture, pictureUrl, toImage2D, toPicture8 } from '../morphPictures';

/** The view setting that picks the in-between's path: the GPU shaders (default) or the CPU engine. */
export const MORPH_PATH_SETTING = 'morph.path';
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
 * or by the CPU engine when the view setting says so. The pictures are decoded when the morph
 * names new ones; until then the last in-between stays.
 */
export function morphLayer({ scene }: LayerContext): PreviewLayer {
  const gpu = new MorphGpu(), cpuView = new MorphGpu();
  const holder = new THREE.Group();
  scene.scene.add(holder);
  let project: Project | null = null, morph: MorphDoc | null = null, path: 'gpu' | 'cpu' = 'gpu', timeSec = 0;
  let loaded: Loaded | null = null, loading = '';
  const hooks = globalThis as Hooks;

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
    if (path === 'gpu') {
      gpu.setSetup(frame.setup, frame.t, frame.dissolve);
      holder.add(gpu.object);
    } else {
      const picture = morphOnCpu(loaded.a2d, loaded.b2d, frame);
      cpuView.setImages(picture, picture);
      cpuView.setSetup({ kind: 'features', linesA: [], linesB: [], a: 1, b: 1, p: 0 }, 0, 0);
      holder.add(cpuView.object);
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

  hooks.inbetweenMorphPixels = (which = path) => {
    const frame = frameNow();
    if (!frame || !loaded || loaded.key !== keyOf(frame.morph)) return null;
    const picture = which === 'cpu' ? morphOnCpu(loaded.a2d, loaded.b2d, frame) : (gpu.setSetup(frame.setup, frame.t, frame.dissolve), { width: gpu.width, height: gpu.height, data: readMorphPixels(scene.renderer, gpu) });
    let text = '';
    for (let k = 0; k < picture.data.length; k += 0x8000) text += String.fromCharCode(...picture.data.subarray(k, k + 0x8000));
    return { width: picture.width, height: picture.height, base64: btoa(text) };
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
      path = state.view[MORPH_PATH_SETTING] === 'cpu' ? 'cpu' : 'gpu';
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
      delete hooks.inbetweenMorphPixels;
    },
  };
}
