import { useState } from 'react';
import type { EvaluatedMesh } from '../../../document/index';
import { animatedMeshGlb, animationSampleTimes, playedPositions, type MeshFrame } from '../../../preview/meshAnimationIO';
import { download, fileBase } from '../../kit/download';
import { useProjectValue } from '../../kit/editorContext';

/**
 * Export of an animated stack (keyed lattices, a mesh travelling through one) as a glTF
 * animation: the mesh sampled on every frame (fewer for a large mesh), one morph target a
 * frame, read back with three.js and played at a sampled time to check it against the engine.
 */
export function AnimationExport({ model }: { model: EvaluatedMesh }) {
  const durationSec = useProjectValue((p) => p.durationSec);
  const fps = useProjectValue((p) => p.fps);
  const [check, setCheck] = useState<{ ok: boolean; text: string } | null>(null);
  if (!model.animated) return null;
  const run = async () => {
    try {
      const times = animationSampleTimes(durationSec, fps, model.vertexCount);
      const frames: MeshFrame[] = times.map((timeSec) => {
        const shape = model.deformedAt(timeSec);
        return { timeSec, positions: shape.positions.slice(), normals: shape.normals.slice() };
      });
      const glb = await animatedMeshGlb(frames, model.base.indices, model.mesh.name);
      download(glb, `${fileBase(model.mesh.name, 'mesh')}.animated.glb`, 'model/gltf-binary');
      const probe = frames[Math.floor(frames.length / 2)]!;
      const played = await playedPositions(glb, probe.timeSec);
      let off = 0;
      for (let i = 0; i < probe.positions.length; i++) off = Math.max(off, Math.abs(played[i]! - probe.positions[i]!));
      const ok = played.length === probe.positions.length && off < 1e-3;
      setCheck({
        ok,
        text: `${frames.length} frames of ${model.vertexCount.toLocaleString('en-US')} vertices (${(glb.byteLength / 1e6).toFixed(1)} MB); three.js plays it at ${probe.timeSec.toFixed(2)} s ${ok ? 'as' : 'unlike'} the engine (largest difference ${off.toExponential(1)}, float32 in the file).`,
      });
    } catch (error) {
      setCheck({ ok: false, text: `The animation export failed: ${(error as Error).message}` });
    }
  };
  return (
    <div className="animation-export">
      <button type="button" data-testid="export-mesh-animation" onClick={() => void run()}
        title="The whole shot as a glTF animation (.glb): a morph target a frame, for three.js, Blender or a game engine">Export animation (.glb)</button>
      {check && <span className={check.ok ? 'check-ok' : 'error'} role="status" data-testid="mesh-animation-check"> {check.text}</span>}
    </div>
  );
}
