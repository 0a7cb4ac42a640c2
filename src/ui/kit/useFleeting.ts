import { useEffect, useState } from 'react';

/**
 * A message said for a moment (a refused or clamped value): set it, and after `ms` it is
 * gone again. Setting a new one restarts the wait.
 */
export function useFleeting<T>(ms: number): [T | null, (value: T | null) => void] {
  const [value, setValue] = useState<T | null>(null);
  useEffect(() => {
    if (value === null) return;
    const timer = setTimeout(() => setValue(null), ms);
    return () => clearTimeout(timer);
  }, [value, ms]);
  return [value, setValue];
}
