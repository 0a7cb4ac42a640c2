import { useEffect, useRef, useState } from 'react';
import type { MorphDoc } from '../../../document/index';
import { canExportWebm, exportPngZip, exportWebm, frameCount } from '../../../preview/morphExport';
import { download, fileBase } from '../../kit/download';
import { useEditor, useProject } from '../../kit/editorContext';

type Kind = 'png' | 'webm';

/** Export of the sequence: PNG frames in a zip, or a WebM video; a progress bar and Cancel while it runs. */
export function MorphExport({ morph }: { morph: MorphDoc }) {
  const { notify } = useEditor();
  const project = useProject();
  const [running, setRunning] = useState<{ kind: Kind; done: number; total: number } | null>(null);
  const abort = useRef<AbortController | null>(null);
  const total = frameCount(project);
  // WebCodecs' VP8 encoder is not in every browser: the WebM button says so instead of failing
  const [webm, setWebm] = useState<boolean | null>(null);
  useEffect(() => {
    let live = true;
    void canExportWebm(morph.width - (morph.width % 2), morph.height - (morph.height % 2)).then((ok) => live && setWebm(ok));
    return () => { live = false; };
  }, [morph.width, morph.height]);

  const run = async (kind: Kind) => {
    const controller = new AbortController();
    abort.current = controller;
    setRunning({ kind, done: 0, total });
    const options = { signal: controller.signal, onProgress: (done: number, all: number) => setRunning({ kind, done, total: all }) };
    const base = fileBase(project.name, 'morph');
    try {
      const bytes = kind === 'png' ? await exportPngZip(project, morph, options) : await exportWebm(project, morph, options);
      const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
      download(buffer, kind === 'png' ? `${base}-frames.zip` : `${base}.webm`, kind === 'png' ? 'application/zip' : 'video/webm');
      notify({ kind: 'info', text: `Exported ${total} frames (${morph.width} x ${morph.height}) as ${kind === 'png' ? 'PNG files in a zip' : 'a WebM video'}.` });
    } catch (error) {
      const cancelled = (error as Error).name === 'AbortError';
      notify(cancelled ? { kind: 'info', text: 'The export was cancelled; nothing was written.' }
        : { kind: 'error', text: `The export failed: ${(error as Error).message}` });
    } finally {
      abort.current = null;
      setRunning(null);
    }
  };

  return (
    <div className="morph-export" data-testid="morph-export">
      <span className="muted">Export {total} frames ({morph.width} x {morph.height}, {project.fps} fps):</span>
      <button type="button" data-testid="morph-export-png" disabled={running !== null} onClick={() => void run('png')}>PNG frames (zip)</button>
      <button type="button" data-testid="morph-export-webm" disabled={running !== null || webm === false} onClick={() => void run('webm')}
        title={webm === false ? 'This browser has no VP8 video encoder (WebCodecs): export PNG frames instead' : 'A VP8 WebM video of every frame'}>WebM video</button>
      {running && (
        <>
          <progress data-testid="morph-export-progress" max={running.total} value={running.done} />
          <span className="muted">{running.done} / {running.total}</span>
          <button type="button" data-testid="morph-export-cancel" onClick={() => abort.current?.abort()}>Cancel</button>
        </>
      )}
    </div>
  );
}
