import { SOLID_METHOD_LABELS, type SolidCorrespondence, type SolidMethod, type SolidShapeDoc } from '../../../document/index';

export interface MethodCount {
  readonly vertices: number; readonly triangles: number; readonly ms: number;
  /** Vertices none of the originals has; vertices each of the two shapes gains (merges only). */
  readonly created: number; readonly addedTo: readonly number[] | null;
}

/** What each method made of one list of shapes, kept while the shapes stay (the counter compares them). */
const made = new WeakMap<readonly SolidShapeDoc[], Map<SolidMethod, MethodCount>>();

/** Notes what `c` made of `shapes`. */
function noteCount(shapes: readonly SolidShapeDoc[], c: SolidCorrespondence): void {
  let byMethod = made.get(shapes);
  if (!byMethod) made.set(shapes, (byMethod = new Map()));
  byMethod.set(c.method, { vertices: c.keys[0]!.length / 3, triangles: c.indices.length / 3, created: c.created, addedTo: c.addedTo, ms: c.ms });
}

const n = (x: number) => x.toLocaleString('en-US');

/**
 * The counter: vertices and triangles of each original and of what each method made of
 * them so far (the "report both counts": the sphere merge's plethora against sheets).
 */
export function SolidCounts({ shapes, current }: { shapes: readonly SolidShapeDoc[]; current: SolidCorrespondence | null }) {
  if (current) noteCount(shapes, current);
  const byMethod = made.get(shapes) ?? new Map<SolidMethod, MethodCount>();
  const rows = [...byMethod].sort(([a], [b]) => (a === current?.method ? -1 : b === current?.method ? 1 : 0));
  return (
    <table className="solid-counts" data-testid="solid-counts">
      <thead><tr><th /><th>vertices</th><th>triangles</th>
        <th title="vertices none of the originals has: every one for rays and slices (samples), the crossings of the sphere merge, the vertices on an edge or face of both for sheets">new</th>
        <th title="vertices the shape gains (the merge's count less its own)">added to 1 / 2</th><th>time</th></tr></thead>
      <tbody>
        {current?.originals.map((o, k) => (
          <tr key={`o${k}`} className="muted"><th>shape {k + 1}: {o.label}</th><td>{n(o.mesh.positions.length / 3)}</td><td>{n(o.mesh.indices.length / 3)}</td><td /><td /><td /></tr>
        ))}
        {rows.map(([method, c]) => (
          <tr key={method} data-testid={`solid-count-${method}`} className={method === current?.method ? 'active' : ''}>
            <th>{SOLID_METHOD_LABELS[method]}</th><td>{n(c.vertices)}</td><td>{n(c.triangles)}</td>
            <td data-testid={`solid-new-${method}`}>{n(c.created)}</td><td>{c.addedTo ? c.addedTo.map(n).join(' / ') : '—'}</td><td>{c.ms < 1000 ? `${Math.round(c.ms)} ms` : `${(c.ms / 1000).toFixed(1)} s`}</td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}
