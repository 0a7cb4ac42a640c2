import { useLayoutEffect, useRef, useState } from 'react';

/**
 * A ref to put on an element, and its content box size in whole px (0 x 0 until laid out).
 * The element may come and go (a panel showing its empty message, then its view again after
 * an undo): whichever element the ref holds after a render is the one observed.
 */
export function useElementSize<T extends HTMLElement>(): [React.RefObject<T | null>, [number, number]] {
  const ref = useRef<T>(null);
  const [size, setSize] = useState<[number, number]>([0, 0]);
  const watched = useRef<{ element: T | null; observer: ResizeObserver | null }>({ element: null, observer: null });
  useLayoutEffect(() => {
    const element = ref.current;
    if (element === watched.current.element) return;
    watched.current.observer?.disconnect();
    const observer = element ? new ResizeObserver(([entry]) => {
      const box = entry!.contentRect;
      const next: [number, number] = [Math.round(box.width), Math.round(box.height)];
      setSize((current) => (current[0] === next[0] && current[1] === next[1] ? current : next));
    }) : null;
    observer?.observe(element!);
    watched.current = { element, observer };
  });
  useLayoutEffect(() => () => watched.current.observer?.disconnect(), []);
  return [ref, size];
}
