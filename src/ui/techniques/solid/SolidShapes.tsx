import { useRef, useState } from 'react';
import {
  addSolidShape, MAX_MESH_VERTICES, MAX_SOLID_SOURCES, moveSolidShape, orKeep, removeSolidShape, resolveKeyTimes, setSolidKeyTime, setSolidOptions,
  setSolidShape, SHAPE_SAMPLE_LABELS, SHAPE_SAMPLES, SOLID_TEMPORALS, type Project, type ShapeSample, type SolidDoc, type SolidEdit, type SolidSource,
} from '../../../document/index';
import { MeshFileError, readMeshFile } from '../../../preview/meshIO';
import { useEditor } from '../../kit/editorContext';
import { NumberField } from '../../kit/NumberField';
import { SolidPlacement } from './SolidPlacement';

const TEMPORAL_LABELS: Record<(typeof SOLID_TEMPORALS)[number], string> = { linear: 'Linear', 'catmull-rom': 'Catmull-Rom' };
/** Methods that merge a pair, so take exactly two shapes. */
const PAIR_METHODS = new Set(['sphere', 'sheets']);

/**
 * The solid's key shapes in their order along t: each a sample or the user's OBJ/glTF, its key
 * time (automatic until typed), moved up or down, removed; a shape added at the end; the curve
 * through three or more keys. Edits of the shapes go through `change` (the correspondence is
 * made first, in the worker); key times and the curve are plain edits (the correspondence
 * stays, one undo step each; a scrub of a key time is one).
 */
export function SolidShapes({ solid, busy, change }: {
  solid: SolidDoc; busy: boolean; change: (label: string, edit: (p: Project) => SolidEdit) => void;
}) {
  const { store, notify } = useEditor();
  const file = useRef<HTMLInputElement>(null);
  // which shape the file picker opens for (the count: a new shape at the end)
  const [fileFor, setFileFor] = useState(0);
  const n = solid.shapes.length;
  const times = resolveKeyTimes(solid.keyTimes, n);
  const detail = solid.shapes[0]!.source.kind === 'sample' ? solid.shapes[0]!.source.detail : 2;
  const full = n >= MAX_SOLID_SOURCES, pair = PAIR_METHODS.has(solid.method);
  const placed = (k: number, source: SolidSource) => (p: Project) => (k === n ? addSolidShape(p, solid.id, source) : setSolidShape(p, solid.id, k, source));

  const importFile = async (f: File, k: number) => {
    try {
      const arrays = await readMeshFile(f.name, new Uint8Array(await f.arrayBuffer()), MAX_MESH_VERTICES);
      const source: SolidSource = { kind: 'imported', fileName: f.name.slice(0, 200), positions: Array.from(arrays.positions), indices: Array.from(arrays.indices) };
      change(k === n ? `Add ${f.name} as shape ${k + 1}` : `Import ${f.name} as shape ${k + 1}`, placed(k, source));
    } catch (error) {
      const why = error instanceof MeshFileError ? error.message : `could not be read (${error instanceof Error ? error.message : String(error)})`;
      notify({ kind: 'error', text: `Could not import ${f.name}: it ${why}. The project was not changed.` });
    }
  };
  const openFor = (k: number) => { setFileFor(k); file.current?.click(); };
  const setKeyTime = (k: number, time: number | null) => {
    const result = setSolidKeyTime(store.project, solid.id, k, time);
    if ('refusal' in result) return result.refusal;
    store.edit(time === null ? `Shape ${k + 1}'s key time automatic` : `Shape ${k + 1}'s key time`, (p) => orKeep(p, setSolidKeyTime(p, solid.id, k, time)));
  };

  return (
    <div className="solid-shapes">
      <ol className="solid-shape-list" aria-label="Key shapes">
        {solid.shapes.map((shape, k) => (
          <li key={k} data-testid={`solid-shape-row-${k}`}>
            <span className="solid-key-number">{k + 1}</span>
            <select data-testid={`solid-shape-${k}`} aria-label={`Shape ${k + 1}`} value={shape.source.kind === 'sample' ? shape.source.sample : 'imported'} disabled={busy}
              onChange={(e) => {
                if (e.target.value === 'imported') return;
                const sample = e.target.value as ShapeSample;
                change(`Shape ${k + 1}: ${sample}`, placed(k, { kind: 'sample', sample, detail }));
              }}>
              {SHAPE_SAMPLES.map((s) => <option key={s} value={s}>{SHAPE_SAMPLE_LABELS[s]}</option>)}
              {shape.source.kind === 'imported' && <option value="imported">{shape.source.fileName}</option>}
            </select>
            <button type="button" data-testid={`solid-open-${k}`} disabled={busy} title={`Open an OBJ or glTF file as shape ${k + 1}`} onClick={() => openFor(k)}>Open…</button>
            <NumberField label="key at t" value={times[k]!} step={0.05} min={0} max={1} digits={3} testId={`solid-key-time-${k}`} disabled={n < 2}
              onScrubStart={() => store.beginGesture(`Shape ${k + 1}'s key time`)} onScrubEnd={() => store.endGesture()} onChange={(v) => setKeyTime(k, v)} />
            {solid.keyTimes[k] != null
              ? <button type="button" data-testid={`solid-key-auto-${k}`} title="Make this key time automatic again (even between its set neighbours)" onClick={() => setKeyTime(k, null)}>reset</button>
              : <span className="muted solid-auto">auto</span>}
            <span className="segmented">
              <button type="button" data-testid={`solid-shape-up-${k}`} aria-label={`Move shape ${k + 1} earlier`} title="Earlier in the sequence" disabled={busy || k === 0}
                onClick={() => change(`Move shape ${k + 1} earlier`, (p) => moveSolidShape(p, solid.id, k, k - 1))}>↑</button>
              <button type="button" data-testid={`solid-shape-down-${k}`} aria-label={`Move shape ${k + 1} later`} title="Later in the sequence" disabled={busy || k === n - 1}
                onClick={() => change(`Move shape ${k + 1} later`, (p) => moveSolidShape(p, solid.id, k, k + 1))}>↓</button>
              <button type="button" data-testid={`solid-shape-remove-${k}`} aria-label={`Remove shape ${k + 1}`} title="Remove this shape" disabled={busy || n === 1}
                onClick={() => change(`Remove shape ${k + 1}`, (p) => removeSolidShape(p, solid.id, k))}>×</button>
            </span>
            <SolidPlacement solid={solid} k={k} busy={busy} change={change} />
          </li>
        ))}
      </ol>
      <div className="solid-row">
        <button type="button" data-testid="solid-add" disabled={busy || full || pair}
          title={full ? `A solid takes at most ${MAX_SOLID_SOURCES} shapes` : pair ? 'The sphere merge and sheets merge a pair: pick rays, slices or blend shapes for more keys' : 'Add a key shape at the end (the sphere; pick another after)'}
          onClick={() => change(`Add shape ${n + 1}`, placed(n, { kind: 'sample', sample: 'sphere', detail }))}>Add shape</button>
        <button type="button" data-testid="solid-open-new" disabled={busy || full || pair} title="Add a key shape at the end from an OBJ or glTF file" onClick={() => openFor(n)}>Add from file…</button>
        <span className="segmented" role="group" aria-label="Curve through the keys">
          {SOLID_TEMPORALS.map((temporal) => (
            <button key={temporal} type="button" data-testid={`solid-temporal-${temporal}`} className={solid.temporal === temporal ? 'active' : ''} aria-pressed={solid.temporal === temporal}
              title={temporal === 'linear' ? 'Key to key in straight lines' : 'Through every key, smooth in t (the same as linear with two keys)'}
              onClick={() => store.edit(`Curve: ${TEMPORAL_LABELS[temporal]}`, (p) => orKeep(p, setSolidOptions(p, solid.id, { temporal })))}>
              {TEMPORAL_LABELS[temporal]}
            </button>
          ))}
        </span>
        {pair && <span className="muted">{solid.method === 'sphere' ? 'the sphere merge takes' : 'sheets take'} a pair: more keys with rays, slices or blend shapes</span>}
      </div>
      <input ref={file} type="file" accept=".obj,.gltf,.glb" hidden data-testid="solid-file"
        onChange={(e) => { const f = e.target.files?.[0]; e.target.value = ''; if (f) void importFile(f, fileFor); }} />
    </div>
  );
}
