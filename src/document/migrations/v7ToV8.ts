type Raw = Record<string, unknown>;

/**
 * 8 keeps 3D shape interpolations: a new collection `solids` (shapes given one topology by a
 * method, t and blend-shape weights), which tracks may animate. A version-7 file has none.
 */
export function v7ToV8(project: Raw): Raw {
  return { ...project, solids: project.solids ?? {} };
}
