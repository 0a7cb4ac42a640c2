type Raw = Record<string, unknown>;

/** 6 keeps paths drawn by hand: `strokes` is new (empty); nothing else changes. */
export function v5ToV6(project: Raw): Raw {
  return { ...project, strokes: project.strokes ?? {} };
}
