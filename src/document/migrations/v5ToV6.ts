type Raw = Record<string, unknown>;

/** 6 keeps paths drawn by hand and 2D shapes keyed as outlines: `strokes` and `shapes` are new (empty); nothing else changes. */
export function v5ToV6(project: Raw): Raw {
  return { ...project, strokes: project.strokes ?? {}, shapes: project.shapes ?? {} };
}
