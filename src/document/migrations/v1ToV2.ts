/** 2 added orientation keys; a version-1 project had none (its object faced along the path). */
export function v1ToV2(project: Record<string, unknown>): Record<string, unknown> {
  return { ...project, rotation: { method: 'bezier', timing: 'keys', keys: [] } };
}
