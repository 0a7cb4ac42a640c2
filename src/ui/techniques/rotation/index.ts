import { evaluateProject, focusOf, removeRotationKey } from '../../../document/index';
import { objectLayer } from '../../../preview/layers/object';
import type { TechniqueFamily } from '../../kit/family';
import { keyOrientationAtPlayhead, RotationPanel } from './RotationPanel';
import { RotateTool } from './RotateTool';

/** Orientation keys with quaternions: the plane turned by them in 3D, the rotate gizmo, the sphere view. */
export const rotationFamily: TechniqueFamily = {
  id: 'rotation',
  label: 'Rotation',
  panels: [{
    id: 'rotation', slot: 'tab', component: RotationPanel,
    title: (project) => {
      const { objectId } = focusOf(project);
      const count = objectId ? project.objects[objectId]?.rotation.keys.length ?? 0 : 0;
      return `Rotation (${count} ${count === 1 ? 'key' : 'keys'})`;
    },
  }],
  previewLayers: [objectLayer],
  previewTools: RotateTool,
  selectionParts: ['keys'],
  shortcuts: [
    { key: 'r', description: 'Rotation gizmo on the plane (keys its orientation)', run: ({ session }) => session.setTool(session.tool === 'rotate' ? 'none' : 'rotate') },
    {
      key: 'i', description: 'Key the orientation at the playhead',
      run: (editor) => {
        const { objectId } = focusOf(editor.store.project);
        if (!objectId) return;
        const object = evaluateProject(editor.store.project).objects[objectId];
        keyOrientationAtPlayhead(editor, objectId, object?.orientationAt(editor.session.playback.timeSec) ?? null);
      },
    },
  ],
  deleteSelection({ store }, selection) {
    const keys = store.project.objects[selection.recordId]?.rotation.keys;
    const index = keys?.findIndex((k) => k.id === selection.keyId) ?? -1;
    if (index < 0) return false;
    store.apply(`Delete orientation key ${index + 1}`, (p) => removeRotationKey(p, selection.recordId, selection.keyId!));
    return true;
  },
};
