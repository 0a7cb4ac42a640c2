import { useRef, useState } from 'react';
import {
  MAX_DETAIL, MAX_MESH_VERTICES, MESH_DEMOS, MESH_SAMPLE_LABELS, MESH_SAMPLES, meshFocusOf, replaceProject, setMeshSource,
  type MeshSample, type MeshSource,
} from '../../../document/index';
import { loadMeshGltf, meshGltf, MeshFileError, readMeshFile } from '../../../preview/meshIO';
import { download, fileBase } from '../../kit/download';
import { useEditor, useEvaluated, usePlayhead, useSession } from '../../kit/editorContext';
import { EmptyPanel } from '../../kit/EmptyPanel';
import { NumberField } from '../../kit/NumberField';
import { AnimationExport } from './AnimationExport';
import { DeformerInspector } from './DeformerInspector';
import { LatticeTree } from './LatticeRelations';
import { StackList } from './StackList';
import { TravelRow } from './TravelRow';

type Check = { kind: 'ok' | 'error'; text: string } | null;

/**
 * The mesh and its deformer stack: which mesh (a sample made in code, or the user's own OBJ
 * or glTF), the stack to reorder, toggle, remove and add to, the selected deformer's values,
 * and export of the mesh as the stack leaves it at the playhead (glTF, read back to check).
 */
export function DeformPanel() {
  const { store, session, notify, reframe, familyIds } = useEditor();
  const evaluated = useEvaluated();
  const playhead = usePlayhead();
  const selection = useSession().selection;
  const [check, setCheck] = useState<Check>(null);
  const [demoId, setDemoId] = useState<string | null>(null);
  const fileInput = useRef<HTMLInputElement>(null);
  const meshId = meshFocusOf(evaluated.project);
  const model = meshId ? evaluated.meshes[meshId] : undefined;
  if (!meshId || !model) return <EmptyPanel className="deform-panel" label="Deformers" text="This project has no mesh to deform: open the deform sample (Sample) or import an OBJ or glTF file." />;
  const mesh = model.mesh;
  const shape = model.deformedAt(playhead);
  const deformers = mesh.stack.map((id) => evaluated.project.deformers[id]!).filter(Boolean);
  const selectedId = selection?.family === 'deform' && mesh.stack.includes(selection.recordId) ? selection.recordId : null;
  const selected = selectedId ? evaluated.project.deformers[selectedId] ?? null : null;

  const setSource = (label: string, name: string, source: MeshSource) => store.apply(label, (p) => setMeshSource(p, meshId, name, source));
  const source = mesh.source;
  const importFile = async (file: File) => {
    try {
      const arrays = await readMeshFile(file.name, new Uint8Array(await file.arrayBuffer()), MAX_MESH_VERTICES);
      setSource(`Import ${file.name}`, file.name.replace(/\.(obj|gltf|glb)$/i, ''), {
        kind: 'imported', fileName: file.name, positions: Array.from(arrays.positions), indices: Array.from(arrays.indices),
      });
      notify({ kind: 'info', text: `Imported ${file.name}: ${(arrays.positions.length / 3).toLocaleString('en-US')} vertices, ${(arrays.indices.length / 3).toLocaleString('en-US')} triangles. Undo (Ctrl+Z) brings back the mesh you had.` });
    } catch (error) {
      const why = error instanceof MeshFileError ? error.message : `could not be read (${error instanceof Error ? error.message : String(error)})`;
      notify({ kind: 'error', text: `Could not import ${file.name}: it ${why}. Your mesh was not changed.` });
    }
  };
  const exportGltf = async () => {
    try {
      const text = await meshGltf(shape.positions, shape.normals, shape.indices);
      download(text, `${fileBase(mesh.name, 'mesh')}.deformed.gltf`, 'model/gltf+json');
      const loaded = await loadMeshGltf(text);
      let off = 0;
      for (let i = 0; i < shape.positions.length; i++) off = Math.max(off, Math.abs(loaded.positions[i]! - shape.positions[i]!));
      const same = loaded.positions.length === shape.positions.length && loaded.indices.length === shape.indices.length && loaded.normals !== null;
      const ok = same && off < 1e-4;
      setCheck({ kind: ok ? 'ok' : 'error', text: `glTF read back with three.js: ${(loaded.positions.length / 3).toLocaleString('en-US')} vertices, ${(loaded.indices.length / 3).toLocaleString('en-US')} triangles, ${loaded.normals ? 'with' : 'without'} normals; positions ${ok ? 'match' : 'differ'} (largest difference ${off.toExponential(1)}, float32 in the file).` });
    } catch (error) {
      setCheck({ kind: 'error', text: `The glTF export failed: ${(error as Error).message}` });
    }
  };

  return (
    <section className="panel deform-panel" aria-label="Deformers">
      <header className="panel-header">
        <h2>Deform</h2>
        <label>
          Mesh{' '}
          <select data-testid="mesh-source" value={source.kind === 'sample' ? source.sample : 'imported'}
            onChange={(e) => {
              const sample = e.target.value as MeshSample;
              if (MESH_SAMPLES.includes(sample)) setSource(`Mesh: ${MESH_SAMPLE_LABELS[sample]}`, MESH_SAMPLE_LABELS[sample].split(' (')[0]!, { kind: 'sample', sample, detail: source.kind === 'sample' ? source.detail : 2 });
            }}>
            {MESH_SAMPLES.map((s) => <option key={s} value={s}>{MESH_SAMPLE_LABELS[s]}</option>)}
            {source.kind === 'imported' && <option value="imported">{source.fileName}</option>}
          </select>
        </label>
        {source.kind === 'sample' && (
          <NumberField label="detail" value={source.detail} step={1} digits={0} min={1} max={MAX_DETAIL} testId="mesh-detail"
            onChange={(v) => setSource(`Mesh detail ${Math.round(v)}`, mesh.name, { ...source, detail: Math.round(v) })} />
        )}
        <button type="button" data-testid="import-mesh" onClick={() => fileInput.current?.click()} title={`An OBJ or glTF file of up to ${MAX_MESH_VERTICES.toLocaleString('en-US')} vertices`}>Import…</button>
        <input ref={fileInput} type="file" accept=".obj,.gltf,.glb" hidden data-testid="mesh-file"
          onChange={(e) => { const file = e.target.files?.[0]; e.target.value = ''; if (file) void importFile(file); }} />
        <button type="button" data-testid="export-mesh" onClick={() => void exportGltf()} title="The mesh as the stack leaves it at the playhead, with its normals">Export glTF</button>
        <span className="spacer" />
        <label>
          Demo{' '}
          <select value="" data-testid="mesh-demo" onChange={(e) => {
            const demo = MESH_DEMOS.find((d) => d.id === e.target.value);
            if (!demo) return;
            const next = demo.project();
            store.apply(`Open ${demo.name}`, (p) => replaceProject(p, next));
            // its first lattice selected, so it is drawn (the pinched lattice the tube travels through)
            const lattice = Object.values(next.deformers).find((d) => d.kind === 'lattice' || d.kind === 'cylinder');
            session.select(lattice ? { family: 'deform', recordId: lattice.id, keyId: null } : null);
            setDemoId(demo.id);
            reframe();
          }}>
            <option value="">Open a demo…</option>
            {MESH_DEMOS.filter((d) => !d.travels || familyIds.includes('path')).map((d) => <option key={d.id} value={d.id}>{d.name}</option>)}
          </select>
        </label>
      </header>
      {demoId && <p className="muted hint panel-hint" data-testid="demo-about">{MESH_DEMOS.find((d) => d.id === demoId)?.about}</p>}
      <p className="status-line muted" data-testid="mesh-status">
        {mesh.name}: {model.vertexCount.toLocaleString('en-US')} vertices, {(shape.indices.length / 3).toLocaleString('en-US')} triangles
        {model.animated ? '; the stack is animated (its keyed values change with the playhead)' : ''}
      </p>
      {check && <p className={check.kind === 'ok' ? 'status-line check-ok' : 'status-line error'} role="status" data-testid="mesh-export-check">{check.text}</p>}
      <AnimationExport model={model} />
      <StackList meshId={meshId} model={model} deformers={deformers} selectedId={selectedId} problems={shape.problems} />
      <LatticeTree model={model} selectedId={selectedId} />
      {familyIds.includes('path') && deformers.some((d) => d.kind === 'lattice') && <TravelRow model={model} selectedId={selectedId} />}
      {selected
        ? <DeformerInspector deformer={selected} problem={shape.problems[selected.id] ?? null} />
        : <div className="inspector muted"><div className="inspector-row">Select a deformer in the stack to edit its values; the diamond beside a value keys it at the playhead.</div></div>}
    </section>
  );
}
