/// <reference lib="webworker" />
import { solidCorrespondence, solidToTransfer, type SolidMethod, type SolidShapeDoc } from '../../../document/index';

/** A job: the shapes and the method's numbers; the answer is solidToTransfer's. */
export interface SolidRequest { shapes: SolidShapeDoc[]; method: SolidMethod; latitudes: number; longitudes: number; slices: number; rays: number }

self.onmessage = (event: MessageEvent<SolidRequest>) => {
  const { shapes, method, latitudes, longitudes, slices, rays } = event.data;
  // copied, not transferred: a blend's keys are the loaded meshes' own arrays, which the worker keeps (a megabyte at most)
  (self as unknown as DedicatedWorkerGlobalScope).postMessage(solidToTransfer(solidCorrespondence(shapes, method, latitudes, longitudes, slices, rays)));
};
