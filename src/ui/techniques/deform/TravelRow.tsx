import { addTravelPath, setMeshTravel, type DeformerDoc, type EvaluatedMesh, type Id } from '../../../document/index';
import { useEditor, useProject } from '../../kit/editorContext';

type LatticeDoc = Extract<DeformerDoc, { kind: 'lattice' }>;

/** The rest box of a box lattice: the corners of P0 + s S + t T + u U over [0, 1]^3. */
function latticeBox(d: LatticeDoc) {
  const min = [Infinity, Infinity, Infinity] as [number, number, number], max = [-Infinity, -Infinity, -Infinity] as [number, number, number];
  for (let corner = 0; corner < 8; corner++) {
    for (let c = 0; c < 3; c++) {
      const x = d.origin[c]! + (corner & 1 ? d.axes[0][c]! : 0) + (corner & 2 ? d.axes[1][c]! : 0) + (corner & 4 ? d.axes[2][c]! : 0);
      min[c] = Math.min(min[c]!, x); max[c] = Math.max(max[c]!, x);
    }
  }
  return { min, max };
}

/**
 * The chapter's second animated FFD: the mesh carried along an object's path (with its
 * speed) through lattices that stay where they are. Pick the object, or make a straight
 * path through the selected (or first) lattice; its keys and speed are in the Path and
 * Speed tabs.
 */
export function TravelRow({ model, selectedId }: { model: EvaluatedMesh; selectedId: Id | null }) {
  const { store, session, reframe } = useEditor();
  const project = useProject();
  const mesh = model.mesh;
  const lattices = mesh.stack.map((id) => project.deformers[id]).filter((d): d is LatticeDoc => d?.kind === 'lattice');
  const through = lattices.find((d) => d.id === selectedId) ?? lattices[0];
  const objects = Object.values(project.objects);
  const current = mesh.travel?.objectId ?? '';
  return (
    <div className="inspector-row mesh-travel" data-testid="mesh-travel">
      <label title="The mesh rides an object's path, with its speed, through the lattices, which stay where they are: it deforms as it passes">
        Travel{' '}
        <select data-testid="mesh-travel-object" value={current}
          onChange={(e) => store.apply(e.target.value ? 'Travel along a path' : 'Stop travelling', (p) => setMeshTravel(p, mesh.id, e.target.value || null))}>
          <option value="">stays where it is</option>
          {objects.map((o) => <option key={o.id} value={o.id}>along {project.paths[o.pathId ?? '']?.name ?? 'no path'} ({o.name})</option>)}
        </select>
      </label>
      {through && (
        <button type="button" data-testid="mesh-travel-make" title={`A straight path of three keys from the mesh through ${through.name} and beyond, with the default ease; edit it in the Path and Speed tabs`}
          onClick={() => {
            const result = addTravelPath(store.project, mesh.id, model.bounds, latticeBox(through), through.axes[0]);
            if (!result.objectId) return;
            store.apply(`Make a path through ${through.name}`, () => result.project);
            session.setView({ 'shell.tab': 'path' });
            reframe();
          }}>Make a path through {through.name}</button>
      )}
      {model.travelling && <span className="muted">the mesh moves with the playhead; the lattices stay</span>}
    </div>
  );
}
