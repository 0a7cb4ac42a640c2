import { SOLID_METHOD_LABELS, type SolidCorrespondence, type SolidMethod, type SolidShapeDoc } from '../../../document/index';

export interface MethodCount { readonly vertices: number; readonly triangles: number; readonly newVertices: number | null; readonly ms: number }

/** What each method made of one list of shapes, kept while the shapes stay (the counter compares them). */
const made = new WeakMap<readonly SolidShapeDoc[], Map<SolidMethod, MethodCount>>();

/** Notes what `c` made of `shapes`. */
function noteCount(shapes: readonly SolidShapeDoc[], c: SolidCorrespondence): void {
  let byMethod = made.get(shapes);
  if (!byMethod) made.set(shapes, (byMethod = new Map()));
  byMethod.set(c.method, { vertices: c.keys[0]!.length / 3, triangles: c.indices.length / 3, newVertices: c.firstNew === null ? null : c.keys[0]!.length / 3 - c.firstNew, ms: c.ms });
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
      <thead><tr><th /><th>vertices</th><th>triangles</th><th>added to shape 1</th><th>time</th></tr></thead>
      <tbody>
        {current?.originals.map((o, k) => (
          <tr key={`o${k}`} className="muted"><th>shape {k + 1}: {o.label}</th><td>{n(o.mesh.positions.length / 3)}</td><td>{n(o.mesh.indices.length / 3)}</td><td /><td /></tr>
        ))}
        {rows.map(([method, c]) => (
          <tr key={method} data-testid={`solid-count-${method}`} className={method === current?.method ? 'active' : ''}>
            <th>{SOLID_METHOD_LABELS[method]}</th><td>{n(c.vertices)}</td><td>{n(c.triangles)}</td>
            <td>{c.newVertices === null ? '—' : n(c.newVertices)}</td><td>{c.ms < 1000 ? `${Math.round(c.ms)} ms` : `${(c.ms / 1000).toFixed(1)} s`}</td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}
