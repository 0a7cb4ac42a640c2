import { useLayoutEffect, useRef, useState } from 'react';

/** A ref to put on an element, and its content box size in whole px (0 x 0 until laid out). */
export function useElementSize<T extends HTMLElement>(): [React.RefObject<T | null>, [number, number]] {
  const ref = useRef<T>(null);
  const [size, setSize] = useState<[number, number]>([0, 0]);
  useLayoutEffect(() => {
    const element = ref.current;
    if (!element) return;
    const observer = new ResizeObserver(([entry]) => {
      const box = entry!.contentRect;
      const next: [number, number] = [Math.round(box.width), Math.round(box.height)];
      setSize((current) => (current[0] === next[0] && current[1] === next[1] ? current : next));
    });
    observer.observe(element);
    return () => observer.disconnect();
  }, []);
  return [ref, size];
}
