import { useCallback, useRef } from 'react';

/**
 * A function that stays the same across renders and calls the latest `fn` given: for a
 * memoized child that should not be drawn again only because its parent made a new
 * closure (the child still calls what the parent's last render meant). The pattern
 * PathView's key handler already uses, as a hook.
 */
export function useLatest<A extends unknown[], R>(fn: (...args: A) => R): (...args: A) => R;
export function useLatest<A extends unknown[], R>(fn: ((...args: A) => R) | undefined): ((...args: A) => R) | undefined;
export function useLatest<A extends unknown[], R>(fn: ((...args: A) => R) | undefined): ((...args: A) => R) | undefined {
  const latest = useRef(fn);
  latest.current = fn;
  const stable = useCallback((...args: A) => latest.current!(...args), []);
  return fn ? stable : undefined;
}
