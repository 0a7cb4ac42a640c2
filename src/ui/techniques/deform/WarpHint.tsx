import { LATTICE_PART_TOOL } from '../../../preview/layers/lattice';
import { useProject, useSession } from '../../kit/editorContext';

/** What the deform family's tools need: the Warp tool a warp selected and a click on the mesh; Fit to a part a box dragged over the mesh. */
export function WarpHint() {
  const state = useSession();
  const project = useProject();
  if (state.tool === LATTICE_PART_TOOL) {
    return <p className="overlay gizmo-hint" data-testid="lattice-part-hint">Fit to a part: drag a box over the part of the mesh the lattice should hold; a box that holds no vertex changes nothing (Escape: not now)</p>;
  }
  if (state.tool !== 'warp') return null;
  const selected = state.selection?.family === 'deform' ? project.deformers[state.selection.recordId] : undefined;
  const text = selected?.kind === 'warp'
    ? 'Warp: click a vertex to pull it (Shift+click adds or drops one; B, then drag a box, picks all inside), then drag the gizmo; the colour shows how far the pull reaches'
    : 'Warp: select a warp in the stack (or add one) to pick and pull its vertices';
  return <p className="overlay gizmo-hint" data-testid="warp-hint">{text}</p>;
}
