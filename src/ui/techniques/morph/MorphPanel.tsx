import { useEffect, useRef, useState } from 'react';
import {
  DISSOLVE_EASES, firstMorph, MAX_MORPH_GRID, morphFeatureTracks, morphFrameAt, orKeep, setAnimatedField, setMorphGridSize, setMorphImage,
  setMorphMode, setMorphOptions, type MorphDoc, type MorphImageSource, type MorphResult, type MorphSide, type Project,
} from '../../../document/index';
import { InvalidInputError, requireMeshGrid } from '../../../engine/index';
import { decodePicture } from '../../../preview/morphPictures';
import { useEditor, usePlayhead, useProject } from '../../kit/editorContext';
import { KeyButton } from '../../kit/KeyButton';
import { NumberField } from '../../kit/NumberField';
import { useElementSize } from '../../kit/useElementSize';
import { MorphExport } from './MorphExport';
import { MorphFeatureKeys } from './MorphKeys';
import { PictureView, type PendingLine } from './PictureView';

/** The working size of a new picture A: its proportions, the longer side this many pixels. */
const WORKING_SIDE = 512;

/** What a file is, by its first bytes: a PNG, a JPEG, or null (refused). */
export function pictureKind(head: Uint8Array): 'image/png' | 'image/jpeg' | null {
  if (head[0] === 0x89 && head[1] === 0x50 && head[2] === 0x4e && head[3] === 0x47) return 'image/png';
  if (head[0] === 0xff && head[1] === 0xd8 && head[2] === 0xff) return 'image/jpeg';
  return null;
}

const DISSOLVE_LABELS: Record<(typeof DISSOLVE_EASES)[number], string> = {
  linear: 'with t', sine: 'sine ease', cubic: 'cubic ease', late: 'late (t²)', early: 'early',
};

/**
 * The morph workspace's panel: pictures A and B side by side with the mesh or the feature
 * lines on them, the mode and its settings (grid size; a, b, p), t (keyable) and the dissolve's
 * ease, opening a picture (a button or a drop on it, PNG or JPEG, anything else refused in
 * words), and the export. The in-between itself is in the preview, large.
 */
export function MorphPanel() {
  const { store, notify } = useEditor();
  const project = useProject();
  const playhead = usePlayhead();
  const morph = firstMorph(project);
  const [pending, setPending] = useState<PendingLine | null>(null);
  const [showField, setShowField] = useState(false);
  const [holder, [width, height]] = useElementSize<HTMLDivElement>();
  const files = { a: useRef<HTMLInputElement>(null), b: useRef<HTMLInputElement>(null) };
  // the in-between is a flat picture: the preview looks at it from the front (the user may turn away after)
  const { session, hasKeyboard } = useEditor();
  useEffect(() => { session.setView({ 'preview.preset': 'front' }); }, [session]);
  // Escape forgets a line that waits for its partner
  useEffect(() => {
    if (!pending) return;
    const onKey = (e: KeyboardEvent) => { if (e.key === 'Escape' && hasKeyboard()) setPending(null); };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [pending, hasKeyboard]);
  if (!morph) return <section className="panel morph-panel"><p className="status-line muted">This project has no morph: Sample opens the fox and the owl.</p></section>;

  const apply = (label: string, change: (p: Project) => MorphResult) => {
    const result = change(store.project);
    if ('refusal' in result) return result.refusal;
    store.apply(label, () => result.project);
  };
  const frame = morphFrameAt(project, morph, playhead);
  const resize = (cols: number, rows: number) => {
    const keyed = morphFeatureTracks(store.project, morph.id, 'grid').length;
    const refusal = apply('Change the grid size', (p) => setMorphGridSize(p, morph.id, cols, rows));
    if (!refusal && keyed > 0 && (cols !== morph.cols || rows !== morph.rows)) notify({ kind: 'info', text: `The grid starts again evenly spaced, so its keys (${keyed} tracks) were let go. Undo (Ctrl+Z) brings them back.` });
    return refusal;
  };
  const tTarget = { collection: 'morphs' as const, recordId: morph.id, field: 't' };
  const setT = (v: number) => {
    if (!(v >= 0 && v <= 1)) return 't must lie in [0, 1]';
    store.edit('Set t', (p) => setAnimatedField(p, tTarget, v, playhead) ?? orKeep(p, setMorphOptions(p, morph.id, { t: v })));
  };
  const option = (key: 'a' | 'b' | 'p', label: string, min: number, max: number, step: number) => (
    <span className="morph-option">
      <input type="range" min={min} max={max} step={step} value={morph[key]} aria-label={label} data-testid={`morph-${key}-slider`}
        onPointerDown={() => store.beginGesture(`Change ${label}`)} onPointerUp={() => store.endGesture()}
        onChange={(e) => store.edit(`Change ${label}`, (p) => orKeep(p, setMorphOptions(p, morph.id, { [key]: Number(e.target.value) })))} />
      <NumberField label={key} value={morph[key]} step={step} min={key === 'a' ? 0.01 : min} max={max} digits={2} testId={`morph-${key}`}
        onChange={(v) => apply(`Change ${label}`, (p) => setMorphOptions(p, morph.id, { [key]: v }))} />
    </span>
  );

  const open = async (file: File, side: MorphSide) => {
    const kind = pictureKind(new Uint8Array(await file.slice(0, 8).arrayBuffer()));
    const name = side === 'a' ? 'A' : 'B';
    if (!kind) {
      notify({ kind: 'error', text: `${file.name} is not a PNG or JPEG picture, so it cannot be picture ${name}. The project was not changed.` });
      return;
    }
    const url = URL.createObjectURL(file);
    try {
      const probe = new Image();
      probe.src = url;
      await probe.decode();
      const long = Math.max(probe.naturalWidth, probe.naturalHeight), fit = Math.min(1, WORKING_SIDE / long);
      const size: [number, number] = side === 'a'
        ? [Math.max(8, Math.round(probe.naturalWidth * fit)), Math.max(8, Math.round(probe.naturalHeight * fit))] : [morph.width, morph.height];
      // kept at the working size, as a PNG: what the morph reads, small enough to save with every edit
      const picture = await decodePicture(url, size[0], size[1]);
      const canvas = document.createElement('canvas');
      canvas.width = size[0]; canvas.height = size[1];
      canvas.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(picture.data), size[0], size[1]), 0, 0);
      const source: MorphImageSource = { kind: 'embedded', fileName: file.name.slice(0, 200), dataUrl: canvas.toDataURL('image/png') };
      const refusal = apply(`Open ${file.name} as picture ${name}`, (p) => setMorphImage(p, morph.id, side, source, side === 'a' ? size : undefined));
      notify(refusal ? { kind: 'error', text: `${file.name} was not opened: ${refusal}. The project was not changed.` }
        : { kind: 'info', text: `Opened ${file.name} as picture ${name} (${size[0]} x ${size[1]}). Undo (Ctrl+Z) brings back the one before.` });
    } catch {
      notify({ kind: 'error', text: `${file.name} could not be read as a picture (it may be damaged). The project was not changed.` });
    } finally {
      URL.revokeObjectURL(url);
    }
  };

  // two pictures side by side, as large as the panel lets them be
  const viewWidth = Math.max(120, Math.floor(Math.min((width - 30) / 2, ((height - 24) * morph.width) / morph.height)));
  const now = frame.morph;
  const status = morph.mode === 'mesh'
    ? crossedAt(now) ?? `Mesh ${morph.cols} x ${morph.rows}: drag a grid point on A or on B (border points slide along the border).`
    : pending ? `Now draw its partner on ${pending.side === 'a' ? 'B' : 'A'} (Escape: forget it).`
      : `${morph.lines.length} line pairs: drag a line on A, then its partner on B; click one to select it, drag its ends; Delete.`;
  return (
    <section className="panel morph-panel" aria-label="Morph">
      <header className="panel-header">
        <h2>Morph</h2>
        <span className="segmented" role="group" aria-label="Mode">
          {(['features', 'mesh'] as const).map((mode) => (
            <button key={mode} type="button" data-testid={`morph-mode-${mode}`} className={morph.mode === mode ? 'active' : ''} aria-pressed={morph.mode === mode}
              onClick={() => { setPending(null); apply(mode === 'mesh' ? 'Morph by mesh' : 'Morph by feature lines', (p) => setMorphMode(p, morph.id, mode)); }}>
              {mode === 'mesh' ? 'Mesh' : 'Feature lines'}
            </button>
          ))}
        </span>
        {morph.mode === 'mesh' ? (
          <>
            <NumberField label="cols" value={morph.cols} step={1} min={1} max={MAX_MORPH_GRID} digits={0} testId="morph-cols"
              onChange={(v) => resize(Math.round(v), morph.rows)} />
            <NumberField label="rows" value={morph.rows} step={1} min={1} max={MAX_MORPH_GRID} digits={0} testId="morph-rows"
              onChange={(v) => resize(morph.cols, Math.round(v))} />
            <MorphFeatureKeys morph={morph} features="grid" />
          </>
        ) : (
          <>
            {option('a', 'a (closeness)', 0.1, 40, 0.1)}
            {option('b', 'b (falloff)', 0, 4, 0.05)}
            {option('p', 'p (length)', 0, 2, 0.05)}
            <label><input type="checkbox" data-testid="morph-field" checked={showField} onChange={(e) => setShowField(e.target.checked)} /> field</label>
            <MorphFeatureKeys morph={morph} features="lines" />
          </>
        )}
      </header>
      <div className="morph-row">
        <span className="morph-t">
          <KeyButton target={tTarget} value={frame.t} label="t" testId="morph-t-key" />
          <input type="range" min={0} max={1} step={0.001} value={frame.t} aria-label="t" data-testid="morph-t-slider"
            onPointerDown={() => store.beginGesture('Set t')} onPointerUp={() => store.endGesture()} onChange={(e) => setT(Number(e.target.value))} />
          <NumberField label="t" value={frame.t} step={0.01} min={0} max={1} digits={3} testId="morph-t" onChange={setT} />
        </span>
        <label>dissolve{' '}
          <select data-testid="morph-dissolve" value={morph.dissolve} onChange={(e) => apply('Change the dissolve', (p) => setMorphOptions(p, morph.id, { dissolve: e.target.value as MorphDoc['dissolve'] }))}>
            {DISSOLVE_EASES.map((d) => <option key={d} value={d}>{DISSOLVE_LABELS[d]}</option>)}
          </select>
        </label>
        <span className="muted">B's share now {frame.dissolve.toFixed(2)}</span>
        <span className="spacer" />
        {(['a', 'b'] as const).map((side) => (
          <span key={side}>
            <button type="button" data-testid={`morph-open-${side}`} onClick={() => files[side].current?.click()} title={`Open a PNG or JPEG as picture ${side.toUpperCase()} (or drop one on it)`}>Open {side.toUpperCase()}…</button>
            <input ref={files[side]} type="file" accept="image/png,image/jpeg" hidden data-testid={`morph-file-${side}`}
              onChange={(e) => { const f = e.target.files?.[0]; e.target.value = ''; if (f) void open(f, side); }} />
          </span>
        ))}
      </div>
      <p className="status-line muted" data-testid="morph-status">{status}</p>
      <div className="morph-views" ref={holder}>
        {width > 0 && (['a', 'b'] as const).map((side) => (
          <PictureView key={side} morph={now} side={side} width={viewWidth} pending={pending} setPending={setPending} showField={showField} onFile={(f, s) => void open(f, s)} />
        ))}
      </div>
      <MorphExport morph={morph} />
    </section>
  );
}

/** Where the keyed grids cross a point over its neighbour at this time (the curve between keys overshoots): said in words, or null. */
function crossedAt(now: MorphDoc): string | null {
  try {
    for (const name of ['gridA', 'gridB'] as const) requireMeshGrid(Float64Array.from(now[name]), [now.cols, now.rows], now.width, now.height, name);
    return null;
  } catch (error) {
    if (!(error instanceof InvalidInputError)) throw error;
    return `Between its keys the grid crosses itself here (${error.message}): the in-between cannot be drawn at this frame. Drag its points at a keyed frame, or take a key away.`;
  }
}
