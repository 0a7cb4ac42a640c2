type Raw = Record<string, unknown>;

/**
 * 5 gives deformers, their meshes and avars their places: `meshes` is new (empty), and
 * `deformers` and `tracks`, which version 4 reserved empty, now hold records. A version-4
 * file has nothing in them, so nothing else changes.
 */
export function v4ToV5(project: Raw): Raw {
  return { ...project, meshes: project.meshes ?? {} };
}
