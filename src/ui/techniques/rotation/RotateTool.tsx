import { useEditor, useSession } from '../../kit/editorContext';

/** The Rotate button (R): a rotation gizmo on the plane that keys its orientation at the playhead. */
export function RotateTool() {
  const { session } = useEditor();
  const on = useSession().tool === 'rotate';
  return (
    <button type="button" data-testid="gizmo-toggle" className={on ? 'active' : ''} aria-pressed={on}
      onClick={() => session.setTool(on ? 'none' : 'rotate')}
      title="Turn the plane (the flying object, not the camera) with a rotation gizmo; each turn keys its orientation at the playhead (R)">Rotate</button>
  );
}
