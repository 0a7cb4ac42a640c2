import { zipSync } from 'fflate';
import { ArrayBufferTarget, Muxer } from 'webm-muxer';
import { InvalidInputError } from '../engine/index';
import { morphFrameAt, type MorphDoc, type Project } from '../document/index';
import { morphOnCpu } from './layers/morph';
import { loadPicture, toImage2D } from './morphPictures';
import type { Picture8 } from './morphGl';

/**
 * The morph's sequence out of the editor: every frame of the project (0 .. duration at its
 * fps) computed by the CPU engine (the exact in-between, not the preview's), then either PNG
 * files in a zip (fflate; stored, since PNGs are compressed already) or a WebM video (VP8 by
 * the browser's WebCodecs encoder, muxed by webm-muxer, which writes the duration into the
 * file). `onProgress(done, total)` hears each frame; a signal that aborts stops between frames
 * and rejects with an AbortError.
 */
export interface ExportOptions {
  onProgress?: (done: number, total: number) => void;
  signal?: AbortSignal;
}

/** The frame count of the project's sequence: every frame from 0 to the duration, both included. */
export const frameCount = (project: Project): number => Math.floor(project.durationSec * project.fps + 1e-9) + 1;

/** Lets the page draw (the progress bar) and stops when asked. */
async function breathe(signal?: AbortSignal): Promise<void> {
  await new Promise((resolve) => setTimeout(resolve, 0));
  if (signal?.aborted) throw new DOMException('The export was cancelled', 'AbortError');
}

/** Each frame's in-between in turn (f = 0 .. count - 1), as 8-bit RGBA. */
async function* frames(project: Project, morph: MorphDoc, options: ExportOptions): AsyncGenerator<[number, Picture8]> {
  const [a, b] = await Promise.all([loadPicture(morph.imageA, morph.width, morph.height), loadPicture(morph.imageB, morph.width, morph.height)]);
  const A = toImage2D(a), B = toImage2D(b), total = frameCount(project);
  for (let f = 0; f < total; f++) {
    await breathe(options.signal);
    let picture: Picture8;
    try {
      picture = morphOnCpu(A, B, morphFrameAt(project, morph, f / project.fps));
    } catch (error) {
      // a grid keyed at several frames that crosses itself between keys: say which frame
      if (!(error instanceof InvalidInputError)) throw error;
      throw new Error(`at frame ${f} the keyed grids cross themselves (${error.message}); drag their points at a keyed frame or take a key away`);
    }
    yield [f, picture];
    options.onProgress?.(f + 1, total);
  }
}

function canvasOf(picture: Picture8): OffscreenCanvas {
  const canvas = new OffscreenCanvas(picture.width, picture.height);
  canvas.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(picture.data), picture.width, picture.height), 0, 0);
  return canvas;
}

/** The sequence as frame-0001.png ... in a zip. */
export async function exportPngZip(project: Project, morph: MorphDoc, options: ExportOptions = {}): Promise<Uint8Array> {
  const files: Record<string, [Uint8Array, { level: 0 }]> = {};
  const digits = String(frameCount(project)).length;
  for await (const [f, picture] of frames(project, morph, options)) {
    const blob = await canvasOf(picture).convertToBlob({ type: 'image/png' });
    files[`frame-${String(f + 1).padStart(Math.max(4, digits), '0')}.png`] = [new Uint8Array(await blob.arrayBuffer()), { level: 0 }];
  }
  return zipSync(files);
}

/** Whether this browser can encode the WebM (WebCodecs' VideoEncoder with VP8). */
export async function canExportWebm(width: number, height: number): Promise<boolean> {
  if (typeof VideoEncoder === 'undefined') return false;
  const support = await VideoEncoder.isConfigSupported({ codec: 'vp8', width, height, bitrate: 4e6, framerate: 24 }).catch(() => null);
  return support?.supported === true;
}

/** The sequence as a VP8 WebM at the project's fps (a key frame each second). */
export async function exportWebm(project: Project, morph: MorphDoc, options: ExportOptions = {}): Promise<Uint8Array> {
  const { width, height } = morph, fps = project.fps;
  // VP8 wants even sides: the last column or row is left out of an odd one
  const w = width - (width % 2), h = height - (height % 2);
  const muxer = new Muxer({ target: new ArrayBufferTarget(), video: { codec: 'V_VP8', width: w, height: h, frameRate: fps } });
  let failure: Error | null = null;
  const encoder = new VideoEncoder({ output: (chunk, meta) => muxer.addVideoChunk(chunk, meta), error: (e) => { failure = e as Error; } });
  encoder.configure({ codec: 'vp8', width: w, height: h, bitrate: 6e6, framerate: fps });
  try {
    for await (const [f, picture] of frames(project, morph, options)) {
      const frame = new VideoFrame(canvasOf(picture), { timestamp: Math.round((f * 1e6) / fps), duration: Math.round(1e6 / fps), visibleRect: { x: 0, y: 0, width: w, height: h } });
      encoder.encode(frame, { keyFrame: f % Math.max(1, Math.round(fps)) === 0 });
      frame.close();
      if (failure) throw failure;
      // keep the encoder's queue short
      while (encoder.encodeQueueSize > 4) await new Promise((resolve) => setTimeout(resolve, 5));
    }
    await encoder.flush();
  } finally {
    if (encoder.state !== 'closed') encoder.close();
  }
  if (failure) throw failure;
  muxer.finalize();
  return new Uint8Array(muxer.target.buffer);
}
