import { SHOT_VIEW } from '../../../preview/layers/object';
import { useViewSetting } from '../../kit/editorContext';

/** The Camera button (C): the view through the camera beside the overview. */
export function ShotTool() {
  const [shot, setShot] = useViewSetting(SHOT_VIEW, false);
  return (
    <button type="button" data-testid="shot-toggle" className={shot ? 'active' : ''} aria-pressed={shot} onClick={() => setShot(!shot)}
      title="Show the view through the camera flying the path (C)">Camera</button>
  );
}
