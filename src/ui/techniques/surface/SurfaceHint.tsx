import { useSyncExternalStore } from 'react';
import { ACROSS_TOOL, DROP_TOOL, surfacePicks } from '../../../preview/surfacePicks';
import { useEditor, useSession } from '../../kit/editorContext';

/** The surface tool's next step, over the preview (or what went wrong with the last click). */
export function SurfaceHint() {
  const { session } = useEditor();
  const tool = useSession().tool;
  const picks = surfacePicks(session);
  const picked = useSyncExternalStore(picks.subscribe, picks.getSnapshot);
  if (tool !== ACROSS_TOOL && tool !== DROP_TOOL) return null;
  const text = picked.message
    ?? (tool === DROP_TOOL ? 'Drop a ball: click on the surface' : picked.from === null ? 'Path across: click a first vertex' : `Path across: vertex ${picked.from} picked, click a second`);
  return <p className={`overlay gizmo-hint${picked.message ? ' error' : ''}`} data-testid="surface-hint">{text}</p>;
}
