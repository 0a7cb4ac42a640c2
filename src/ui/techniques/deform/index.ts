import { removeDeformer } from '../../../document/index';
import { latticeLayer } from '../../../preview/layers/lattice';
import { meshLayer } from '../../../preview/layers/mesh';
import type { TechniqueFamily } from '../../kit/family';
import { Deform2DPanel } from './Deform2DPanel';
import { DeformPanel } from './DeformPanel';
import { deformerFieldLabel } from './fields';
import { FfdGpuTool } from './FfdGpuTool';
import { ProfilePanel } from './ProfilePanel';
import { WarpHint } from './WarpHint';

/** Deformers on a mesh: the stack, its values and keys; the deformed mesh, regions and the warp's pull in 3D. */
export const deformFamily: TechniqueFamily = {
  id: 'deform',
  label: 'Deform',
  panels: [
    { id: 'deform', slot: 'main', title: () => 'Deform', component: DeformPanel },
    { id: 'profiles', slot: 'tab', title: () => 'Profiles', component: ProfilePanel },
    { id: 'plane', slot: 'tab', title: () => '2D view', component: Deform2DPanel },
  ],
  previewLayers: [meshLayer, latticeLayer],
  previewHint: WarpHint,
  previewTools: FfdGpuTool,
  previewLegend: 'orange: the selected deformer (drag its arrows; lattice points: click, Shift+click, B)',
  selectionParts: ['deformers'],
  fieldLabel: deformerFieldLabel,
  shortcuts: [
    { key: 'w', description: 'Warp tool: pick the seed vertex and pull it', run: ({ session }) => session.setTool(session.tool === 'warp' ? 'none' : 'warp') },
  ],
  deleteSelection({ store, session }, selection) {
    const deformer = store.project.deformers[selection.recordId];
    if (!deformer) return false;
    store.apply(`Remove ${deformer.name}`, (p) => removeDeformer(p, deformer.id));
    session.select(null);
    return true;
  },
};
