import { SAMPLE_IDS, type ObjectDoc, type PathDoc, type Project, type TimingDoc } from '../../src/document/index';

/** The sample's one path, plane and camera, by their ids. */
export const P = SAMPLE_IDS.path, O = SAMPLE_IDS.object, C = SAMPLE_IDS.camera;

export const pathOf = (project: Project): PathDoc => project.paths[P]!;
export const planeOf = (project: Project): ObjectDoc => project.objects[O]!;
export const timingOf = (project: Project): TimingDoc => project.objects[O]!.timing;
/** The id of the path key at position `index` along the path. */
export const keyIdAt = (project: Project, index: number): string => pathOf(project).keys[index]!.id;

/** The project with the plane's timing replaced by edit(timing) (tests build odd timings this way). */
export function withTiming(project: Project, edit: (timing: TimingDoc) => TimingDoc): Project {
  const plane = planeOf(project);
  return { ...project, objects: { ...project.objects, [O]: { ...plane, timing: edit(plane.timing) } } };
}
/** The project with its path replaced by edit(path). */
export function withPath(project: Project, edit: (path: PathDoc) => PathDoc): Project {
  return { ...project, paths: { ...project.paths, [P]: edit(pathOf(project)) } };
}
