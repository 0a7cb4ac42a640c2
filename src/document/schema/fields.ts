/**
 * A number of a record by its path (the avars' `field`): names and list positions joined by
 * dots. `scaleMax`; `points.12`, the 13th number of a list; `bank.scale`, a field of a field;
 * `keys.k3.position.1`, the y of the path key whose id is k3 (in a list of records a name
 * picks the record by id, so the path survives keys inserted before it). Anything else (a
 * missing field, text, a list) is undefined.
 */
export const FIELD_PATH = /^[A-Za-z][A-Za-z0-9]*(\.([A-Za-z][A-Za-z0-9]*|\d{1,6})){0,5}$/;

/** Where `segment` leads from `container`: the index in a list (by position or by id), or the property name. */
function step(container: unknown, segment: string): { list: true; index: number } | { list: false; name: string } | null {
  if (Array.isArray(container)) {
    if (/^\d+$/.test(segment)) return { list: true, index: Number(segment) };
    const index = container.findIndex((item: unknown) => typeof item === 'object' && item !== null && (item as { id?: unknown }).id === segment);
    return index < 0 ? null : { list: true, index };
  }
  if (typeof container !== 'object' || container === null || /^\d+$/.test(segment)) return null;
  return Object.prototype.hasOwnProperty.call(container, segment) ? { list: false, name: segment } : null;
}

function childOf(container: unknown, at: { list: true; index: number } | { list: false; name: string }): unknown {
  return at.list ? (container as unknown[])[at.index] : (container as Record<string, unknown>)[at.name];
}

export function fieldValue(record: object, field: string): number | undefined {
  let current: unknown = record;
  for (const segment of field.split('.')) {
    const at = step(current, segment);
    if (!at) return undefined;
    current = childOf(current, at);
  }
  return typeof current === 'number' ? current : undefined;
}

/** `record` with the number at `field` set to `value` (new records and lists along the path); the same record when it does not hold that number. */
export function withFieldValue<T extends object>(record: T, field: string, value: number): T {
  return withFieldValues(record, [[field, value]]);
}

/**
 * `record` with every (field, value) of `changes` set, each record and list along the paths
 * copied once however many of its numbers change (a lattice's points); the same record when
 * none changes.
 */
export function withFieldValues<T extends object>(record: T, changes: ReadonlyArray<readonly [string, number]>): T {
  // the copies made so far, by the path prefix that reaches them ('' is the record)
  const copies = new Map<string, unknown>();
  const copyOf = (source: unknown, prefix: string): unknown => {
    let copy = copies.get(prefix);
    if (copy === undefined) {
      copy = Array.isArray(source) ? source.slice() : { ...(source as object) };
      copies.set(prefix, copy);
    }
    return copy;
  };
  for (const [field, value] of changes) {
    const current = fieldValue(record, field);
    if (current === undefined || Object.is(current, value)) continue;
    const segments = field.split('.');
    let source: unknown = record;
    let target = copyOf(record, '');
    let prefix = '';
    segments.forEach((segment, i) => {
      const at = step(source, segment)!;
      if (i === segments.length - 1) {
        if (at.list) (target as unknown[])[at.index] = value;
        else (target as Record<string, unknown>)[at.name] = value;
        return;
      }
      prefix += `.${at.list ? at.index : at.name}`;
      source = childOf(source, at);
      const child = copyOf(source, prefix);
      if (at.list) (target as unknown[])[at.index] = child;
      else (target as Record<string, unknown>)[at.name] = child;
      target = child;
    });
  }
  return (copies.get('') ?? record) as T;
}
