import { useSyncExternalStore } from 'react';
import {
  addMesh, focusOf, MAX_DETAIL, meshFocusOf, rideSurfacePath, setMeshSource,
  type MeshSource, type SurfacePathResult,
} from '../../../document/index';
import { ACROSS_TOOL, DROP_TOOL, surfacePicks } from '../../../preview/surfacePicks';
import { CURVE_LABELS } from '../../kit/curveNames';
import { useEditor, useProject, useSession } from '../../kit/editorContext';
import { formatNumber } from '../../kit/format';
import { NumberField } from '../../kit/NumberField';

/** The surfaces the panel offers: the project's own samples a path can run on. */
const SURFACES = [
  { sample: 'terrain', label: 'Terrain (hills round a valley)', name: 'Terrain' },
  { sample: 'sphere', label: 'Sphere (radius 1)', name: 'Sphere' },
] as const;

/** View settings (remembered per browser): the fit's tolerance and how high the object rides, world units. */
export const TOLERANCE_VIEW = 'surface.toleranceM';
export const LIFT_VIEW = 'surface.liftM';
const DEFAULT_TOLERANCE_M = 0.02, DEFAULT_LIFT_M = 0.15;

export const toleranceOf = (view: Readonly<Record<string, unknown>>) => (typeof view[TOLERANCE_VIEW] === 'number' ? view[TOLERANCE_VIEW] as number : DEFAULT_TOLERANCE_M);
export const liftOf = (view: Readonly<Record<string, unknown>>) => (typeof view[LIFT_VIEW] === 'number' ? view[LIFT_VIEW] as number : DEFAULT_LIFT_M);

/** What the tool in hand waits for, in words. */
function instruction(tool: string, from: number | null): string {
  if (tool === ACROSS_TOOL) return from === null ? 'Path across: click a vertex on the surface (the nearest corner of the face you click).' : `Path across: vertex ${from} picked (white); click a second vertex.`;
  if (tool === DROP_TOOL) return 'Drop a ball: click anywhere on the surface; it rolls downhill to where it stops.';
  return 'Pick a tool: Path across (A) between two vertices, or Drop a ball (O) to roll it downhill.';
}

function describe(result: SurfacePathResult): string {
  const size = `${formatNumber(result.lengthM, 2)} units long, ${result.points.length / 3} points`;
  if (result.kind === 'across') return `Path across from vertex ${result.from} to vertex ${result.to}: ${size}.`;
  const [x, y, z] = result.start.map((c) => formatNumber(c, 2));
  return `Downhill from (${x}, ${y}, ${z}): ${size}, ending ${formatNumber(result.points[1]! - result.points[result.points.length - 2]!, 2)} lower.`;
}

/**
 * The Surface tab: which surface (terrain or sphere, and its detail), the two tools, what they
 * found (length, points), and "Use as motion path": the result fitted to a few keys within
 * the tolerance, the plane's path and orientation keys replaced so it rides the surface
 * (one undo step).
 */
export function SurfacePanel() {
  const editor = useEditor();
  const { store, session, notify } = editor;
  const project = useProject();
  const state = useSession();
  const picks = surfacePicks(session);
  const picked = useSyncExternalStore(picks.subscribe, picks.getSnapshot);
  const meshId = meshFocusOf(project);
  const mesh = meshId ? project.meshes[meshId] : undefined;
  const source = mesh?.source;
  const tolerance = toleranceOf(state.view), lift = liftOf(state.view);
  const { objectId } = focusOf(project);

  const setSurface = (next: MeshSource & { kind: 'sample' }) => {
    const name = SURFACES.find((s) => s.sample === next.sample)?.name ?? next.sample;
    const label = `Surface: ${name}, detail ${next.detail}`;
    if (meshId) store.apply(label, (p) => setMeshSource(p, meshId, name, next));
    else store.apply(label, (p) => addMesh(p, name, next).project);
  };
  const toggle = (tool: string) => session.setTool(state.tool === tool ? 'none' : tool);
  const use = () => {
    if (!picked.result || !meshId || !objectId) return;
    const done = rideSurfacePath(store.project, { objectId, meshId, points: picked.result.points, toleranceM: tolerance, liftM: lift });
    if ('refusal' in done) {
      notify({ kind: 'error', text: `Could not use the path as the motion path: ${done.refusal}. Nothing was changed.` });
      return;
    }
    const what = picked.result.kind === 'across' ? 'path across' : 'downhill path';
    store.apply(`Use the ${what} as the motion path`, () => done.project);
    notify({ kind: 'info', text: `The plane rides the ${what}: ${done.keyCount} ${CURVE_LABELS[done.kind]} keys within ${formatNumber(tolerance, 3)} (largest distance ${formatNumber(done.maxErrorM, 4)}), ${done.rotationKeyCount} orientation keys with the head up along the surface. Play to see it; Ctrl+Z undoes.` });
  };

  const sample = source?.kind === 'sample' && SURFACES.some((s) => s.sample === source.sample) ? source.sample : '';
  return (
    <section className="panel surface-panel" aria-label="Surface">
      <header className="panel-header">
        <h2>Surface</h2>
        <label>
          Surface{' '}
          <select data-testid="surface-sample" value={sample}
            onChange={(e) => { if (e.target.value) setSurface({ kind: 'sample', sample: e.target.value as 'terrain' | 'sphere', detail: source?.kind === 'sample' ? source.detail : 2 }); }}>
            {sample === '' && <option value="">{mesh ? mesh.name : 'none'}</option>}
            {SURFACES.map((s) => <option key={s.sample} value={s.sample}>{s.label}</option>)}
          </select>
        </label>
        {source?.kind === 'sample' && (
          <NumberField label="Detail" value={source.detail} min={1} max={MAX_DETAIL} step={1} digits={0} testId="surface-detail"
            onChange={(d) => { if (Number.isInteger(d)) setSurface({ ...source, detail: d }); else return 'must be a whole number from 1 to 6'; }} />
        )}
        <button type="button" data-testid="surface-across" className={state.tool === ACROSS_TOOL ? 'active' : ''} aria-pressed={state.tool === ACROSS_TOOL}
          disabled={!mesh} onClick={() => toggle(ACROSS_TOOL)} title="Click two vertices: the path across the surface between them (A)">Path across</button>
        <button type="button" data-testid="surface-drop" className={state.tool === DROP_TOOL ? 'active' : ''} aria-pressed={state.tool === DROP_TOOL}
          disabled={!mesh} onClick={() => toggle(DROP_TOOL)} title="Click the surface: a ball dropped there rolls downhill (O)">Drop a ball</button>
      </header>
      <div className="surface-body">
        <p className="hint" data-testid="surface-instruction">{mesh ? instruction(state.tool, picked.from) : 'This project has no surface: pick Terrain or Sphere above to add one.'}</p>
        <p className={picked.message ? 'error' : 'muted'} role="status" data-testid="surface-status">{picked.message ?? (picked.result ? describe(picked.result) : 'Nothing found yet.')}</p>
        <div className="surface-use">
          <NumberField label="Tolerance" value={tolerance} min={1e-4} max={1} step={0.005} digits={4} unit="units" testId="surface-tolerance"
            onChange={(x) => { if (!(x > 0)) return 'must be above 0'; session.setView({ [TOLERANCE_VIEW]: x }); }} />
          <NumberField label="Height above the surface" value={lift} min={0} max={2} step={0.05} digits={3} unit="units" testId="surface-lift"
            onChange={(x) => { if (!(x >= 0)) return 'must be 0 or more'; session.setView({ [LIFT_VIEW]: x }); }} />
          <button type="button" data-testid="surface-use" disabled={!picked.result || !objectId} onClick={use}
            title="Fit keys to the path found (within the tolerance) and make it the plane's motion path, its head up along the surface (one undo step)">Use as motion path</button>
        </div>
      </div>
    </section>
  );
}
