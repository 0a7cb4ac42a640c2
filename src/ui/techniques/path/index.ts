import { removePathKey, type Project, type TrackTarget } from '../../../document/index';
import { pathLayer } from '../../../preview/layers/path';
import type { TechniqueFamily } from '../../kit/family';
import { PathPanel } from './PathPanel';
import { DRAW_TOOL } from './drawTool';
import { MoveHint, MoveTool } from './MoveTool';

/** Curves through or near key points: the path, its keys, its kind; the Move gizmo in 3D. */
export const pathFamily: TechniqueFamily = {
  id: 'path',
  label: 'Path',
  panels: [{ id: 'path', slot: 'main', title: () => 'Path', component: PathPanel }],
  previewLayers: [pathLayer],
  previewTools: MoveTool,
  previewHint: MoveHint,
  selectionParts: ['keys'],
  shortcuts: [
    { key: 'g', description: 'Move gizmo on the selected path key', run: ({ session }) => session.setTool(session.tool === 'move' ? 'none' : 'move') },
    { key: 'd', description: 'Draw tool: drag in the Top or Front view to draw the path by hand', run: ({ session }) => session.setTool(session.tool === DRAW_TOOL ? 'none' : DRAW_TOOL) },
  ],
  fieldLabel: pathFieldLabel,
  deleteSelection({ store }, selection) {
    const path = store.project.paths[selection.recordId];
    const index = path?.keys.findIndex((k) => k.id === selection.keyId) ?? -1;
    if (!path || index < 0) return false;
    store.apply(`Delete key ${index + 1}`, (p) => removePathKey(p, path.id, selection.keyId!));
    return true;
  },
};

/** A path's keyed number in words, as the key inspector names it: "key 3 x", "key 2 tension". */
function pathFieldLabel(project: Project, target: TrackTarget): string | undefined {
  const path = target.collection === 'paths' ? project.paths[target.recordId] : undefined;
  const [list, keyId, name, d] = target.field.split('.');
  const index = path && list === 'keys' ? path.keys.findIndex((k) => k.id === keyId) : -1;
  if (index < 0 || name === undefined) return undefined;
  if (name === 'position') return `key ${index + 1} ${'xyz'[Number(d)]}`;
  if (name === 'tangent') return `key ${index + 1} tangent ${'xyz'[Number(d)]}`;
  return `key ${index + 1} ${name}`;
}
