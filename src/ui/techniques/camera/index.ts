import { focusOf, type EvaluatedProject } from '../../../document/index';
import { cameraLayer } from '../../../preview/layers/camera';
import { SHOT_VIEW } from '../../../preview/layers/object';
import { sceneryLayer } from '../../../preview/layers/scenery';
import type { TechniqueFamily } from '../../kit/family';
import { CameraPanel } from './CameraPanel';
import { ShotTool } from './ShotTool';
import { TargetLegend, TargetOverlay } from './TargetOverlay';

/** Camera paths: frames, up vector, center of interest, banking; the rig and the shot in 3D; export. */
export const cameraFamily: TechniqueFamily = {
  id: 'camera',
  label: 'Camera',
  panels: [{ id: 'camera', slot: 'tab', title: () => 'Camera', component: CameraPanel }],
  previewLayers: [sceneryLayer, cameraLayer],
  previewTools: ShotTool,
  viewOverlays: [{ id: 'camera-target', component: TargetOverlay, legend: TargetLegend }],
  selectionParts: [],
  shortcuts: [
    { key: 'c', description: 'The view through the camera', run: ({ session }) => session.setView({ [SHOT_VIEW]: session.view[SHOT_VIEW] !== true }) },
  ],
  framePoints(evaluated: EvaluatedProject) {
    const { cameraId } = focusOf(evaluated.project);
    return (cameraId ? evaluated.cameras[cameraId]?.target?.keys ?? [] : []).flatMap((k) => k.position);
  },
};
