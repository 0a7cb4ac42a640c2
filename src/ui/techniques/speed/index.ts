import { focusOf, removeTimingKey, type TimingKeyList } from '../../../document/index';
import { frameDotsLayer } from '../../../preview/layers/frameDots';
import type { TechniqueFamily } from '../../kit/family';
import { describeCurveProblem, describeTimingProblem } from '../../kit/messages';
import { DistanceTimePanel } from './DistanceTimePanel';

/** Motion along the path: ease presets, distance-time and velocity-time curves; a dot on every frame in 3D. */
export const speedFamily: TechniqueFamily = {
  id: 'speed',
  label: 'Speed along the path',
  panels: [{ id: 'speed', slot: 'tab', title: () => 'Speed along the path', component: DistanceTimePanel }],
  previewLayers: [frameDotsLayer],
  // only where something flies (a mesh's lattices have no plane)
  previewLegend: (evaluated) => (focusOf(evaluated.project).objectId ? 'green dots: the plane on every frame' : null),
  previewStatus(evaluated) {
    const { objectId } = focusOf(evaluated.project);
    // a project with nothing to fly (a mesh and its lattices) is not missing a path
    if (!objectId) return null;
    const object = evaluated.objects[objectId];
    if (object?.motion.motion) return null;
    return object?.path?.error ? describeCurveProblem(object.path.path, object.path.error)
      : object?.motion.easeError ? describeTimingProblem(object.motion.easeError) : 'no path';
  },
  selectionParts: ['distanceKeys', 'velocityKeys'],
  deleteSelection({ store, session, notify }, selection) {
    const list = selection.part as TimingKeyList;
    const timing = store.project.objects[selection.recordId]?.timing;
    // a speed key is only deleted while its curve is the one on show
    if (!timing || timing.mode !== (list === 'distanceKeys' ? 'distance-time' : 'velocity-time') || session.view['shell.tab'] !== 'speed') return false;
    const keys = timing[list];
    const index = keys.findIndex((k) => k.id === selection.keyId);
    if (index < 0) return false;
    if (index === 0 || index === keys.length - 1) {
      notify({ kind: 'info', text: 'The first and last keys of a speed curve stay: they pin the start and the end.' });
      return false;
    }
    store.apply('Delete speed key', (p) => removeTimingKey(p, selection.recordId, list, selection.keyId!));
    return true;
  },
};
