type Raw = Record<string, unknown>;

/**
 * 7 keeps image morphs: `morphs`, reserved (always empty) since version 1, now holds them, and
 * tracks may animate a morph's numbers (its t). A version-6 file has no morphs, so nothing else
 * changes; a file that somehow holds some under 6 is left for the schema to check.
 */
export function v6ToV7(project: Raw): Raw {
  return { ...project, morphs: project.morphs ?? {} };
}
