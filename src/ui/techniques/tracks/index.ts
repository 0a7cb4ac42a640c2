import { lanesOf } from '../../../document/index';
import type { TechniqueFamily } from '../../kit/family';
import { DopeSheetPanel } from './DopeSheetPanel';
import { GraphEditorPanel } from './GraphEditorPanel';

/** Keyframe tracks (avars): every keyed number, orientation key and key outline of the project on one time axis (the dope sheet), the numbers as value curves too (the graph editor). */
export const tracksFamily: TechniqueFamily = {
  id: 'tracks',
  label: 'Keyframe tracks',
  panels: [
    { id: 'dopesheet', slot: 'tab', title: (project) => `Dope sheet (${lanesOf(project).length})`, component: DopeSheetPanel },
    { id: 'graph', slot: 'tab', title: () => 'Graph editor', component: GraphEditorPanel },
  ],
  previewLayers: [],
  selectionParts: [],
};
