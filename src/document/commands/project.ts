import type { Project } from '../schema/index';

export function setName(project: Project, name: string): Project {
  return { ...project, name: name.slice(0, 200) };
}

export function setFps(project: Project, fps: number): Project {
  return { ...project, fps: Math.round(Math.min(240, Math.max(1, fps)) * 1000) / 1000 };
}

export function setDuration(project: Project, durationSec: number): Project {
  return durationSec > 0 && Number.isFinite(durationSec) ? { ...project, durationSec } : project;
}

/** Replaces the whole project (opening a file, a demo, the sample), as one undoable step. */
export function replaceProject(_: Project, next: Project): Project {
  return next;
}
