import { useProject, useSession } from '../../kit/editorContext';

/** What the Warp tool needs before it pulls: a warp selected in the stack, then a click on the mesh. */
export function WarpHint() {
  const state = useSession();
  const project = useProject();
  if (state.tool !== 'warp') return null;
  const selected = state.selection?.family === 'deform' ? project.deformers[state.selection.recordId] : undefined;
  const text = selected?.kind === 'warp'
    ? 'Warp: click a vertex to pull it (Shift+click adds or drops one; B, then drag a box, picks all inside), then drag the gizmo; the colour shows how far the pull reaches'
    : 'Warp: select a warp in the stack (or add one) to pick and pull its vertices';
  return <p className="overlay gizmo-hint" data-testid="warp-hint">{text}</p>;
}
