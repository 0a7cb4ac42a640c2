/**
 * A number field of a record by name: `scaleMax`, or `points.12` for the 13th number of a
 * list (the avars' `field`). Anything else (a missing field, text, a list) is undefined.
 */
export function fieldValue(record: object, field: string): number | undefined {
  const [name, index] = field.split('.') as [string, string | undefined];
  const value = (record as Record<string, unknown>)[name];
  if (index === undefined) return typeof value === 'number' ? value : undefined;
  if (!Array.isArray(value)) return undefined;
  const item: unknown = value[Number(index)];
  return typeof item === 'number' ? item : undefined;
}

/** `record` with the number at `field` set to `value` (a new record, and a new list for `name.i`); the same record when it does not hold that number. */
export function withFieldValue<T extends object>(record: T, field: string, value: number): T {
  const current = fieldValue(record, field);
  if (current === undefined || Object.is(current, value)) return record;
  const [name, index] = field.split('.') as [string, string | undefined];
  const source = record as Record<string, unknown>;
  if (index === undefined) return { ...record, [name]: value };
  const list = (source[name] as unknown[]).slice();
  list[Number(index)] = value;
  return { ...record, [name]: list };
}

/** `record` with every (field, value) of `changes` set (each list copied once); the same record when none changes. */
export function withFieldValues<T extends object>(record: T, changes: ReadonlyArray<readonly [string, number]>): T {
  const source = record as Record<string, unknown>;
  const copies = new Map<string, unknown[]>();
  let next: Record<string, unknown> | null = null;
  for (const [field, value] of changes) {
    const current = fieldValue(record, field);
    if (current === undefined || Object.is(current, value)) continue;
    next ??= { ...source };
    const [name, index] = field.split('.') as [string, string | undefined];
    if (index === undefined) {
      next[name] = value;
      continue;
    }
    let list = copies.get(name);
    if (!list) copies.set(name, (list = (source[name] as unknown[]).slice()));
    list[Number(index)] = value;
    next[name] = list;
  }
  return (next ?? record) as T;
}
