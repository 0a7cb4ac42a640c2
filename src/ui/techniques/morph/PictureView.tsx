import { useEffect, useRef, useState, type DragEvent, type PointerEvent } from 'react';
import {
  addMorphLinePair, moveMorphGridPointAt, moveMorphLineEndAt, type MorphDoc, type MorphSide,
} from '../../../document/index';
import { gridSurface, SUB } from '../../../preview/morphGl';
import { pictureUrl } from '../../../preview/morphPictures';
import { useEditor, usePlayhead, useSession } from '../../kit/editorContext';
import { useGestureDrag } from '../../kit/useGestureDrag';
import { drawInfluence, lineHue } from './influence';

/** The family's id (its selections' `family`). */
export const MORPH_FAMILY = 'morph';
type Segment = MorphDoc['lines'][number]['a'];

/** A line drawn on one side that waits for its partner on the other. */
export interface PendingLine { side: MorphSide; segment: Segment }

interface Props {
  /** The morph as it is at the playhead (its keyed grids and lines applied). */
  morph: MorphDoc;
  side: MorphSide;
  /** The view's width in CSS pixels (the picture keeps its proportions). */
  width: number;
  pending: PendingLine | null;
  setPending(p: PendingLine | null): void;
  showField: boolean;
  onFile(file: File, side: MorphSide): void;
}

/** The grid's lines as SVG paths: each row and column of the Catmull-Rom surface, SUB steps a cell. */
function gridPaths(morph: MorphDoc, grid: readonly number[], scale: number): string {
  const s = gridSurface(grid, morph.cols, morph.rows), W = SUB * morph.cols + 1, H = SUB * morph.rows + 1;
  const at = (I: number, J: number) => `${(s[2 * (J * W + I)]! * scale).toFixed(1)} ${(s[2 * (J * W + I) + 1]! * scale).toFixed(1)}`;
  let d = '';
  for (let j = 0; j <= morph.rows; j++) for (let I = 0; I < W; I++) d += `${I ? 'L' : 'M'}${at(I, j * SUB)}`;
  for (let i = 0; i <= morph.cols; i++) for (let J = 0; J < H; J++) d += `${J ? 'L' : 'M'}${at(i * SUB, J)}`;
  return d;
}

/**
 * One of the two pictures with what the morph has on it: the mesh's grid (Catmull-Rom curves
 * through its points, each point dragged; the border ones along their border) or the feature
 * lines (a drag on the picture draws a line, then its partner on the other picture; a line
 * is selected by a click, its ends dragged). Where the grids or lines are keyed over time, a
 * drag keys them at the playhead. A picture file dropped on it opens as that picture.
 */
export function PictureView({ morph, side, width, pending, setPending, showField, onFile }: Props) {
  const { store, session, notify } = useEditor();
  const selection = useSession().selection;
  const drag = useGestureDrag(store);
  const playhead = usePlayhead();
  const [live, setLive] = useState<Segment | null>(null);
  const [dropping, setDropping] = useState(false);
  const field = useRef<HTMLCanvasElement>(null);
  const scale = width / morph.width, height = morph.height * scale;
  const grid = side === 'a' ? morph.gridA : morph.gridB;
  const selectedLine = selection?.family === MORPH_FAMILY && selection.part === 'line' ? selection.keyId : null;
  const label = side === 'a' ? 'A' : 'B';

  useEffect(() => {
    if (showField && morph.mode === 'features' && field.current) drawInfluence(field.current, morph, side, selectedLine);
  }, [showField, morph, side, selectedLine]);

  const toPicture = (e: PointerEvent): [number, number] => {
    const r = (e.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    const x = (e.clientX - r.left) / scale, y = (e.clientY - r.top) / scale;
    return [Math.min(morph.width, Math.max(0, x)), Math.min(morph.height, Math.max(0, y))];
  };

  const onPointPress = (e: PointerEvent, i: number, j: number) => {
    if (e.button !== 0) return;
    e.stopPropagation();
    session.select({ family: MORPH_FAMILY, recordId: morph.id, part: `grid-${side}`, keyId: null, items: [j * (morph.cols + 1) + i] });
    drag.start(e, `Move a grid point on ${label}`, (ev) => {
      const [x, y] = toPicture(ev);
      store.updateGesture((p) => moveMorphGridPointAt(p, morph.id, side, i, j, x, y, playhead));
    });
  };

  const onEndPress = (e: PointerEvent, lineId: string, end: 0 | 1) => {
    if (e.button !== 0) return;
    e.stopPropagation();
    session.select({ family: MORPH_FAMILY, recordId: morph.id, part: 'line', keyId: lineId });
    drag.start(e, `Move a line end on ${label}`, (ev) => {
      const point = toPicture(ev);
      store.updateGesture((p) => moveMorphLineEndAt(p, morph.id, lineId, side, end, point, playhead));
    });
  };

  const onLinePress = (e: PointerEvent, lineId: string) => {
    e.stopPropagation();
    session.select({ family: MORPH_FAMILY, recordId: morph.id, part: 'line', keyId: lineId });
  };

  // a drag on the picture itself draws a feature line
  const onBackgroundPress = (e: PointerEvent) => {
    if (e.button !== 0 || morph.mode !== 'features') return;
    if (pending && pending.side === side) setPending(null);
    const start = toPicture(e);
    let segment: Segment = [start, start];
    setLive(segment);
    drag.start(e, null, (ev) => {
      segment = [start, toPicture(ev)];
      setLive(segment);
    }, (cancelled) => {
      setLive(null);
      if (cancelled || Math.hypot(segment[1][0] - segment[0][0], segment[1][1] - segment[0][1]) < 3) return;
      const other = pending && pending.side !== side ? pending : null;
      if (!other) { setPending({ side, segment }); session.select(null); return; }
      const [a, b] = side === 'a' ? [segment, other.segment] : [other.segment, segment];
      const result = addMorphLinePair(store.project, morph.id, a, b);
      setPending(null);
      if ('refusal' in result) { notify({ kind: 'error', text: `The line pair was not added: ${result.refusal}.` }); return; }
      store.apply('Add a feature line pair', () => result.project);
      session.select({ family: MORPH_FAMILY, recordId: morph.id, part: 'line', keyId: result.lineId! });
    });
  };

  const onDrop = (e: DragEvent) => {
    e.preventDefault();
    setDropping(false);
    const file = e.dataTransfer.files[0];
    if (file) onFile(file, side);
  };

  const px = (p: readonly [number, number]) => [p[0] * scale, p[1] * scale] as const;
  const arrow = (s: Segment, className: string, key?: string, onDown?: (e: PointerEvent) => void, n?: number) => {
    const [x0, y0] = px(s[0]), [x1, y1] = px(s[1]);
    // with the field shown, each line in its field's hue
    const hue = showField && n !== undefined && !className.includes('selected') ? { stroke: `hsl(${lineHue(n - 1)} 100% 55%)` } : undefined;
    return (
      <g key={key} className={className} onPointerDown={onDown} style={hue}>
        <line x1={x0} y1={y0} x2={x1} y2={y1} className="hit" />
        <line x1={x0} y1={y0} x2={x1} y2={y1} markerEnd="url(#morph-arrow)" style={hue} />
        {n !== undefined && <text x={x0 + 6} y={y0 - 6}>{n}</text>}
      </g>
    );
  };

  return (
    <figure className={`morph-picture${dropping ? ' dropping' : ''}`} data-testid={`morph-view-${side}`}
      onDragOver={(e) => { e.preventDefault(); setDropping(true); }} onDragLeave={() => setDropping(false)} onDrop={onDrop}>
      <figcaption>{label} · {side === 'a' ? 't = 0' : 't = 1'}</figcaption>
      <div className="morph-stage" style={{ width, height }}>
        <img src={pictureUrl(side === 'a' ? morph.imageA : morph.imageB)} width={width} height={height} alt={`Picture ${label}`} draggable={false} />
        {showField && morph.mode === 'features' && <canvas ref={field} className="morph-field" data-testid={`morph-field-${side}`} style={{ width, height }} />}
        <svg width={width} height={height} data-testid={`morph-svg-${side}`} onPointerDown={onBackgroundPress} {...drag.handlers}
          className={morph.mode === 'features' ? 'drawing' : undefined}>
          <defs><marker id="morph-arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0 0L10 5L0 10z" /></marker></defs>
          {morph.mode === 'mesh' && (
            <>
              <path className="morph-grid" d={gridPaths(morph, grid, scale)} />
              {Array.from({ length: (morph.cols + 1) * (morph.rows + 1) }, (_, k) => {
                const i = k % (morph.cols + 1), j = Math.floor(k / (morph.cols + 1));
                const [x, y] = px([grid[2 * k]!, grid[2 * k + 1]!]);
                const border = i === 0 || j === 0 || i === morph.cols || j === morph.rows;
                const selected = selection?.family === MORPH_FAMILY && selection.part === `grid-${side}` && selection.items?.[0] === k;
                return <circle key={k} cx={x} cy={y} r={border ? 4 : 5} className={`morph-point${border ? ' border' : ''}${selected ? ' selected' : ''}`}
                  data-testid={`morph-point-${side}-${i}-${j}`} onPointerDown={(e) => onPointPress(e, i, j)} />;
              })}
            </>
          )}
          {morph.mode === 'features' && morph.lines.map((l, n) => {
            const s = l[side], selected = l.id === selectedLine;
            return (
              <g key={l.id} data-testid={`morph-line-${side}-${n}`}>
                {arrow(s, `morph-line${selected ? ' selected' : ''}`, undefined, (e) => onLinePress(e, l.id), n + 1)}
                {([0, 1] as const).map((end) => {
                  const [x, y] = px(s[end]);
                  return <circle key={end} cx={x} cy={y} r={selected ? 6 : 4} className={`morph-end${selected ? ' selected' : ''}`}
                    data-testid={`morph-end-${side}-${n}-${end}`} onPointerDown={(e) => onEndPress(e, l.id, end)} />;
                })}
              </g>
            );
          })}
          {pending?.side === side && arrow(pending.segment, 'morph-line pending')}
          {live && arrow(live, 'morph-line live')}
        </svg>
      </div>
    </figure>
  );
}
