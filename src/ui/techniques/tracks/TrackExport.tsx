import { useState } from 'react';
import { trackCurve, type Project } from '../../../document/index';
import { clipJson, playedValues, tracksClip, tracksCsv } from '../../../preview/trackExport';
import { download, fileBase } from '../../kit/download';
import { useEditor } from '../../kit/editorContext';

/**
 * The tracks exported: a three.js AnimationClip (JSON) read back and played by an
 * AnimationMixer at three times to check it against the engine, and a CSV of every frame.
 */
export function TrackExport({ project }: { project: Project }) {
  const { fieldLabel } = useEditor();
  const [check, setCheck] = useState<{ ok: boolean; text: string } | null>(null);
  const name = fileBase(project.name, 'tracks');
  const exportClip = () => {
    try {
      const text = clipJson(tracksClip(project, project.name || 'tracks'));
      download(text, `${name}.clip.json`, 'application/json');
      // played back at a key, between frames and near the end: baked Bezier segments may differ by their sampling only
      let off = 0, scale = 1;
      for (const timeSec of [0, 0.37 * project.durationSec, 0.93 * project.durationSec]) {
        const played = playedValues(text, project, timeSec);
        for (const track of Object.values(project.tracks)) {
          const curve = trackCurve(track);
          const t = Math.min(curve.endTime, Math.max(curve.startTime, timeSec));
          const engine = curve.evaluate(t);
          scale = Math.max(scale, Math.abs(engine));
          off = Math.max(off, Math.abs(played.get(track.id)! - engine));
        }
      }
      const ok = off <= 1e-3 * scale;
      setCheck({ ok, text: `AnimationClip of ${Object.keys(project.tracks).length} tracks; three.js's AnimationMixer plays it ${ok ? 'as' : 'unlike'} the engine (largest difference ${off.toExponential(1)}).` });
    } catch (error) {
      setCheck({ ok: false, text: `The clip export failed: ${(error as Error).message}` });
    }
  };
  const exportCsv = () => {
    try {
      download(tracksCsv(project, (t) => `${project[t.target.collection][t.target.recordId]?.name ?? t.target.recordId} ${fieldLabel(project, t.target)}`), `${name}.tracks.csv`, 'text/csv');
      setCheck({ ok: true, text: `CSV of ${Object.keys(project.tracks).length} tracks, a row a frame (${Math.round(project.durationSec * project.fps) + 1} rows).` });
    } catch (error) {
      setCheck({ ok: false, text: `The CSV export failed: ${(error as Error).message}` });
    }
  };
  return (
    <>
      <button type="button" data-testid="export-clip-tracks" onClick={exportClip} title="Every track as a three.js AnimationClip (JSON), played back here to check">Export clip</button>
      <button type="button" data-testid="export-csv-tracks" onClick={exportCsv} title="Every track sampled on every frame, as CSV">Export CSV</button>
      {check && <span className={check.ok ? 'check-ok' : 'error'} role="status" data-testid="tracks-export-check">{check.text}</span>}
    </>
  );
}
