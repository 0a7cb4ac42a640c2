import { PROJECT_VERSION } from '../schema/project';
import { v1ToV2 } from './v1ToV2';
import { v2ToV3 } from './v2ToV3';
import { v3ToV4 } from './v3ToV4';
import { v4ToV5 } from './v4ToV5';
import { v5ToV6 } from './v5ToV6';
import { v6ToV7 } from './v6ToV7';
import { v7ToV8 } from './v7ToV8';

export { V3_IDS } from './v3ToV4';

/**
 * One step per version: MIGRATIONS[v] turns a version-v project into version v + 1. A
 * change to the schema adds a step here and bumps PROJECT_VERSION, and old files keep
 * opening.
 */
const MIGRATIONS: Record<number, (project: Record<string, unknown>) => Record<string, unknown>> = {
  1: v1ToV2,
  2: v2ToV3,
  3: v3ToV4,
  4: v4ToV5,
  5: v5ToV6,
  6: v6ToV7,
  7: v7ToV8,
};

export class MigrationError extends Error {
  constructor(readonly field: string, message: string) {
    super(message);
    this.name = 'MigrationError';
  }
}

/** Brings raw parsed JSON up to PROJECT_VERSION, or says why it cannot. */
export function migrate(raw: unknown): unknown {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) {
    throw new MigrationError('(root)', 'is not a project: expected a JSON object');
  }
  let project = raw as Record<string, unknown>;
  const version = project.version;
  if (version === undefined) {
    throw new MigrationError('version', 'is missing: this JSON is not an inbetween project (a project file starts with "version" and "name")');
  }
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 1) {
    throw new MigrationError('version', `must be a whole number from 1, got ${JSON.stringify(version)}`);
  }
  if (version > PROJECT_VERSION) {
    throw new MigrationError('version', `is ${version}, newer than this editor (${PROJECT_VERSION}); open it in a newer inbetween`);
  }
  for (let v = version; v < PROJECT_VERSION; v++) {
    const step = MIGRATIONS[v];
    if (!step) throw new MigrationError('version', `has no migration from ${v} to ${v + 1}`);
    project = { ...step(project), version: v + 1 };
  }
  return project;
}
