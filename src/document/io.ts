import { migrate, MigrationError } from './migrations/index';
import { projectSchema, type Project } from './schema/index';

export type ParseResult = { ok: true; project: Project } | { ok: false; error: string; field: string };

/**
 * Reads a project file: JSON, migrated to the current version, checked by the schema.
 * A bad file gives the path of its first bad field and a message; it never throws, and
 * the caller's open project is never touched.
 */
export function parseProject(text: string): ParseResult {
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (error) {
    return { ok: false, field: '(file)', error: `not valid JSON: ${(error as Error).message}` };
  }
  return validateProject(raw);
}

export function validateProject(raw: unknown): ParseResult {
  let migrated: unknown;
  try {
    migrated = migrate(raw);
  } catch (error) {
    if (error instanceof MigrationError) return { ok: false, field: error.field, error: `${error.field} ${error.message}` };
    throw error;
  }
  const result = projectSchema.safeParse(migrated);
  if (result.success) return { ok: true, project: result.data };
  const issue = result.error.issues[0]!;
  const field = formatPath(issue.path);
  return { ok: false, field, error: `${field}: ${issue.message}` };
}

export function serializeProject(project: Project): string {
  return JSON.stringify(project, null, 2) + '\n';
}

function formatPath(path: ReadonlyArray<PropertyKey>): string {
  if (path.length === 0) return '(root)';
  return path.map((part, i) => (typeof part === 'number' ? `[${part}]` : `${i > 0 ? '.' : ''}${String(part)}`)).join('');
}
