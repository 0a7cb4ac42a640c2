import { useEditor, useSession } from '../../kit/editorContext';

/** The Move button (G): a translate gizmo on the selected path key in the preview. */
export function MoveTool() {
  const { session } = useEditor();
  const on = useSession().tool === 'move';
  return (
    <button type="button" data-testid="move-toggle" className={on ? 'active' : ''} aria-pressed={on}
      onClick={() => session.setTool(on ? 'none' : 'move')} title="Move the selected path key in 3D with a gizmo (G)">Move</button>
  );
}

/** What Move needs before it shows a gizmo: a selected key. */
export function MoveHint() {
  const state = useSession();
  if (state.tool !== 'move' || state.selection?.family === 'path') return null;
  return <p className="overlay gizmo-hint" data-testid="move-hint">Move: click a key in a Path view to pick it, then drag its arrows here</p>;
}
