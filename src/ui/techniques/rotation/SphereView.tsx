import { useMemo, useRef, useState, type PointerEvent } from 'react';
import type { MethodSamples, RotationMethod } from '../../../document/index';
import { releaseFocus } from '../../kit/focus';

export const METHOD_COLORS: Record<RotationMethod, string> = {
  lerp: '#c792ea',
  slerp: '#f78c6c',
  bezier: '#7fb2ff',
  squad: '#b7e07a',
  c2: '#ffd166',
  euler: '#5ec8ff',
};

export interface SphereViewProps {
  samples: MethodSamples[];
  method: RotationMethod;
  /** Nose direction at each key (3 numbers each) and now. */
  keyForwards: Float64Array;
  currentForward: Float64Array | null;
  /** Every how many samples a tick is drawn on the chosen method's path. */
  tickEvery: number;
  /** The key selected on the time line, ringed in the accent colour. */
  selectedKey?: number | null;
  size?: number;
}

/**
 * Where the nose points, on a unit sphere: the path of the object's forward vector for the
 * chosen method (ticks at equal time, so bunching shows slow turning), the other methods
 * ghosted beside it, the keys as rings. Drag to turn the sphere; the far side is dashed.
 */
export function SphereView({ samples, method, keyForwards, currentForward, tickEvery, selectedKey = null, size = 240 }: SphereViewProps) {
  const [view, setView] = useState(() => facing(keyForwards));
  const drag = useRef<{ x: number; y: number; yaw: number; pitch: number } | null>(null);
  const r = size / 2 - 20, cx = size / 2, cy = size / 2;

  const project = useMemo(() => {
    const cyaw = Math.cos(view.yaw), syaw = Math.sin(view.yaw), cp = Math.cos(view.pitch), sp = Math.sin(view.pitch);
    // turn about y by yaw, then about x by pitch; screen x right, y up, depth towards the viewer
    return (x: number, y: number, z: number): [number, number, number] => {
      const x1 = cyaw * x + syaw * z, z1 = -syaw * x + cyaw * z;
      const y2 = cp * y - sp * z1, z2 = sp * y + cp * z1;
      return [cx + r * x1, cy - r * y2, z2];
    };
  }, [view, cx, cy, r]);

  const pathOf = (points: Float64Array, front: boolean): string => {
    let d = '';
    let open = false;
    for (let i = 0; i < points.length; i += 3) {
      const [x, y, depth] = project(points[i]!, points[i + 1]!, points[i + 2]!);
      if (depth >= 0 === front) {
        d += `${open ? 'L' : 'M'}${x.toFixed(1)},${y.toFixed(1)}`;
        open = true;
      } else {
        open = false;
      }
    }
    return d;
  };

  const circle = (axis: 'x' | 'y'): Float64Array => {
    const points = new Float64Array(121 * 3);
    for (let i = 0; i <= 120; i++) {
      const a = (i / 120) * 2 * Math.PI;
      if (axis === 'y') points.set([Math.cos(a), 0, Math.sin(a)], i * 3);
      else points.set([0, Math.cos(a), Math.sin(a)], i * 3);
    }
    return points;
  };
  const equator = useMemo(() => circle('y'), []);
  const meridian = useMemo(() => circle('x'), []);
  const chosen = samples.find((s) => s.method === method);

  const onDown = (event: PointerEvent<SVGSVGElement>) => {
    releaseFocus();
    event.currentTarget.setPointerCapture(event.pointerId);
    drag.current = { x: event.clientX, y: event.clientY, yaw: view.yaw, pitch: view.pitch };
  };
  const onMove = (event: PointerEvent<SVGSVGElement>) => {
    const d = drag.current;
    if (!d) return;
    setView({
      yaw: d.yaw + (event.clientX - d.x) * 0.01,
      pitch: Math.max(-1.5, Math.min(1.5, d.pitch + (event.clientY - d.y) * 0.01)),
    });
  };

  const axes: [string, [number, number, number]][] = [['+x', [1.12, 0, 0]], ['+y', [0, 1.12, 0]], ['+z', [0, 0, 1.12]]];
  return (
    <svg
      className="sphere-view" width={size} height={size} data-testid="sphere-view"
      onPointerDown={onDown} onPointerMove={onMove} onPointerUp={() => (drag.current = null)}
      onDoubleClick={() => setView(facing(keyForwards))}
    >
      <title>Where the nose points: drag to turn the sphere, double-click to face the keys</title>
      <circle className="sphere-outline" cx={cx} cy={cy} r={r} />
      {[equator, meridian].map((points, i) => (
        <g key={i}>
          <path className="sphere-grid back" d={pathOf(points, false)} />
          <path className="sphere-grid" d={pathOf(points, true)} />
        </g>
      ))}
      {axes.map(([label, p]) => {
        const [x, y] = project(...p);
        return <text key={label} className="grid-label" x={x} y={y}>{label}</text>;
      })}
      {samples.filter((s) => s.method !== method).map((s) => (
        <path key={s.method} className="sphere-ghost" stroke={METHOD_COLORS[s.method]} d={pathOf(s.forward, true)} data-testid={`sphere-ghost-${s.method}`} />
      ))}
      {chosen && (
        <g>
          <path className="sphere-path back" stroke={METHOD_COLORS[method]} d={pathOf(chosen.forward, false)} />
          <path className="sphere-path" stroke={METHOD_COLORS[method]} d={pathOf(chosen.forward, true)} data-testid="sphere-path" />
          {Array.from({ length: Math.floor(chosen.forward.length / 3 / tickEvery) + 1 }, (_, k) => {
            const i = k * tickEvery * 3;
            if (i >= chosen.forward.length) return null;
            const [x, y, depth] = project(chosen.forward[i]!, chosen.forward[i + 1]!, chosen.forward[i + 2]!);
            return <circle key={k} className={`sphere-tick${depth < 0 ? ' back' : ''}`} cx={x} cy={y} r={2} fill={METHOD_COLORS[method]} />;
          })}
        </g>
      )}
      {Array.from({ length: keyForwards.length / 3 }, (_, k) => {
        const [x, y, depth] = project(keyForwards[k * 3]!, keyForwards[k * 3 + 1]!, keyForwards[k * 3 + 2]!);
        return (
          <g key={k} className={`sphere-key${depth < 0 ? ' back' : ''}${k === selectedKey ? ' selected' : ''}`}>
            <circle cx={x} cy={y} r={5} />
            <text x={x + 7} y={y - 6}>{k + 1}</text>
          </g>
        );
      })}
      {currentForward && (() => {
        const [x, y] = project(currentForward[0]!, currentForward[1]!, currentForward[2]!);
        return <circle className="sphere-now" cx={x} cy={y} r={4} />;
      })()}
    </svg>
  );
}

/**
 * A view that puts the keys' mean direction a little off the centre of the sphere, facing
 * the viewer, so the paths between them are seen broadside rather than on the rim.
 */
function facing(directions: Float64Array): { yaw: number; pitch: number } {
  let x = 0, y = 0, z = 0;
  for (let i = 0; i < directions.length; i += 3) {
    x += directions[i]!;
    y += directions[i + 1]!;
    z += directions[i + 2]!;
  }
  if (Math.hypot(x, y, z) < 1e-9) return { yaw: -0.6, pitch: 0.35 };
  const yaw = Math.atan2(-x, z);
  const pitch = Math.atan2(y, Math.hypot(x, z));
  return { yaw: yaw + 0.35, pitch: Math.max(-1.5, Math.min(1.5, pitch + 0.25)) };
}
