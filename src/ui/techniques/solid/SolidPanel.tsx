import { useEffect, useState } from 'react';
import {
  firstSolid, setAnimatedField, setSolidMethod, setSolidOptions, setSolidShape, setSolidWeight,
  SOLID_METHOD_LABELS, SOLID_METHODS, solidAt, solidResultIfMade, solidTargetNames, orKeep, replaySolidEdit, type Project, type SolidEdit,
  type TrackTarget,
} from '../../../document/index';
import { SOLID_CORRESPONDENCE_VIEW, SOLID_SIDE_VIEW } from '../../../preview/layers/solid';
import { useEditor, usePlayhead, useProject, useSession } from '../../kit/editorContext';
import { KeyedNumberField } from '../../kit/KeyedNumberField';
import { NumberField } from '../../kit/NumberField';
import { SolidCounts } from './SolidCounts';
import { SolidShapes } from './SolidShapes';
import { runCorrespondence, type SolidJob } from './runSolid';

/**
 * A keyable number in [0, 1] as a slider and a keyed field (its key button beside it): `set`
 * keys it at the playhead once it is animated, else sets the record's own number; a drag of
 * the slider is one undo step.
 */
function KeyedSlider({ target, label, value, record, testId, set }: {
  target: TrackTarget; label: string; value: number; record: number; testId: string; set: (v: number) => string | void;
}) {
  const { store } = useEditor();
  return (
    <span className="solid-t">
      <input type="range" min={0} max={1} step={0.001} value={value} aria-label={label} data-testid={`${testId}-slider`}
        onPointerDown={() => store.beginGesture(`Set ${label}`)} onPointerUp={() => store.endGesture()} onChange={(e) => set(Number(e.target.value))} />
      <KeyedNumberField target={target} label={label} value={record} step={0.01} min={0} max={1} digits={3} testId={testId} keyTestId={`${testId}-key`} onChange={set} />
    </span>
  );
}

/** Seconds since `since`, ticking. */
function Elapsed({ since }: { since: number }) {
  const [, tick] = useState(0);
  useEffect(() => { const t = setInterval(() => tick((n) => n + 1), 100); return () => clearInterval(t); }, []);
  return <span className="muted" data-testid="solid-elapsed">{((performance.now() - since) / 1000).toFixed(1)} s</span>;
}

const METHOD_HINTS: Record<(typeof SOLID_METHODS)[number], string> = {
  blend: 'shapes of one topology vertex by vertex, the first shape\'s targets by weight',
  radial: 'rays from a kernel point: for star-shaped shapes',
  axial: 'slices along an axis, rays in each: for cylinder-like shapes',
  sphere: 'both onto the unit sphere, edges intersected and merged (Kent, Carlson and Parent)',
  sheets: 'front and back sheets split recursively: far fewer new vertices than the sphere merge',
};

/**
 * The shape workspace's panel: the shapes (samples or the user's OBJ/glTF), the method that
 * gives them one topology and its rays or slices, a counter of what each method made, t
 * (keyable) and the face's blend-shape weights (keyable). A change of shapes or method runs
 * the correspondence first (the working bar meanwhile, Cancel stops it): a method that refuses
 * the shapes says why in words and the project stays as it was.
 */
export function SolidPanel() {
  const { store, notify, session, reframe } = useEditor();
  const project = useProject();
  const playhead = usePlayhead();
  const view = useSession().view;
  const solid = firstSolid(project);
  const [job, setJob] = useState<{ label: string; run: SolidJob } | null>(null);
  const [refusal, setRefusal] = useState<string | null>(null);
  // how far the job is, as the worker last said (never backwards within a job: a restarted merge keeps the bar where it was)
  const [progress, setProgress] = useState<{ stage: string; fraction: number } | null>(null);
  const heard = (stage: string, fraction: number) => setProgress((p) => ({ stage, fraction: Math.max(p?.fraction ?? 0, fraction) }));
  // the shapes whose correspondence the user cancelled making (not started again by itself)
  const [skipped, setSkipped] = useState<readonly unknown[] | null>(null);
  useEffect(() => () => job?.run.cancel(), [job]);
  // a solid opened (a file, the autosave) whose correspondence is not made yet: the worker makes it, the working bar meanwhile
  const pending = solid && !solidResultIfMade(solid) && !job && skipped !== solid.shapes;
  useEffect(() => {
    if (!pending || !solid) return;
    setProgress(null);
    const run = runCorrespondence({ project: store.project }, solid.id, () => setJob(null), heard);
    setJob({ label: `Making the ${SOLID_METHOD_LABELS[solid.method].toLowerCase()} correspondence`, run });
  }, [pending, solid, store]);
  // the preview frames the originals and the in-between whenever the shapes change (another size, another place)
  const shapes = solid?.shapes;
  useEffect(() => { if (shapes) requestAnimationFrame(() => reframe()); }, [shapes, reframe]);
  if (!solid) return <section className="panel solid-panel"><p className="status-line muted">This project has no shape interpolation: Sample opens the blob and the cube.</p></section>;

  /** Edits that change the correspondence: run it first, keep the project when the method refuses. */
  const change = (label: string, edit: (p: Project) => SolidEdit) => {
    const before = store.project;
    const result = edit(before);
    if ('refusal' in result) { setRefusal(result.refusal); notify({ kind: 'error', text: `${label}: ${result.refusal}. The project was not changed.` }); return; }
    job?.run.cancel();
    setProgress(null);
    const run = runCorrespondence(result, solid.id, (done) => {
      setJob(null);
      if ('refusal' in done) {
        setRefusal(done.refusal);
        notify({ kind: 'error', text: `${done.refusal}. The project was not changed.` });
      } else {
        setRefusal(null);
        // the edit's own fields only: t, a weight or a key set while the job ran stay as they are now
        store.apply(label, (p) => replaySolidEdit(p, before, done.project, solid.id) ?? p);
      }
    }, heard);
    setJob({ label, run });
  };
  const made = solidResultIfMade(solid);
  const current = made?.ok ? made.value : null;
  const now = solidAt(project, solid, playhead);
  const tTarget = { collection: 'solids' as const, recordId: solid.id, field: 't' };
  const setT = (v: number) => {
    if (!(v >= 0 && v <= 1)) return 't must lie in [0, 1]';
    store.edit('Set t', (p) => setAnimatedField(p, tTarget, v, playhead) ?? orKeep(p, setSolidOptions(p, solid.id, { t: v })));
  };
  const setWeight = (i: number, name: string, v: number) => {
    if (!(v >= 0 && v <= 1)) return `the ${name} weight must lie in [0, 1]`;
    const target = { collection: 'solids' as const, recordId: solid.id, field: `weights.${i}` };
    store.edit(`Set the ${name} weight`, (p) => setAnimatedField(p, target, v, playhead) ?? orKeep(p, setSolidWeight(p, solid.id, i, v)));
  };
  const detail = solid.shapes[0]!.source.kind === 'sample' ? solid.shapes[0]!.source.detail : 2;
  const names = solidTargetNames(solid.shapes[0]!.source);

  return (
    <section className="panel solid-panel" aria-label="Shape">
      <header className="panel-header">
        <h2>Shape</h2>
        <NumberField label="detail" value={detail} step={1} min={1} max={6} digits={0} testId="solid-detail"
          onChange={(v) => {
            const d = Math.round(v);
            change('Change the detail', (p) => {
              let r: SolidEdit = { project: p };
              solid.shapes.forEach((shape, k) => { if ('project' in r && shape.source.kind === 'sample') r = setSolidShape(r.project, solid.id, k, { ...shape.source, detail: d }); });
              return r;
            });
          }} />
      </header>
      <SolidShapes solid={solid} busy={!!job} change={change} />
      <div className="solid-row">
        <span className="segmented" role="group" aria-label="Method">
          {SOLID_METHODS.map((method) => (
            <button key={method} type="button" data-testid={`solid-method-${method}`} className={solid.method === method ? 'active' : ''} aria-pressed={solid.method === method}
              title={METHOD_HINTS[method]} disabled={!!job} onClick={() => change(`${SOLID_METHOD_LABELS[method]}`, (p) => setSolidMethod(p, solid.id, method))}>
              {SOLID_METHOD_LABELS[method]}
            </button>
          ))}
        </span>
        {solid.method === 'radial' && (
          <>
            <NumberField label="latitudes" value={solid.latitudes} step={1} min={2} max={256} digits={0} testId="solid-latitudes"
              onChange={(v) => change('Change the latitudes', (p) => setSolidOptions(p, solid.id, { latitudes: Math.round(v) }))} />
            <NumberField label="longitudes" value={solid.longitudes} step={1} min={3} max={512} digits={0} testId="solid-longitudes"
              onChange={(v) => change('Change the longitudes', (p) => setSolidOptions(p, solid.id, { longitudes: Math.round(v) }))} />
          </>
        )}
        {solid.method === 'axial' && (
          <>
            <NumberField label="slices" value={solid.slices} step={1} min={2} max={256} digits={0} testId="solid-slices"
              onChange={(v) => change('Change the slices', (p) => setSolidOptions(p, solid.id, { slices: Math.round(v) }))} />
            <NumberField label="rays" value={solid.rays} step={1} min={3} max={512} digits={0} testId="solid-rays"
              onChange={(v) => change('Change the rays', (p) => setSolidOptions(p, solid.id, { rays: Math.round(v) }))} />
          </>
        )}
        <span className="spacer" />
        <label><input type="checkbox" data-testid="solid-side" checked={view[SOLID_SIDE_VIEW] !== false} onChange={(e) => session.setView({ [SOLID_SIDE_VIEW]: e.target.checked })} /> originals</label>
        <label><input type="checkbox" data-testid="solid-correspondence" checked={view[SOLID_CORRESPONDENCE_VIEW] === true} onChange={(e) => session.setView({ [SOLID_CORRESPONDENCE_VIEW]: e.target.checked })} /> correspondence</label>
      </div>
      <p className="status-line muted">{METHOD_HINTS[solid.method]}.</p>
      {job && (
        <div className="solid-working" role="status" data-testid="solid-working">
          <span>Working: {job.label}…</span>
          {/* the engine's count of how far it is (faces walked, sweeps, sheets reduced) as the worker last said; a bar that runs until it says */}
          {progress
            ? <><progress data-testid="solid-progress" value={progress.fraction} max={1} /><span data-testid="solid-percent">{Math.floor(100 * progress.fraction)} %</span><span className="muted">{progress.stage}</span></>
            : <progress data-testid="solid-progress" />}
          <Elapsed since={job.run.startedAt} />
          <button type="button" data-testid="solid-cancel" onClick={() => { job.run.cancel(); setJob(null); setSkipped(solid.shapes); notify({ kind: 'info', text: `${job.label} cancelled. The project was not changed.` }); }}>Cancel</button>
        </div>
      )}
      {!made && !job && <p className="status-line muted" data-testid="solid-not-made">Not made yet (cancelled): pick a method to make it.</p>}
      {(refusal || made?.ok === false) && <p className="status-line error" role="alert" data-testid="solid-refusal">{refusal ?? (made?.ok === false ? made.refusal : '')}</p>}
      <div className="solid-row">
        <KeyedSlider target={tTarget} label="t" value={now.t} record={solid.t} testId="solid-t" set={setT} />
        {names.map((name, i) => (
          <KeyedSlider key={name} target={{ collection: 'solids', recordId: solid.id, field: `weights.${i}` }} label={name} value={now.weights[i] ?? 0}
            record={solid.weights[i] ?? 0} testId={`solid-weight-${i}`} set={(v) => setWeight(i, name, v)} />
        ))}
        {solid.method === 'blend' && names.length === 0 && <span className="muted">the first shape has no blend-shape targets (the face has three)</span>}
      </div>
      <SolidCounts shapes={solid.shapes} current={current} />
    </section>
  );
}
