import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
// the package's own name, as README.md shows it
import { evaluateProject, parseProject } from 'inbetween/document';

describe('document (README example)', () => {
  describe('inbetween/document', () => {
    it('loads a project file in Node and samples it, as README.md shows', () => {
      const result = parseProject(readFileSync(new URL('../../public/samples/sample-flight.inbetween.json', import.meta.url), 'utf8'));
      if (!result.ok) throw new Error(result.error);            // the first bad field, in words
      const scene = evaluateProject(result.project);
      const { objects, cameras } = scene.sampleAt(1.5);           // every object and camera at 1.5 s
      expect(objects.plane!.position).toHaveLength(3);
      expect(objects.plane!.orientation).toHaveLength(4);
      expect(cameras.camera!.pose).toHaveLength(16);
      // the plane is on its path: its position is the path's motion at 1.5 s
      const motion = scene.objects.plane!.motion.motion!;
      expect(objects.plane!.position).toEqual(Array.from(motion.positionAt(1.5)));
    });
  });
});
