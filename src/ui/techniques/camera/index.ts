import { focusOf, type EvaluatedProject, type Project, type TrackTarget } from '../../../document/index';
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
  fieldLabel: cameraFieldLabel,
  framePoints(evaluated: EvaluatedProject) {
    const { cameraId } = focusOf(evaluated.project);
    return (cameraId ? evaluated.cameras[cameraId]?.target?.keys ?? [] : []).flatMap((k) => k.position);
  },
};

const CAMERA_FIELDS: Record<string, string> = {
  fovDeg: 'FOV', 'bank.scale': 'bank', 'bank.limitDeg': 'bank limit', 'bank.smoothing': 'bank smoothing', 'lookAt.distance': 'look ahead',
};

/** A camera's keyed number in words, as its panel names it: "FOV", "look-at x", "target key 2 y". */
function cameraFieldLabel(project: Project, target: TrackTarget): string | undefined {
  const camera = target.collection === 'cameras' ? project.cameras[target.recordId] : undefined;
  if (!camera) return undefined;
  const named = CAMERA_FIELDS[target.field];
  if (named) return named;
  const parts = target.field.split('.');
  const axis = 'xyz'[Number(parts[parts.length - 1])];
  if (parts[0] === 'up') return `up ${axis}`;
  if (parts[1] === 'point') return `look-at ${axis}`;
  const index = parts[1] === 'path' ? camera.lookAt.path.findIndex((k) => k.id === parts[2]) : -1;
  return index >= 0 ? `target key ${index + 1} ${axis}` : undefined;
}
