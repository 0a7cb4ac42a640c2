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
  return { ok: false, field, error: `${field}: ${describeIssue(issue, migrated)}` };
}

/** What a JSON value is, in a word a person reads: "text", "a list", "nothing". */
function kindOf(value: unknown): string {
  if (value === undefined) return 'missing';
  if (value === null) return 'null';
  if (typeof value === 'string') return 'text';
  if (Array.isArray(value)) return 'a list';
  if (typeof value === 'object') return 'an object';
  return typeof value === 'number' ? 'a number' : `${typeof value}`;
}

/** The value at `path` in `root`, or undefined. */
function at(root: unknown, path: ReadonlyArray<PropertyKey>): unknown {
  let value = root;
  for (const part of path) value = value !== null && typeof value === 'object' ? (value as Record<PropertyKey, unknown>)[part] : undefined;
  return value;
}

/**
 * The schema's complaint in words: a wrong type says what was wanted and what is there
 * ("must be a number, not text"); other messages are the schema's own, written for people.
 */
function describeIssue(issue: { code: string; path: PropertyKey[]; message: string; expected?: unknown }, root: unknown): string {
  if (issue.code === 'invalid_type' && typeof issue.expected === 'string') {
    const wanted: Record<string, string> = { number: 'a number', string: 'text', boolean: 'true or false', array: 'a list', object: 'an object', tuple: 'a list' };
    const found = kindOf(at(root, issue.path));
    return found === 'missing' ? `is missing (it must be ${wanted[issue.expected] ?? issue.expected})` : `must be ${wanted[issue.expected] ?? issue.expected}, not ${found}`;
  }
  return issue.message;
}

export function serializeProject(project: Project): string {
  return JSON.stringify(project, null, 2) + '\n';
}

function formatPath(path: ReadonlyArray<PropertyKey>): string {
  if (path.length === 0) return '(root)';
  return path.map((part, i) => (typeof part === 'number' ? `[${part}]` : `${i > 0 ? '.' : ''}${String(part)}`)).join('');
}
