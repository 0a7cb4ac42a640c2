/// <reference lib="webworker" />
import { solidCorrespondence, solidToTransfer, type SolidMethod, type SolidShapeDoc, type SolidTransfer } from '../../../document/index';

/** A job: the shapes and the method's numbers. */
export interface SolidRequest { shapes: SolidShapeDoc[]; method: SolidMethod; latitudes: number; longitudes: number; slices: number; rays: number }
/** What the worker says: how far it is (a few times a second at most), then the answer (solidToTransfer's). */
export type SolidReply = { kind: 'progress'; stage: string; fraction: number } | { kind: 'done'; result: SolidTransfer };

/** Progress posted at most this often (milliseconds): the engine calls it far more often. */
const EVERY_MS = 100;

self.onmessage = (event: MessageEvent<SolidRequest>) => {
  const { shapes, method, latitudes, longitudes, slices, rays } = event.data;
  const scope = self as unknown as DedicatedWorkerGlobalScope;
  let last = -Infinity;
  const progress = (stage: string, fraction: number) => {
    const now = performance.now();
    if (now - last < EVERY_MS) return;
    last = now;
    scope.postMessage({ kind: 'progress', stage, fraction } satisfies SolidReply);
  };
  // copied, not transferred: a blend's keys are the loaded meshes' own arrays, which the worker keeps (a megabyte at most)
  const result = solidToTransfer(solidCorrespondence(shapes, method, latitudes, longitudes, slices, rays, progress));
  scope.postMessage({ kind: 'done', result } satisfies SolidReply);
};
