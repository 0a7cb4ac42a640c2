import { useEffect, useState } from 'react';
import {
  applyDemo, cameraDemos, setLookAt, updateCamera,
  type CameraDoc, type ProjectStore, type Vec3,
} from '../document/index';
import { FRAME_METHODS, LOOK_AT_KINDS, rotationAngle, type FrameMethod, type LookAtKind } from '../engine/index';
import { cameraClipJson, cameraGltf, loadCameraClipJson, loadCameraGltf, type LoadedCameraMove } from '../preview/cameraExport';
import type { CameraModel } from './cameraModel';
import { NumberField } from './NumberField';
import { formatNumber } from './viewMath';

const ORIENTATION_LABELS: Record<FrameMethod, string> = {
  'rotation-minimizing': 'Rotation-minimizing (never flips)',
  frenet: 'Frenet (follows the bend)',
  'world-up': 'Head up (world up)',
  'incremental-up': 'Keep the last up (incremental)',
};
const ORIENTATION_HELP: Record<FrameMethod, string> = {
  'rotation-minimizing': 'The up vector turns as little as it can along the path (double reflection, Wang et al. 2008): no flips, no spin.',
  frenet: 'Up is the bend of the path (the Frenet normal): it banks fully into every turn and turns over at an inflection or on a straight.',
  'world-up': 'Up is the world up, made perpendicular to the view: the head stays up, as the chapter\'s "head up" camera.',
  'incremental-up': 'Each frame keeps the previous up: u = w x v_old, v = u x w (the chapter\'s update). Drifts a little, never flips.',
};
const LOOK_LABELS: Record<LookAtKind, string> = {
  'along-path': 'Along the path',
  point: 'At a point',
  path: 'At a target on a second path',
  ahead: 'A distance ahead on the path',
};

export interface CameraPanelProps {
  store: ProjectStore;
  camera: CameraDoc;
  model: CameraModel;
  fps: number;
  timeSec: number;
  name: string;
  /** A demo replaced the path. */
  onDemo: () => void;
}

type Check = { kind: 'ok' | 'error'; text: string } | null;

/**
 * The camera flying the path: how its up turns (the frame method), where it looks, its up
 * vector, banking and lens; the demo paths that show Frenet flip where the others do not;
 * and export of the move as glTF or a three.js AnimationClip, each read back with three.js
 * to check what a three.js app will see.
 */
export function CameraPanel({ store, camera, model, fps, timeSec, name, onDemo }: CameraPanelProps) {
  const [check, setCheck] = useState<Check>(null);
  // a check speaks of the move it read back: a changed move makes it stale
  useEffect(() => setCheck(null), [model.path]);
  const [demoAbout, setDemoAbout] = useState<string | null>(null);
  const edit = (label: string, change: (c: CameraDoc) => CameraDoc) => {
    if (store.inGesture) store.updateGesture((p) => updateCamera(p, change));
    else store.apply(label, (p) => updateCamera(p, change));
  };
  const scrub = { onScrubStart: () => store.beginGesture('Drag camera value'), onScrubEnd: () => store.endGesture() };
  const vector = (label: string, value: Vec3, set: (v: Vec3) => void, testId: string, min = -1e6, max = 1e6) =>
    [0, 1, 2].map((d) => (
      <NumberField key={d} label={`${label}${'xyz'[d]}`} value={value[d]!} min={min} max={max} step={0.1} testId={`${testId}-${'xyz'[d]}`}
        onChange={(v) => { const next = value.slice() as Vec3; next[d] = v; set(next); }} {...scrub} />
    ));

  const download = (text: string, file: string, type: string) => {
    const url = URL.createObjectURL(new Blob([text], { type }));
    const link = document.createElement('a');
    link.href = url;
    link.download = file;
    link.click();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  };
  const verify = (loaded: LoadedCameraMove, format: string) => {
    const path = model.path!;
    const first = path.orientationAt(0), last = path.orientationAt(path.durationSec);
    const p0 = path.positionAt(0), p1 = path.positionAt(path.durationSec);
    const off = Math.max(
      ...loaded.first.position.map((x, i) => Math.abs(x - p0[i]!)), ...loaded.last.position.map((x, i) => Math.abs(x - p1[i]!)),
      rotationAngle(loaded.first.quaternion, first), rotationAngle(loaded.last.quaternion, last),
    );
    setCheck({ kind: off < 1e-5 ? 'ok' : 'error', text: `${format} read back with three.js: ${loaded.frames} frames over ${formatNumber(loaded.durationSec, 3)} s; first and last poses ${off < 1e-5 ? 'match' : 'differ'} (largest difference ${off.toExponential(1)}, float32 in the file).` });
  };
  const base = (name || 'camera').replace(/[^\w.-]+/g, '_');
  const exportGltf = async () => {
    try {
      const text = await cameraGltf(model.path!, fps, camera.fovDeg);
      download(text, `${base}.camera.gltf`, 'model/gltf+json');
      verify(await loadCameraGltf(text), 'glTF');
    } catch (error) {
      setCheck({ kind: 'error', text: `The glTF export failed: ${(error as Error).message}` });
    }
  };
  const exportClip = () => {
    try {
      const text = cameraClipJson(model.path!, fps, camera.fovDeg);
      download(text, `${base}.camera-clip.json`, 'application/json');
      verify(loadCameraClipJson(text), 'AnimationClip');
    } catch (error) {
      setCheck({ kind: 'error', text: `The AnimationClip export failed: ${(error as Error).message}` });
    }
  };

  const look = camera.lookAt;
  const t = model.path ? Math.min(model.path.durationSec, Math.max(0, timeSec)) : 0;
  return (
    <section className="panel camera-panel" aria-label="Camera">
      <header className="panel-header">
        <h2>Camera</h2>
        <label>
          Up turns{' '}
          <select value={camera.orientation} data-testid="camera-orientation"
            onChange={(e) => edit('Change camera orientation', (c) => ({ ...c, orientation: e.target.value as FrameMethod }))}>
            {FRAME_METHODS.map((m) => <option key={m} value={m}>{ORIENTATION_LABELS[m]}</option>)}
          </select>
        </label>
        <label>
          Looks{' '}
          <select value={look.kind} data-testid="camera-look"
            onChange={(e) => store.apply('Change where the camera looks', (p) => setLookAt(p, { kind: e.target.value as LookAtKind }))}>
            {LOOK_AT_KINDS.map((k) => <option key={k} value={k}>{LOOK_LABELS[k]}</option>)}
          </select>
        </label>
        <span className="spacer" />
        <label>
          Demo{' '}
          <select value="" data-testid="camera-demo" onChange={(e) => {
            const demo = cameraDemos().find((d) => d.id === e.target.value);
            if (!demo) return;
            store.apply(`Open ${demo.name}`, (p) => applyDemo(p, demo));
            setDemoAbout(demo.about);
            onDemo();
          }}>
            <option value="">Open a demo path…</option>
            {cameraDemos().map((d) => <option key={d.id} value={d.id}>{d.name.replace('Demo: ', '')}</option>)}
          </select>
        </label>
        <button type="button" data-testid="export-gltf" disabled={!model.path} onClick={() => void exportGltf()} title="Download the camera move as glTF, sampled on every frame">Export glTF</button>
        <button type="button" data-testid="export-clip" disabled={!model.path} onClick={exportClip} title="Download the camera move as a three.js AnimationClip (JSON)">Export clip</button>
      </header>
      <p className="curve-summary">{ORIENTATION_HELP[camera.orientation]}</p>
      {demoAbout && <p className="muted hint panel-hint" data-testid="demo-about">{demoAbout}</p>}
      {model.error && <p className="error" role="alert" data-testid="camera-error">{model.error}</p>}
      {check && <p className={`panel-hint ${check.kind === 'ok' ? 'muted' : 'error'}`} role="status" data-testid="export-check">{check.text}</p>}
      <div className="inspector camera-fields">
        <div className="inspector-row">
          {look.kind === 'point' && (
            <><span className="row-label">Look at</span>{vector('', look.point, (v) => edit('Move the look-at point', (c) => ({ ...c, lookAt: { ...c.lookAt, point: v } })), 'look-point')}</>
          )}
          {look.kind === 'ahead' && (
            <NumberField label="Look ahead" unit="units" value={look.distance} min={0.1} max={1e4} step={0.1} testId="look-ahead"
              onChange={(v) => edit('Set the look-ahead distance', (c) => ({ ...c, lookAt: { ...c.lookAt, distance: v } }))} {...scrub} />
          )}
          {look.kind === 'path' && <TargetPathKeys store={store} keys={look.path} />}
          {look.kind === 'along-path' && <span className="muted">The camera looks where the path goes (its tangent).</span>}
        </div>
        <div className="inspector-row">
          <span className="row-label" title="The world up: head-up and incremental start from it; rotation-minimizing starts its up from it">Up</span>
          {vector('', camera.up, (v) => { if (Math.hypot(...v) > 0) edit('Set the up vector', (c) => ({ ...c, up: v })); }, 'camera-up', -1, 1)}
          <NumberField label="Bank" value={camera.bank.scale} min={0} max={1000} step={0.1} testId="bank-scale"
            disabled={camera.orientation === 'frenet'} onChange={(v) => edit('Set banking', (c) => ({ ...c, bank: { ...c.bank, scale: v } }))} {...scrub} />
          <NumberField label="limit" unit="°" value={camera.bank.limitDeg} min={0.5} max={90} step={1} testId="bank-limit"
            disabled={camera.orientation === 'frenet'} onChange={(v) => edit('Set the bank limit', (c) => ({ ...c, bank: { ...c.bank, limitDeg: v } }))} {...scrub} />
          <NumberField label="smoothing" unit="units" value={camera.bank.smoothing} min={0} max={1e3} step={0.1} testId="bank-smoothing"
            disabled={camera.orientation === 'frenet'} onChange={(v) => edit('Set bank smoothing', (c) => ({ ...c, bank: { ...c.bank, smoothing: v } }))} {...scrub} />
          <NumberField label="FOV" unit="°" value={camera.fovDeg} min={5} max={150} step={1} testId="camera-fov"
            onChange={(v) => edit('Set the field of view', (c) => ({ ...c, fovDeg: v }))} {...scrub} />
        </div>
        {model.path && (
          <div className="inspector-row muted" data-testid="camera-readout">
            At {formatNumber(t, 2)} s: position ({Array.from(model.path.positionAt(t), (x) => formatNumber(x, 2)).join(', ')}),
            looking ({Array.from(model.path.forwardAt(t), (x) => formatNumber(x, 2)).join(', ')}),
            up ({Array.from(model.path.upAt(t), (x) => formatNumber(x, 2)).join(', ')}),{' '}
            {camera.orientation === 'frenet' ? 'no extra bank (Frenet already leans into every turn)' : `bank roll ${formatNumber((model.path.bankAt(t) * 180) / Math.PI, 1)}°`}
          </div>
        )}
      </div>
    </section>
  );
}

/** The keys of the target's path, typed: x, y, z each, add and remove. */
function TargetPathKeys({ store, keys }: { store: ProjectStore; keys: Vec3[] }) {
  const set = (label: string, next: Vec3[]) => {
    if (store.inGesture) store.updateGesture((p) => setLookAt(p, { path: next }));
    else store.apply(label, (p) => setLookAt(p, { path: next }));
  };
  const scrub = { onScrubStart: () => store.beginGesture('Drag target key'), onScrubEnd: () => store.endGesture() };
  return (
    <div className="target-keys" data-testid="target-path">
      <span className="row-label">Target path</span>
      {keys.map((key, i) => (
        <span key={i} className="target-key">
          {i + 1}:
          {[0, 1, 2].map((d) => (
            <NumberField key={d} label={'xyz'[d]!} value={key[d]!} min={-1e6} max={1e6} step={0.1} {...scrub}
              onChange={(v) => set(`Move target key ${i + 1}`, keys.map((k, j) => (j === i ? (k.map((x, e) => (e === d ? v : x)) as Vec3) : k)))} />
          ))}
          <button type="button" disabled={keys.length <= 2} title="Remove this key (the path needs two)"
            onClick={() => set(`Remove target key ${i + 1}`, keys.filter((_, j) => j !== i))}>×</button>
        </span>
      ))}
      <button type="button" onClick={() => {
        const last = keys[keys.length - 1]!, before = keys[keys.length - 2] ?? last;
        set('Add target key', [...keys, [2 * last[0] - before[0], 2 * last[1] - before[1], 2 * last[2] - before[2]]]);
      }}>Add key</button>
    </div>
  );
}
