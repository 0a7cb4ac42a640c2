import { ACROSS_TOOL, DROP_TOOL } from '../../../preview/surfacePicks';
import { surfaceLayer } from '../../../preview/layers/surface';
import type { TechniqueFamily } from '../../kit/family';
import { SurfaceHint } from './SurfaceHint';
import { SurfacePanel } from './SurfacePanel';

/** Paths on a surface: across it between two vertices, downhill from a dropped ball; either made the motion path, riding the surface. */
export const surfaceFamily: TechniqueFamily = {
  id: 'surface',
  label: 'Surface paths',
  panels: [{ id: 'surface', slot: 'tab', title: () => 'Surface', component: SurfacePanel }],
  previewLayers: [surfaceLayer],
  previewHint: SurfaceHint,
  previewLegend: 'yellow: the path found on the surface (white: where it starts, or the ball)',
  selectionParts: [],
  shortcuts: [
    { key: 'a', description: 'Path across: click two vertices of the surface', run: ({ session }) => session.setTool(session.tool === ACROSS_TOOL ? 'none' : ACROSS_TOOL) },
    { key: 'o', description: 'Drop a ball on the surface: it rolls downhill', run: ({ session }) => session.setTool(session.tool === DROP_TOOL ? 'none' : DROP_TOOL) },
  ],
};
