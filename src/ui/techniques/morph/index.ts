import { removeMorphLinePair } from '../../../document/index';
import { morphLayer } from '../../../preview/layers/morph';
import type { TechniqueFamily } from '../../kit/family';
import { morphFieldLabel } from './MorphKeys';
import { MorphPanel } from './MorphPanel';
import { MorphPathTool } from './MorphPathTool';
import { MORPH_FAMILY } from './PictureView';

/** Image morphing (the chapter's "Morphing"): two pictures, a mesh or feature lines, t keyed over time. */
export const morphFamily: TechniqueFamily = {
  id: MORPH_FAMILY,
  label: 'Image morph',
  panels: [{ id: 'morph', slot: 'main', title: () => 'Morph', component: MorphPanel }],
  previewLayers: [morphLayer],
  previewTools: MorphPathTool,
  previewLegend: 'the in-between at the playhead',
  previewStatus: (evaluated) => (Object.keys(evaluated.project.morphs).length ? null : 'no morph: Sample opens the fox and the owl'),
  selectionParts: ['line', 'grid-a', 'grid-b'],
  deleteSelection({ store, session }, selection) {
    if (selection.part !== 'line' || !selection.keyId) return false;
    store.apply('Remove a feature line pair', (p) => removeMorphLinePair(p, selection.recordId, selection.keyId!));
    session.select(null);
    return true;
  },
  fieldLabel: (project, target) => (target.collection === 'morphs' && project.morphs[target.recordId] ? morphFieldLabel(project.morphs[target.recordId]!, target.field) : undefined),
};
