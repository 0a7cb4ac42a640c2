import type { TechniqueFamily } from '../../kit/family';
import { DopeSheetPanel } from './DopeSheetPanel';
import './tracks.css';

/** Keyframe tracks (avars): every keyed number of the project on one time axis, its keys moved, scaled, copied and deleted. */
export const tracksFamily: TechniqueFamily = {
  id: 'tracks',
  label: 'Keyframe tracks',
  panels: [{ id: 'dopesheet', slot: 'tab', title: (project) => `Dope sheet (${Object.keys(project.tracks).length})`, component: DopeSheetPanel }],
  previewLayers: [],
  selectionParts: [],
};
