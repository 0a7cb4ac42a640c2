/**
 * Memoizes `compute` on its arguments: objects by identity (weakly, so a record dropped
 * from the project frees what was derived from it), numbers and strings by value. Edits
 * share every record they do not change, so evaluating a project again after an edit
 * recomputes only what depends on the records the edit touched.
 */
export function memoize<A extends unknown[], R>(compute: (...args: A) => R): (...args: A) => R {
  const root = new Map<unknown, unknown>();
  const weakRoot = new WeakMap<object, unknown>();
  const RESULT = Symbol('result');
  type Node = { weak: WeakMap<object, Node>; strong: Map<unknown, Node>; [RESULT]?: R };
  const nodeOf = (): Node => ({ weak: new WeakMap(), strong: new Map() });
  const top: Node = { weak: weakRoot as WeakMap<object, Node>, strong: root as Map<unknown, Node> };
  return (...args: A): R => {
    let node = top;
    for (const arg of args) {
      const isObject = typeof arg === 'object' && arg !== null;
      let next = isObject ? node.weak.get(arg as object) : node.strong.get(arg);
      if (!next) {
        next = nodeOf();
        if (isObject) node.weak.set(arg as object, next);
        else node.strong.set(arg, next);
      }
      node = next;
    }
    if (!(RESULT in node)) node[RESULT] = compute(...args);
    return node[RESULT] as R;
  };
}

/** A value computed the first time it is read (the readouts a panel may never show). */
export function lazy<T>(compute: () => T): () => T {
  let done = false;
  let value: T;
  return () => {
    if (!done) {
      value = compute();
      done = true;
    }
    return value;
  };
}
