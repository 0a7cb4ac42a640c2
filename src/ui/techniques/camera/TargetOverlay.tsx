import { useMemo, type PointerEvent } from 'react';
import { moveCameraTarget } from '../../../document/index';
import { useEditor, useEvaluatedValue, useFocus } from '../../kit/editorContext';
import { formatNumber } from '../../kit/format';
import type { OrthoOverlayProps } from '../../kit/orthoOverlay';
import { withViewCoordinates, worldToPx, verticalAxis } from '../../kit/orthoView';
import { svgPolylineOf } from '../../kit/svgPath';

/**
 * What the camera looks at, in the path's Top and Front views: the look-at point, or the
 * keys of the target's path (with that path dashed), as cyan diamonds to drag; one drag is
 * one undo step, Escape puts it back.
 */
export function TargetOverlay({ view, axes, toWorld, startDrag }: OrthoOverlayProps) {
  const { store } = useEditor();
  const { cameraId } = useFocus();
  // the target only (kept while its record is): a path key's drag does not draw it again
  const target = useEvaluatedValue((evaluated) => (cameraId ? evaluated.cameras[cameraId]?.target ?? null : null));
  const line = target?.line ?? null;
  const d = useMemo(() => (line ? svgPolylineOf(line, (points, o) => worldToPx(view, points, o)) : ''), [line, view]);
  if (!cameraId || !target) return null;
  const a = verticalAxis(axes);
  const onDown = (event: PointerEvent, keyId: string | null, index: number) => {
    if (event.button !== 0) return;
    event.stopPropagation();
    const [wx, wy] = toWorld(event);
    const p = target.keys[index]!.position;
    const offset = [p[0] - wx, p[a] - wy];
    startDrag(event, target.kind === 'point' ? 'Move the look-at point' : `Move target key ${index + 1}`, (move) => {
      const look = store.project.cameras[cameraId]?.lookAt;
      const now = !look ? null : keyId === null ? look.point : look.path.find((k) => k.id === keyId)?.position;
      if (!now) return;
      const [mx, my] = toWorld(move);
      const position = withViewCoordinates(axes, now, mx + offset[0]!, my + offset[1]!);
      store.updateGesture((project) => moveCameraTarget(project, cameraId, keyId, position));
    });
  };
  return (
    <g className="camera-target">
      {d && <path className="target-line" d={d} />}
      {target.keys.map(({ id, position }, i) => {
        const [x, y] = worldToPx(view, position);
        const name = target.kind === 'point' ? 'Camera looks at' : `Camera target key ${i + 1}`;
        return (
          <g key={id ?? 'point'}>
            <path d={`M${x},${y - 7}L${x + 7},${y}L${x},${y + 7}L${x - 7},${y}Z`} data-testid={`target-${axes}-${i}`} onPointerDown={(e) => onDown(e, id, i)}>
              <title>{`${name}: (${position.map((c) => formatNumber(c, 2)).join(', ')}); drag to move`}</title>
            </path>
            {target.kind === 'path' && <text x={x + 9} y={y + 14}>{`t${i + 1}`}</text>}
          </g>
        );
      })}
    </g>
  );
}

/** The legend line for the target, when there is one. */
export function TargetLegend() {
  const { cameraId } = useFocus();
  const kind = useEvaluatedValue((evaluated) => (cameraId ? evaluated.cameras[cameraId]?.target?.kind ?? null : null));
  if (!kind) return null;
  return <span><i className="swatch target-swatch" /> {kind === 'point' ? 'what the camera looks at' : 'the camera\'s target path'} (drag it)</span>;
}
