import { useEffect, useLayoutEffect, useRef, useState } from 'react';
import { evaluateProject } from '../../document/index';
import type { ExtraView } from '../../preview/layer';
import type { ViewPreset } from '../../preview/scene';
import { PreviewStage } from '../../preview/stage';
import { useEditor, useEvaluated, useEvaluatedValue, useSession, useViewSetting } from '../kit/editorContext';
import type { TechniqueFamily } from '../kit/family';
import { releaseFocus } from '../kit/focus';
import { Transport } from './Transport';

const PRESETS: { preset: ViewPreset; label: string; title: string }[] = [
  { preset: 'perspective', label: 'Persp', title: 'Orbit freely in perspective' },
  { preset: 'top', label: 'Top', title: 'Orthographic, looking down (x right, z down)' },
  { preset: 'front', label: 'Front', title: 'Orthographic, looking along -z (x right, y up)' },
  { preset: 'side', label: 'Side', title: 'Orthographic, looking along -x (z left, y up)' },
];

/**
 * The three.js preview: the scene, one layer a family (each draws its part and its
 * gizmos), the families' tools in the header, any second view a layer draws (the shot
 * through the camera), and the transport. Layers hear the project and the session
 * directly, outside React, and the picture is drawn once a frame at most; time is the
 * session's, so playback, scrubbing and tests all drive it the same way. Without `chrome`
 * (the read-only player) it is the views and the transport only: no header, no tool hints.
 */
export function PreviewPanel({ families, chrome = true }: { families: readonly TechniqueFamily[]; chrome?: boolean }) {
  const editor = useEditor();
  const { store, session } = editor;
  const canvas = useRef<HTMLCanvasElement>(null);
  const holder = useRef<HTMLDivElement>(null);
  const stage = useRef<PreviewStage | null>(null);
  const [failure, setFailure] = useState<string | null>(null);
  const [extraViews, setExtraViews] = useState<ExtraView[]>([]);
  const [preset, setPreset] = useViewSetting<ViewPreset>('preview.preset', 'perspective');
  const state = useSession();
  // the legend and the still note, each a string: a drag that changes neither does not redraw the panel
  const legend = useEvaluatedValue((evaluated) => ['drag: orbit', 'wheel: zoom', ...families
    .map((f) => (typeof f.previewLegend === 'function' ? f.previewLegend(evaluated) : f.previewLegend ?? null))
    .filter((l): l is string => !!l)].join(' · '));
  const still = useEvaluatedValue((evaluated) => families.map((f) => f.previewStatus?.(evaluated) ?? null).find((s) => s !== null) ?? null);
  // read when framing, so a new context value (a reframe) never rebuilds the scene
  const framePoints = useRef(editor.framePoints);
  framePoints.current = editor.framePoints;

  useLayoutEffect(() => {
    let created: PreviewStage;
    try {
      created = new PreviewStage(canvas.current!, families.flatMap((f) => f.previewLayers), store, session,
        () => framePoints.current(evaluateProject(store.project)), editor.hasKeyboard);
    } catch (error) {
      setFailure(`The 3D preview needs WebGL, which this browser could not start (${(error as Error).message}).`);
      return;
    }
    stage.current = created;
    setExtraViews([...created.extraViews]);
    const observer = new ResizeObserver(([entry]) => created.resize(Math.round(entry!.contentRect.width), Math.round(entry!.contentRect.height)));
    observer.observe(holder.current!);
    return () => {
      observer.disconnect();
      created.dispose();
      stage.current = null;
    };
  }, [store, session, families]);

  useEffect(() => {
    stage.current?.setViewPreset(preset);
  }, [preset]);
  // a new project (a file, a demo, the sample) is framed in the overview
  useEffect(() => {
    if (editor.frameRequest > 0) stage.current?.frame();
  }, [editor.frameRequest]);

  const shownViews = extraViews.filter((v) => v.shown(state));
  // the overview changes size when a second view comes or goes: frame it again so all stays in view
  useEffect(() => {
    stage.current?.frame();
  }, [shownViews.length]);


  return (
    <section className="panel preview-panel" aria-label="Preview">
      {chrome && <header className="panel-header">
        <h2>Preview</h2>
        <div className="segmented" role="group" aria-label="Overview">
          {PRESETS.map(({ preset: p, label, title }) => (
            <button key={p} type="button" title={title} className={preset === p ? 'active' : ''} data-testid={`view-${p}`}
              aria-pressed={preset === p} onClick={() => setPreset(p)}>{label}</button>
          ))}
        </div>
        <span className="spacer" />
        {families.map((f) => (f.previewTools ? <f.previewTools key={f.id} /> : null))}
        <button type="button" data-testid="preview-frame" onClick={() => stage.current?.frame()} title="Frame the whole scene">Frame</button>
      </header>}
      <div className={`preview-views${shownViews.length > 0 ? ' split' : ''}`}>
        {shownViews.map((view) => <ExtraCanvas key={view.id} view={view} onDrawn={() => stage.current?.scene.render()} />)}
        <div className="preview-canvas" ref={holder}>
          <canvas ref={canvas} data-testid="preview-canvas" onPointerDown={releaseFocus} />
          {/* the legend and what the preview lacks, one under the other however long the legend runs */}
          <div className="overlay overlay-stack">
            {shownViews.length > 0
              ? <p className="view-label">Overview · the camera every 1/48 of the time: red right, green up, blue where it looks</p>
              : <p className="view-label muted">{legend}</p>}
            {failure && <p className="error">{failure}</p>}
            {still && !failure && <p className="muted nothing">Nothing moves: {still}</p>}
          </div>
          {chrome && families.map((f) => (f.previewHint ? <f.previewHint key={f.id} /> : null))}
        </div>
      </div>
      <Transport />
    </section>
  );
}

/** A layer's second view (the shot through the camera), in a canvas of its own. */
function ExtraCanvas({ view, onDrawn }: { view: ExtraView; onDrawn: () => void }) {
  const evaluated = useEvaluated();
  const canvas = useRef<HTMLCanvasElement>(null);
  const holder = useRef<HTMLDivElement>(null);
  useLayoutEffect(() => {
    view.attach(canvas.current);
    const observer = new ResizeObserver(([entry]) => {
      view.resize(Math.round(entry!.contentRect.width), Math.round(entry!.contentRect.height));
      onDrawn();
    });
    observer.observe(holder.current!);
    return () => {
      observer.disconnect();
      view.attach(null);
    };
  }, [view]);
  const message = view.message(evaluated);
  return (
    <div className={`preview-canvas ${view.id}`} ref={holder}>
      <canvas ref={canvas} data-testid={`${view.id}-canvas`} />
      <p className="overlay view-label">{view.label}</p>
      {message && <p className="overlay error shot-error">{message}</p>}
    </div>
  );
}
