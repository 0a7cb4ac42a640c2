import { useSyncExternalStore } from 'react';
import { MORPH_PATH_SETTING, morphPathShown, type MorphPathMode } from '../../../preview/layers/morph';
import { useViewSetting } from '../../kit/editorContext';

const NEXT: Record<MorphPathMode, MorphPathMode> = { auto: 'gpu', gpu: 'cpu', cpu: 'auto' };

/**
 * The preview's path for the in-between: auto (the GPU shaders, or the CPU engine where WebGL
 * is a software renderer), then always the GPU, always the CPU; a click goes round.
 */
export function MorphPathTool() {
  const [mode, setMode] = useViewSetting<MorphPathMode>(MORPH_PATH_SETTING, 'auto');
  const path = useSyncExternalStore(morphPathShown.subscribe, morphPathShown.get);
  const title = `The in-between is drawn by the ${path === 'gpu' ? 'GPU (WebGL 2 shaders)' : 'CPU (the engine, what the export writes)'}`
    + ` on ${morphPathShown.renderer() || 'this browser\'s WebGL'}. Auto: the GPU unless WebGL is a software renderer. Click: ${NEXT[mode] === 'auto' ? 'auto' : `always the ${NEXT[mode].toUpperCase()}`}.`;
  return (
    <button type="button" data-testid="morph-path" data-path={path} data-mode={mode} title={title}
      className={mode === 'auto' ? '' : 'active'} aria-pressed={mode !== 'auto'} onClick={() => setMode(NEXT[mode])}>
      Morph: {path.toUpperCase()}{mode === 'auto' ? ' (auto)' : ''}
    </button>
  );
}
