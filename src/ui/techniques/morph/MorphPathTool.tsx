import { MORPH_PATH_SETTING } from '../../../preview/layers/morph';
import { useViewSetting } from '../../kit/editorContext';

/** The preview's choice of path for the in-between: the GPU shaders or the CPU engine. */
export function MorphPathTool() {
  const [path, setPath] = useViewSetting<'gpu' | 'cpu'>(MORPH_PATH_SETTING, 'gpu');
  return (
    <button type="button" data-testid="morph-path" data-path={path} onClick={() => setPath(path === 'gpu' ? 'cpu' : 'gpu')}
      title="Draw the in-between with the GPU shaders (fast, while dragging) or the CPU engine (what the export writes)">
      {path === 'gpu' ? 'GPU' : 'CPU'}
    </button>
  );
}
