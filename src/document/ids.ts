/** A record's or a key's stable name: commands and selections use it, never an array position. */
export type Id = string;

/**
 * A new id `prefix` + n, n one more than the largest n among `taken`: deterministic (the
 * same edit gives the same id, so a test or a replayed edit can name it) and unique within
 * the list it is added to.
 */
export function nextId(prefix: string, taken: Iterable<{ id: Id }> | Iterable<Id>): Id {
  let largest = 0;
  for (const item of taken) {
    const id = typeof item === 'string' ? item : item.id;
    if (!id.startsWith(prefix)) continue;
    const n = Number(id.slice(prefix.length));
    if (Number.isInteger(n) && n > largest) largest = n;
  }
  return `${prefix}${largest + 1}`;
}

/** Ids prefix1 .. prefixN for N new items (a migration, a demo built in code). */
export function idsFor(prefix: string, count: number): Id[] {
  return Array.from({ length: count }, (_, i) => `${prefix}${i + 1}`);
}
