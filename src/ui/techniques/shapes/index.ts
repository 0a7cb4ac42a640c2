import { shapeLayer } from '../../../preview/layers/shape';
import type { TechniqueFamily } from '../../kit/family';
import { OUTLINE_TOOL, ShapePanel } from './ShapePanel';

/** 2D shapes keyed as outlines (curve-to-curve keys): drawn at key times, in-betweens by arc-length correspondence. */
export const shapesFamily: TechniqueFamily = {
  id: 'shapes',
  label: 'Shape keys',
  panels: [{ id: 'shapes', slot: 'main', title: () => 'Shape keys', component: ShapePanel }],
  previewLayers: [shapeLayer],
  previewLegend: 'white: the outline now; orange: the key outlines',
  previewStatus: (evaluated) => (Object.values(evaluated.project.shapes).some((s) => s.keys.length >= 2) ? null : 'a shape needs two key outlines to change'),
  selectionParts: [],
  shortcuts: [
    { key: 'd', description: 'Draw outline: drag in the shape view to key an outline at the playhead', run: ({ session }) => session.setTool(session.tool === OUTLINE_TOOL ? 'none' : OUTLINE_TOOL) },
  ],
};
