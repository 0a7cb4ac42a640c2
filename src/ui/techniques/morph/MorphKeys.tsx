import {
  keyMorphFeatures, morphFeatureKeyTimes, stopAnimatingMorphFeatures, TRACK_KEY_MERGE_SEC, unkeyMorphFeatures, type MorphDoc, type MorphFeatures,
} from '../../../document/index';
import { useEditor, usePlayhead, useProject } from '../../kit/editorContext';
import { formatNumber } from '../../kit/format';
import { KeyDiamond } from '../../kit/KeyButton';

/**
 * The key of a morph's whole grid (both pictures') or of all its feature lines at the playhead:
 * grid sequences, the chapter's "By specifying grid sequences for both the source and the
 * destination images, animations can be generated". Drawn as the KeyButton is (hollow: not
 * keyed; half: keyed at other times; filled: a key here). A click keys the grid at the playhead
 * or takes the key there away; Shift+click stops animating it (the grid keeps how it is now).
 * Once keyed, a drag of a point keys the grid where the playhead is. Beside it, the frames keyed.
 */
export function MorphFeatureKeys({ morph, features }: { morph: MorphDoc; features: MorphFeatures }) {
  const { store, notify } = useEditor();
  const project = useProject();
  const playhead = usePlayhead();
  const times = morphFeatureKeyTimes(project, morph.id, features);
  const here = times.some((t) => Math.abs(t - playhead) <= TRACK_KEY_MERGE_SEC);
  const state = here ? 'key' : times.length ? 'animated' : 'static';
  const what = features === 'grid' ? 'the grid' : 'the lines';
  const frame = (t: number) => formatNumber(t * project.fps, 1);
  const title = state === 'key'
    ? `${what} has a key at frame ${frame(playhead)}: click to remove it; Shift+click stops animating ${what}`
    : state === 'animated'
      ? `${what} is keyed at ${times.length} ${times.length === 1 ? 'time' : 'times'}: click to key it at frame ${frame(playhead)} (drags then key it there too); Shift+click stops animating it`
      : `Key ${what} at frame ${frame(playhead)}: key it at other frames too and the morph follows the curve through the keyed ${features === 'grid' ? 'grids' : 'lines'}`;
  const onClick = (shift: boolean) => {
    if (shift && times.length) {
      store.apply(`Stop animating ${what}`, (p) => stopAnimatingMorphFeatures(p, morph.id, features, playhead));
    } else if (here) {
      store.apply(`Remove the key of ${what} at frame ${frame(playhead)}`, (p) => unkeyMorphFeatures(p, morph.id, features, playhead));
    } else {
      const next = keyMorphFeatures(store.project, morph.id, features, playhead);
      if (next === store.project) {
        notify({ kind: 'error', text: `${what} was not keyed at frame ${frame(playhead)}: the curve between its keys crosses a point over its neighbour there. Move a point or key another frame.` });
        return;
      }
      store.apply(`Key ${what} at frame ${frame(playhead)}`, () => next);
    }
  };
  return (
    <span className="morph-keys">
      <button type="button" className={`key-button ${state}`} title={title} aria-label={title} data-testid={`morph-key-${features}`} data-state={state}
        onClick={(event) => onClick(event.shiftKey)}>
        <KeyDiamond state={state} />
      </button>
      <span className="muted" data-testid={`morph-key-${features}-times`}>
        {times.length ? `${features} keyed at frame${times.length > 1 ? 's' : ''} ${times.map(frame).join(', ')}` : `key ${features}`}
      </span>
    </span>
  );
}

/**
 * A morph's keyed number in words (the dope sheet's and graph editor's rows): a grid point's
 * coordinate, a line end's, or the field itself.
 */
export function morphFieldLabel(m: MorphDoc, field: string): string {
  const grid = /^grid([AB])\.(\d+)$/.exec(field);
  if (grid) {
    const n = Number(grid[2]), k = n >> 1;
    return `${m.name}: ${grid[1]} point (${k % (m.cols + 1)}, ${Math.floor(k / (m.cols + 1))}) ${n % 2 ? 'y' : 'x'}`;
  }
  const line = /^lines\.([^.]+)\.([ab])\.([01])\.([01])$/.exec(field);
  if (line) {
    const index = m.lines.findIndex((l) => l.id === line[1]);
    return `${m.name}: line ${index + 1} on ${line[2]!.toUpperCase()} ${line[3] === '0' ? 'start' : 'end'} ${line[4] === '0' ? 'x' : 'y'}`;
  }
  return `${m.name} ${field}`;
}
