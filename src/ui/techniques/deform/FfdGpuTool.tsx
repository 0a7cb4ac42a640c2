import { useSyncExternalStore } from 'react';
import { ffdGpu, GPU_AUTO_VERTICES, type FfdGpuMode } from '../../../preview/ffdGpu';

const NEXT: Record<FfdGpuMode, FfdGpuMode> = { auto: 'gpu', gpu: 'cpu', cpu: 'auto' };

/**
 * The preview's FFD path, shown while the mesh's stack is one plain lattice (what the GPU path
 * takes): "FFD: GPU" or "FFD: CPU", and the setting (auto, or forced); a click goes auto, GPU,
 * CPU, auto again.
 */
export function FfdGpuTool() {
  const { mode, active } = useSyncExternalStore(ffdGpu.subscribe, ffdGpu.getState);
  if (!active) return null;
  const path = active.gpu ? 'GPU' : 'CPU';
  const title = `The lattice deforms ${active.vertices.toLocaleString('en-US')} vertices on the ${path === 'GPU' ? 'GPU (in the vertex shader)' : 'CPU (the engine)'}. `
    + `Auto: the GPU from ${GPU_AUTO_VERTICES.toLocaleString('en-US')} vertices. Click: ${NEXT[mode] === 'auto' ? 'auto' : `always the ${NEXT[mode].toUpperCase()}`}.`;
  return (
    <button type="button" data-testid="ffd-gpu" data-path={path.toLowerCase()} data-mode={mode} title={title}
      className={mode === 'auto' ? '' : 'active'} aria-pressed={mode !== 'auto'} onClick={() => ffdGpu.setMode(NEXT[mode])}>
      FFD: {path}{mode === 'auto' ? ' (auto)' : ''}
    </button>
  );
}
