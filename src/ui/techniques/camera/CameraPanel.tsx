import { useEffect, useMemo, useState } from 'react';
import {
  appendCameraTargetKey, cameraDemos, cameraMoveOf, moveCameraTarget, removeCameraTargetKey, replaceProject, setLookAt, updateCamera,
  type CameraDoc, type EvaluatedCamera, type Id, type PathDoc, type TargetKey, type Vec3,
} from '../../../document/index';
import { FRAME_METHODS, LOOK_AT_KINDS, rotationAngle, type FrameMethod, type LookAtKind } from '../../../engine/index';
import { cameraClipJson, cameraGltf, loadCameraClipJson, loadCameraGltf, type LoadedCameraMove } from '../../../preview/cameraExport';
import { goToTime, useEditor, useEvaluated, useFocus, usePlayhead, useProject } from '../../kit/editorContext';
import { download, fileBase } from '../../kit/download';
import { EmptyPanel } from '../../kit/EmptyPanel';
import { formatNumber } from '../../kit/format';
import { describeCurveProblem, describeTimingProblem } from '../../kit/messages';
import { KeyedNumberField } from '../../kit/KeyedNumberField';
import { useFleeting } from '../../kit/useFleeting';

const ORIENTATION_LABELS: Record<FrameMethod, string> = {
  'rotation-minimizing': 'Rotation-minimizing (never flips)',
  frenet: 'Frenet (follows the bend)',
  'world-up': 'Head up (world up)',
  'incremental-up': 'Keep the last up (incremental)',
};
const ORIENTATION_HELP: Record<FrameMethod, { text: string; source: string }> = {
  'rotation-minimizing': {
    text: 'The up turns as little as it can from one frame to the next: no flips, no spin.',
    source: 'Rotation-minimizing frames by double reflection (Wang, Jüttler, Zheng and Liu, 2008)',
  },
  frenet: {
    text: 'Up is the bend of the path (the Frenet normal): it banks fully into every turn and turns over at an inflection or on a straight.',
    source: 'Frenet frame from the first and second derivative; on straights the frames either side are blended',
  },
  'world-up': {
    text: 'Up is the world up, tilted only as far as the view needs: the horizon stays level. Looking straight up or down, the camera has to swing round quickly.',
    source: 'The chapter\'s "head up" camera: the up vector perpendicular to the view, from the world up',
  },
  'incremental-up': {
    text: 'Each frame keeps the previous frame\'s up, made perpendicular to the new direction: drifts a little, never flips.',
    source: 'The chapter\'s update u = w x v_old, v = u x w',
  },
};
/** What carrying the up along the view means once the camera looks at a target. */
const CARRIED_UP_NOTE = 'Looking at a target, the up is carried along the view: smooth, but as the view circles the target or swings past straight down the shot rolls, and can turn upside down. Head up keeps the horizon level instead.';
const LOOK_LABELS: Record<LookAtKind, string> = {
  'along-path': 'Along the path',
  point: 'At a point',
  path: 'At a target on a second path',
  ahead: 'A distance ahead on the path',
};

type Check = { kind: 'ok' | 'error'; text: string } | null;

/**
 * The camera flying the path: how its up turns (the frame method), where it looks, its up
 * vector, banking and lens; the demo paths that show Frenet flip where the others do not;
 * and export of the move as glTF or a three.js AnimationClip, each read back with three.js
 * to check what a three.js app will see.
 */
export function CameraPanel() {
  const { cameraId } = useFocus();
  const evaluated = useEvaluated();
  const model = cameraId ? evaluated.cameras[cameraId] : undefined;
  if (!cameraId || !model) return <EmptyPanel className="camera-panel" label="Camera" text="This project has no camera." />;
  const rides = evaluated.objects[model.camera.rides];
  return <CameraEditor cameraId={cameraId} model={model} path={rides?.path?.path ?? null} />;
}

/** The words for why there is no camera move. */
function describeCameraProblem(model: EvaluatedCamera, path: PathDoc | null): string | null {
  const problem = model.problem;
  if (!problem) return null;
  if (problem.kind === 'camera') return problem.error.message;
  const why = !problem.error ? 'the object it rides has no path' : problem.error.field === 'pairs' || problem.error.code === 'zero-speed'
    ? describeTimingProblem(problem.error) : path ? describeCurveProblem(path, problem.error) : problem.error.message;
  return `No camera move until the path works: ${why}`;
}

function CameraEditor({ cameraId, model, path }: { cameraId: Id; model: EvaluatedCamera; path: PathDoc | null }) {
  const editor = useEditor();
  const { store, session } = editor;
  const project = useProject();
  const timeSec = usePlayhead();
  const camera = model.camera;
  const fps = project.fps, name = project.name;
  const [check, setCheck] = useState<Check>(null);
  // a check speaks of the move it read back: a changed move makes it stale
  useEffect(() => setCheck(null), [model.path]);
  const demo = useMemo(() => {
    const json = JSON.stringify(path ? { kind: path.kind, keys: path.keys } : null);
    return cameraDemos().find((d) => {
      const demoPath = Object.values(d.project().paths)[0];
      return demoPath && JSON.stringify({ kind: demoPath.kind, keys: demoPath.keys }) === json;
    }) ?? null;
  }, [path]);
  const flipsSec = model.flipsSec();
  const error = describeCameraProblem(model, path);
  // a refused edit (a zero up vector) is said for a moment
  const [refusal, setRefusal] = useFleeting<string>(5000);
  const edit = (label: string, change: (c: CameraDoc) => CameraDoc) => store.edit(label, (p) => updateCamera(p, cameraId, change));
  const scrub = (what: string) => ({ onScrubStart: () => store.beginGesture(`Drag ${what}`), onScrubEnd: () => store.endGesture() });
  const at = (field: string) => ({ collection: 'cameras' as const, recordId: cameraId, field });
  const vector = (what: string, field: string, value: Vec3, set: (v: Vec3) => void, testId: string, min = -1e6, max = 1e6) =>
    [0, 1, 2].map((d) => (
      <KeyedNumberField key={d} target={at(`${field}.${d}`)} keyLabel={`${what} ${'xyz'[d]}`} keyTestId={`key-${testId}-${'xyz'[d]}`} label={'xyz'[d]!} value={value[d]!} min={min} max={max} step={0.1} testId={`${testId}-${'xyz'[d]}`}
        onChange={(v) => { const next = value.slice() as Vec3; next[d] = v; set(next); }} {...scrub(what)} />
    ));
  const setUp = (v: Vec3) => {
    if (Math.hypot(...v) > 0) edit('Set the up vector', (c) => ({ ...c, up: v }));
    else setRefusal(`The up vector cannot be (0, 0, 0); kept (${camera.up.map((x) => formatNumber(x, 3)).join(', ')}). Type the new component first, then zero the old one.`);
  };

  // the whole move as exports sample it: the camera as it is at each time (its keyed numbers), not at the playhead
  const move = () => cameraMoveOf(store.project, cameraId)!;
  const verify = (loaded: LoadedCameraMove, format: string) => {
    const path = move(), end = path.durationSec;
    const first = path.orientationAt(0, new Float64Array(4)), last = path.orientationAt(end, new Float64Array(4));
    const p0 = path.positionAt(0, new Float64Array(3)), p1 = path.positionAt(end, new Float64Array(3));
    const off = Math.max(
      ...loaded.first.position.map((x, i) => Math.abs(x - p0[i]!)), ...loaded.last.position.map((x, i) => Math.abs(x - p1[i]!)),
      rotationAngle(loaded.first.quaternion, first), rotationAngle(loaded.last.quaternion, last),
    );
    // a keyed FOV: played back at its keys and between frames (a sampled clip is linear between its frames)
    let fovOff = 0;
    if (path.fovTrack) for (const t of [0, 0.31 * end, 0.5 * end, 0.77 * end, end]) fovOff = Math.max(fovOff, Math.abs((loaded.fovDegAt(t) ?? NaN) - path.fovDegAt(t)));
    const fovOk = !path.fovTrack || fovOff <= (loaded.fovInterpolation === 'sampled' || loaded.fovInterpolation === 'LINEAR' ? 0.05 : 1e-3);
    const ok = off < 1e-5 && fovOk;
    const fovText = path.fovTrack ? `; the keyed FOV ${loaded.fovInterpolation === 'sampled' ? 'on every frame' : `as a ${loaded.fovInterpolation} yfov channel (KHR_animation_pointer)`} plays ${fovOk ? 'as' : 'unlike'} the engine (within ${fovOff.toExponential(1)}°)` : '';
    setCheck({ kind: ok ? 'ok' : 'error', text: `${format} read back with three.js: ${loaded.frames} frames over ${formatNumber(loaded.durationSec, 3)} s; first and last poses ${off < 1e-5 ? 'match' : 'differ'} (largest difference ${off.toExponential(1)}, float32 in the file)${fovText}.` });
  };
  const base = fileBase(name, 'camera');
  const exportGltf = async () => {
    try {
      const text = await cameraGltf(move(), fps);
      download(text, `${base}.camera.gltf`, 'model/gltf+json');
      verify(await loadCameraGltf(text), 'glTF');
    } catch (error) {
      setCheck({ kind: 'error', text: `The glTF export failed: ${(error as Error).message}` });
    }
  };
  const exportClip = () => {
    try {
      const text = cameraClipJson(move(), fps);
      download(text, `${base}.camera-clip.json`, 'application/json');
      verify(loadCameraClipJson(text), 'AnimationClip');
    } catch (error) {
      setCheck({ kind: 'error', text: `The AnimationClip export failed: ${(error as Error).message}` });
    }
  };

  const look = camera.lookAt;
  const t = model.path ? Math.min(model.path.durationSec, Math.max(0, timeSec)) : 0;
  const carriesUp = look.kind !== 'along-path' && (camera.orientation === 'rotation-minimizing' || camera.orientation === 'incremental-up');
  const tiltDeg = model.path ? (model.path.horizonRollAt(t) * 180) / Math.PI : NaN;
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
            onChange={(e) => store.apply('Change where the camera looks', (p) => setLookAt(p, cameraId, { kind: e.target.value as LookAtKind }))}>
            {LOOK_AT_KINDS.map((k) => <option key={k} value={k}>{LOOK_LABELS[k]}</option>)}
          </select>
        </label>
        <span className="spacer" />
        <label>
          Demo{' '}
          <select value="" data-testid="camera-demo" onChange={(e) => {
            const demo = cameraDemos().find((d) => d.id === e.target.value);
            if (!demo) return;
            // a demo opens whole: its path, speed, camera, and no orientation keys of the project before
            store.apply(`Open ${demo.name}`, (p) => replaceProject(p, demo.project()));
            session.select(null);
            editor.reframe();
          }}>
            <option value="">Open a demo path…</option>
            {cameraDemos().map((d) => <option key={d.id} value={d.id}>{d.name.replace('Demo: ', '')}</option>)}
          </select>
        </label>
        <button type="button" data-testid="export-gltf" disabled={!model.path} onClick={() => void exportGltf()} title="Download the camera move as glTF, sampled on every frame">Export glTF</button>
        <button type="button" data-testid="export-clip" disabled={!model.path} onClick={exportClip} title="Download the camera move as a three.js AnimationClip (JSON)">Export clip</button>
      </header>
      <p className="curve-summary" title={ORIENTATION_HELP[camera.orientation].source}>
        {ORIENTATION_HELP[camera.orientation].text}
        {carriesUp && <>{' '}<span data-testid="carried-up-note">{CARRIED_UP_NOTE}</span></>}
      </p>
      {demo && <p className="muted hint panel-hint" data-testid="demo-about">{demo.about}</p>}
      {error && <p className="error" role="alert" data-testid="camera-error">{error}</p>}
      {refusal && <p className="error" role="alert" data-testid="camera-refusal">{refusal}</p>}
      {flipsSec.length > 0 && (
        <p className="panel-hint flips" data-testid="camera-flips">
          <strong className="warning">The shot turns over between two frames</strong> at{' '}
          {flipsSec.slice(0, 8).map((t) => (
            <button key={t} type="button" className="link" title="Go to this frame" onClick={() => goToTime(store, session, t)}>
              frame {Math.round(t * fps)} ({formatNumber(t, 2)} s)
            </button>
          ))}
          {flipsSec.length > 8 && ` and ${flipsSec.length - 8} more`}
        </p>
      )}
      {check && <p className={`panel-hint ${check.kind === 'ok' ? 'muted' : 'error'}`} role="status" data-testid="export-check">{check.text}</p>}
      <div className="inspector camera-fields">
        <div className="inspector-row">
          {look.kind === 'point' && (
            <><span className="row-label">Look at</span>{vector('the look-at point', 'lookAt.point', look.point, (v) => edit('Move the look-at point', (c) => ({ ...c, lookAt: { ...c.lookAt, point: v } })), 'look-point')}</>
          )}
          {look.kind === 'ahead' && (
            <KeyedNumberField target={at('lookAt.distance')} keyTestId="key-look-ahead" label="Look ahead" unit="units" value={look.distance} min={0.1} max={1e4} step={0.1} testId="look-ahead"
              onChange={(v) => edit('Set the look-ahead distance', (c) => ({ ...c, lookAt: { ...c.lookAt, distance: v } }))} {...scrub('look-ahead')} />
          )}
          {look.kind === 'path' && <TargetPathKeys cameraId={cameraId} keys={look.path} />}
          {look.kind === 'along-path' && <span className="muted">The camera looks where the path goes (its tangent).</span>}
        </div>
        <div className="inspector-row">
          <span className="row-label" title="The world up (any length but zero): head up keeps the camera's up towards it; the others start from it, and Frenet uses it on a path with no bend at all">Up</span>
          {vector('the up vector', 'up', camera.up, setUp, 'camera-up', -1e3, 1e3)}
          <KeyedNumberField target={at('bank.scale')} keyTestId="key-bank-scale" label="Bank" value={camera.bank.scale} min={0} max={1000} step={0.1} testId="bank-scale"
            disabled={camera.orientation === 'frenet'} onChange={(v) => edit('Set banking', (c) => ({ ...c, bank: { ...c.bank, scale: v } }))} {...scrub('bank')} />
          <KeyedNumberField target={at('bank.limitDeg')} keyTestId="key-bank-limit" label="limit" unit="°" value={camera.bank.limitDeg} min={0.5} max={90} step={1} testId="bank-limit"
            disabled={camera.orientation === 'frenet'} onChange={(v) => edit('Set the bank limit', (c) => ({ ...c, bank: { ...c.bank, limitDeg: v } }))} {...scrub('bank limit')} />
          <KeyedNumberField target={at('bank.smoothing')} keyTestId="key-bank-smoothing" label="smoothing" unit="units" value={camera.bank.smoothing} min={0} max={1e3} step={0.1} testId="bank-smoothing"
            disabled={camera.orientation === 'frenet'} onChange={(v) => edit('Set bank smoothing', (c) => ({ ...c, bank: { ...c.bank, smoothing: v } }))} {...scrub('bank smoothing')} />
          <KeyedNumberField target={at('fovDeg')} keyTestId="key-camera-fov" label="FOV" unit="° vertical" value={camera.fovDeg} min={5} max={150} step={1} testId="camera-fov"
            onChange={(v) => edit('Set the field of view', (c) => ({ ...c, fovDeg: v }))} {...scrub('FOV')} />
        </div>
        {model.path && (
          <div className="inspector-row muted" data-testid="camera-readout">
            At {formatNumber(t, 2)} s: position ({Array.from(model.path.positionAt(t), (x) => formatNumber(x, 2)).join(', ')}),
            looking ({Array.from(model.path.forwardAt(t), (x) => formatNumber(x, 2)).join(', ')}),
            up ({Array.from(model.path.upAt(t), (x) => formatNumber(x, 2)).join(', ')});{' '}
            <span data-testid="horizon-tilt">{Number.isNaN(tiltDeg) ? 'no horizon (looking straight along up)' : `horizon tilted ${formatNumber(tiltDeg, 1)}°`}</span>{' '}
            {camera.orientation === 'frenet' ? '(Frenet leans into every turn; no extra bank)' : `(bank ${formatNumber((model.path.bankAt(t) * 180) / Math.PI, 1)}°)`}
            {Math.abs(tiltDeg) > 90 && <strong className="warning" data-testid="upside-down">{' '}· upside down here</strong>}
          </div>
        )}
      </div>
    </section>
  );
}

/** The keys of the target's path, typed: x, y, z each, add and remove. */
function TargetPathKeys({ cameraId, keys }: { cameraId: Id; keys: readonly TargetKey[] }) {
  const { store } = useEditor();
  const scrub = { onScrubStart: () => store.beginGesture('Drag target key'), onScrubEnd: () => store.endGesture() };
  const move = (key: TargetKey, index: number, d: number, v: number) => {
    const position = key.position.map((x, e) => (e === d ? v : x)) as Vec3;
    store.edit(`Move target key ${index + 1}`, (p) => moveCameraTarget(p, cameraId, key.id, position));
  };
  return (
    <div className="target-keys" data-testid="target-path">
      <span className="row-label">Target path</span>
      {keys.map((key, i) => (
        <span key={key.id} className="target-key">
          {i + 1}:
          {[0, 1, 2].map((d) => (
            <KeyedNumberField key={d} target={{ collection: 'cameras', recordId: cameraId, field: `lookAt.path.${key.id}.position.${d}` }} keyLabel={`target key ${i + 1} ${'xyz'[d]}`}
              label={'xyz'[d]!} value={key.position[d]!} min={-1e6} max={1e6} step={0.1} {...scrub} onChange={(v) => move(key, i, d, v)} />
          ))}
          <button type="button" disabled={keys.length <= 2} title="Remove this key (the path needs two)"
            onClick={() => store.apply(`Remove target key ${i + 1}`, (p) => removeCameraTargetKey(p, cameraId, key.id))}>×</button>
        </span>
      ))}
      <button type="button" onClick={() => store.apply('Add target key', (p) => appendCameraTargetKey(p, cameraId).project)}>Add key</button>
    </div>
  );
}
