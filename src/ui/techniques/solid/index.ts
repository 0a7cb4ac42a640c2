import { solidLayer } from '../../../preview/layers/solid';
import type { TechniqueFamily } from '../../kit/family';
import { SolidPanel } from './SolidPanel';

/** 3D shape interpolation (the chapter's "Object Interpolation"): blend shapes, radial rays, axial slices, the sphere merge, recursive sheets. */
export const solidFamily: TechniqueFamily = {
  id: 'solid',
  label: '3D shape interpolation',
  panels: [{ id: 'solid', slot: 'main', title: () => 'Shape', component: SolidPanel }],
  previewLayers: [solidLayer],
  previewLegend: 'the in-between at the playhead, the originals beside it (three or more: in a row below, the keys either side of t warmer); with correspondence: rays, slices, the merge on a sphere above, new vertices in orange',
  previewStatus: (evaluated) => (Object.keys(evaluated.project.solids).length ? null : 'no shape interpolation: Sample opens the blob and the cube'),
  selectionParts: [],
  fieldLabel: (project, target) => (target.collection === 'solids' && project.solids[target.recordId] ? `${project.solids[target.recordId]!.name} ${target.field}` : undefined),
};
