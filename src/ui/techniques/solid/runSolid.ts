import { primeSolidCorrespondence, withCorrespondence, type Id, type SolidEdit } from '../../../document/index';
import type { SolidReply, SolidRequest } from './solid.worker';

/** A correspondence being made: when it started (for the elapsed time), and a way to stop it. */
export interface SolidJob {
  readonly startedAt: number;
  cancel(): void;
}

/** The worker, made at the first job (null where workers are not to be had: the job then runs here). */
let worker: Worker | null | undefined;
const workerOf = (): Worker | null => {
  if (worker !== undefined) return worker;
  try {
    worker = new Worker(new URL('./solid.worker.ts', import.meta.url), { type: 'module' });
  } catch {
    worker = null;
  }
  return worker;
};

/**
 * Makes the correspondence of solid `id` in `result`'s project in a Web Worker (the sphere
 * merge of the samples takes a tenth of a second to one, sheets one to five: the editor keeps
 * drawing meanwhile), telling `progress` how far it is, then calls `done` with the project,
 * or the method's refusal (made here, where workers are not to be had, it says no progress). Cancel
 * ends the worker (a new one takes the next job) and `done` is never called.
 */
export function runCorrespondence(result: SolidEdit, id: Id, done: (result: SolidEdit) => void,
  progress?: (stage: string, fraction: number) => void): SolidJob {
  const solid = 'project' in result ? result.project.solids[id] : undefined;
  const startedAt = performance.now();
  const w = solid ? workerOf() : null;
  if (!solid || !w) {
    // no worker: here, after two frames (the working bar on screen first)
    let cancelled = false;
    requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(() => { if (!cancelled) done(withCorrespondence(result, id)); }, 0)));
    return { startedAt, cancel: () => { cancelled = true; } };
  }
  let live = true;
  const stop = () => {
    live = false;
    w.removeEventListener('message', onMessage);
    w.removeEventListener('error', onError);
  };
  const onMessage = (event: MessageEvent<SolidReply>) => {
    if (!live) return;
    const reply = event.data;
    if (reply.kind === 'progress') { progress?.(reply.stage, reply.fraction); return; }
    stop();
    primeSolidCorrespondence(solid.shapes, solid.method, solid.latitudes, solid.longitudes, solid.slices, solid.rays, reply.result);
    done(withCorrespondence(result, id));
  };
  // a worker that cannot run (its script not found where the page serves it, a policy that
  // refuses it): this job and the next ones are made here instead
  const onError = (event: Event) => {
    if (!live) return;
    event.preventDefault();
    stop();
    w.terminate();
    worker = null;
    setTimeout(() => done(withCorrespondence(result, id)), 0);
  };
  w.addEventListener('message', onMessage);
  w.addEventListener('error', onError);
  const request: SolidRequest = { shapes: solid.shapes, method: solid.method, latitudes: solid.latitudes, longitudes: solid.longitudes, slices: solid.slices, rays: solid.rays };
  w.postMessage(request);
  return {
    startedAt,
    cancel() {
      if (!live) return;
      stop();
      w.terminate();
      if (worker === w) worker = undefined;
    },
  };
}
