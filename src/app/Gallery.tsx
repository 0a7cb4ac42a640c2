import { eggSplatProject, evaluateShape, sampleMesh, SAMPLE_LINES, shapeSample, terrainHeight, TERRAIN_HALF_M } from '../document/index';
import { createCurve, createFfd, downhillPath, createGlobalDeformation, createLattice, createQuaternionSpline, easeSinePiecewise, interpolateLines, interpolateVertices, radialResample, parameterizeByArcLength, quatFromAxisAngle, rotateVector } from '../engine/index';
import { GALLERY, type GalleryCard } from './routes';

const W = 220, H = 120;
const KEYS: [number, number, number][] = [[20, 90, 0], [70, 30, 0], [120, 80, 0], [165, 25, 0], [200, 70, 0]];

/** SVG path data through flat points (stride 3, x and y used). */
function d(points: Float64Array): string {
  let out = '';
  for (let i = 0; i < points.length; i += 3) out += `${i === 0 ? 'M' : 'L'}${points[i]!.toFixed(1)},${points[i + 1]!.toFixed(1)}`;
  return out;
}
const us = (n: number) => Float64Array.from({ length: n + 1 }, (_, i) => i / n);

/** Each card's picture, drawn by the engine it shows (not an image file). */
function Picture({ kind }: { kind: GalleryCard['picture'] }) {
  switch (kind) {
    case 'curves': {
      const cr = createCurve({ kind: 'catmull-rom', points: KEYS, parameterization: 'centripetal' });
      const bs = createCurve({ kind: 'b-spline', points: KEYS });
      return (
        <svg width={W} height={H} aria-hidden="true">
          <path d={d(bs.pointsInto(us(100), new Float64Array(303)))} className="pic-ghost" />
          <path d={d(cr.pointsInto(us(100), new Float64Array(303)))} className="pic-curve" />
          {KEYS.map(([x, y], i) => <circle key={i} cx={x} cy={y} r={4} className="pic-key" />)}
        </svg>
      );
    }
    case 'arc-length': {
      const curve = createCurve({ kind: 'catmull-rom', points: [[15, 95, 0], [40, 20, 0], [60, 25, 0], [205, 60, 0]], parameterization: 'uniform' });
      const byLength = parameterizeByArcLength(curve);
      const n = 16;
      const atU = curve.pointsInto(us(n), new Float64Array(3 * (n + 1)));
      const atS = Float64Array.from({ length: n + 1 }, (_, i) => byLength.parameterAt((byLength.length * i) / n));
      const ticks = curve.pointsInto(atS, new Float64Array(3 * (n + 1)));
      return (
        <svg width={W} height={H} aria-hidden="true">
          <path d={d(curve.pointsInto(us(120), new Float64Array(363)))} className="pic-curve" />
          {Array.from({ length: n + 1 }, (_, i) => <circle key={`u${i}`} cx={atU[3 * i]} cy={atU[3 * i + 1]} r={2.5} className="pic-u" />)}
          {Array.from({ length: n + 1 }, (_, i) => <rect key={`s${i}`} x={ticks[3 * i]! - 1.5} y={ticks[3 * i + 1]! + 5} width={3} height={7} className="pic-tick" />)}
        </svg>
      );
    }
    case 'speed': {
      const ease = easeSinePiecewise(0.2, 0.8);
      // distance s(t) over the card, and under it the speed v(t), at 101 equal times
      const s = new Float64Array(303), v = new Float64Array(303);
      for (let i = 0; i <= 100; i++) {
        s.set([15 + 1.9 * i, 105 - 90 * ease(i / 100), 0], 3 * i);
        v.set([15 + 1.9 * i, 105 - 40 * ease.velocity(i / 100), 0], 3 * i);
      }
      return (
        <svg width={W} height={H} aria-hidden="true">
          <path d={d(s)} className="pic-curve" />
          <path d={d(v)} className="pic-velocity" />
        </svg>
      );
    }
    case 'rotation': {
      const keys = [0, 1.2, 2.4, 3.3].map((a, i) => quatFromAxisAngle(new Float64Array(4), [Math.sin(i), 1, 0.3 * i], a));
      const spline = createQuaternionSpline(keys, { method: 'bezier' });
      const nose = new Float64Array(3), q = new Float64Array(4);
      const points = new Float64Array(3 * 121);
      for (let i = 0; i <= 120; i++) {
        rotateVector(nose, spline.at(i / 120, q), [0, 0, 1]);
        points.set([110 + 48 * nose[0]!, 60 - 48 * nose[1]!, 0], 3 * i);
      }
      return (
        <svg width={W} height={H} aria-hidden="true">
          <circle cx={110} cy={60} r={48} className="pic-sphere" />
          <path d={d(points)} className="pic-curve" />
        </svg>
      );
    }
    case 'camera': {
      const helix = createCurve({ kind: 'catmull-rom', points: Array.from({ length: 17 }, (_, k) => [110 + 80 * Math.cos(k / 2), 100 - 5 * k, 30 * Math.sin(k / 2)] as [number, number, number]) });
      const at = helix.pointsInto(us(8), new Float64Array(27));
      return (
        <svg width={W} height={H} aria-hidden="true">
          <path d={d(helix.pointsInto(us(160), new Float64Array(483)))} className="pic-curve" />
          {Array.from({ length: 9 }, (_, i) => (
            <g key={i}>
              <line x1={at[3 * i]} y1={at[3 * i + 1]} x2={at[3 * i]! + 10} y2={at[3 * i + 1]} className="pic-right" />
              <line x1={at[3 * i]} y1={at[3 * i + 1]} x2={at[3 * i]} y2={at[3 * i + 1]! - 10} className="pic-up" />
            </g>
          ))}
        </svg>
      );
    }
    case 'deform': {
      // a strip (Barr's y along it, z across it) bent a quarter turn over its first unit by the engine, drawn side on: z right, y up
      const bend = createGlobalDeformation([{ kind: 'bend', yMin: 0, yMax: 1, y0: 0, rate: Math.PI / 2 }]);
      const rows = 12, lines: Float64Array[] = [];
      for (const z of [-0.12, 0, 0.12]) {
        const strip = new Float64Array(3 * (rows * 4 + 1));
        for (let i = 0; i <= rows * 4; i++) strip.set([0, (1.2 * i) / (rows * 4), z], 3 * i);
        lines.push(bend.apply(strip, strip));
      }
      const px = (p: Float64Array) => Float64Array.from({ length: p.length }, (_, i) => (i % 3 === 0 ? 60 + 90 * p[i + 2]! : i % 3 === 1 ? 108 - 90 * p[i]! : 0));
      return (
        <svg width={W} height={H} aria-hidden="true">
          <line x1={60} y1={108} x2={60} y2={0} className="pic-ghost" />
          {lines.map((line, i) => <path key={i} d={d(px(line))} className={i === 1 ? 'pic-curve' : 'pic-velocity'} />)}
        </svg>
      );
    }
    case 'surface': {
      // the terrain from above (x right, z down the card, squashed as if seen at a slant):
      // contours of its height by marching squares, and the engine's downhill path of a ball
      // dropped on the hill at the back right rolling down into the valley
      const toCard = (x: number, z: number): [number, number] => [110 + 20 * x, 60 + 10.5 * z];
      const n = 44, h = (i: number, j: number) => terrainHeight(-TERRAIN_HALF_M + (10 * i) / n, -TERRAIN_HALF_M + (10 * j) / n);
      let contours = '';
      for (let level = -0.3; level < 2.8; level += 0.3) {
        for (let i = 0; i < n; i++) {
          for (let j = 0; j < n; j++) {
            // the cell's corners in order round it; a crossing on each edge whose ends straddle the level
            const corners: Array<[number, number]> = [[i, j], [i + 1, j], [i + 1, j + 1], [i, j + 1]];
            const cuts: Array<[number, number]> = [];
            for (let k = 0; k < 4; k++) {
              const [ai, aj] = corners[k]!, [bi, bj] = corners[(k + 1) % 4]!;
              const a = h(ai, aj) - level, b = h(bi, bj) - level;
              if ((a < 0) !== (b < 0)) {
                const t = a / (a - b);
                cuts.push(toCard(-TERRAIN_HALF_M + (10 * (ai + t * (bi - ai))) / n, -TERRAIN_HALF_M + (10 * (aj + t * (bj - aj))) / n));
              }
            }
            for (let k = 0; k + 1 < cuts.length; k += 2) contours += `M${cuts[k]![0].toFixed(1)},${cuts[k]![1].toFixed(1)}L${cuts[k + 1]![0].toFixed(1)},${cuts[k + 1]![1].toFixed(1)}`;
          }
        }
      }
      const terrain = sampleMesh('terrain', 1);
      const down = downhillPath(terrain, [3.2, 3, -2.9]);
      const path = Float64Array.from({ length: down.length }, (_, i) => (i % 3 === 0 ? toCard(down[i]!, down[i + 2]!)[0] : i % 3 === 1 ? toCard(down[i - 1]!, down[i + 1]!)[1] : 0));
      return (
        <svg width={W} height={H} aria-hidden="true">
          <path d={contours} className="pic-contour" />
          <path d={d(path)} className="pic-curve" />
          <circle cx={path[0]} cy={path[1]} r={4.5} className="pic-key" />
        </svg>
      );
    }
    case 'shapes': {
      // the egg splat's in-betweens as onion skin: the engine's shape keys every other frame, the floor under them
      const shape = Object.values(eggSplatProject().shapes)[0]!;
      const evaluated = evaluateShape(shape);
      const frames = Array.from({ length: 15 }, (_, i) => evaluated.at((1.2 * i) / 14)!);
      const toCard = (p: Float64Array) => {
        const out = new Float64Array((p.length / 2) * 3 + 3);
        for (let i = 0; i <= p.length / 2; i++) { const j = i % (p.length / 2); out.set([110 + 22 * p[2 * j]!, 108 - 22 * p[2 * j + 1]!, 0], 3 * i); }
        return out;
      };
      return (
        <svg width={W} height={H} aria-hidden="true">
          <line x1={10} x2={210} y1={108} y2={108} className="pic-ghost" />
          {frames.map((p, i) => <path key={i} d={d(toCard(p))} className={i === 10 ? 'pic-curve' : 'pic-ghost'} />)}
        </svg>
      );
    }
    case 'morph': {
      // the fox-into-owl sample's feature lines at t = 0, 1/2 and 1 (the engine's interpolateLines), three faces in a row
      const toLine = (s: readonly (readonly number[])[]) => ({ p: [s[0]![0]!, s[0]![1]!] as const, q: [s[1]![0]!, s[1]![1]!] as const });
      const a = SAMPLE_LINES.map((l) => toLine(l.a)), b = SAMPLE_LINES.map((l) => toLine(l.b));
      return (
        <svg width={W} height={H} aria-hidden="true">
          {[0, 0.5, 1].map((t, n) => (
            <g key={t} transform={`translate(${12 + 72 * n} 10) scale(0.125)`}>
              <rect x={0} y={0} width={512} height={512} rx={48} className="pic-ghost" style={{ strokeWidth: 8 }} />
              <path d={interpolateLines(a, b, t).map((l) => `M${l.p[0].toFixed(0)},${l.p[1].toFixed(0)}L${l.q[0].toFixed(0)},${l.q[1].toFixed(0)}`).join('')}
                className="pic-curve" style={{ strokeWidth: 20, opacity: n === 1 ? 1 : 0.6 }} />
              <text x={256} y={660} textAnchor="middle" className="pic-label" style={{ fontSize: 96, fill: '#9aa3b2' }}>{['fox', 't = ½', 'owl'][n]}</text>
            </g>
          ))}
        </svg>
      );
    }
    case 'solid': {
      // the blob into the cube by the engine's radial rays: each shape's ring of rays at its center's height (the
      // equator of a UV sphere of 15 latitudes), the blob's, the in-between's at t = 1/2 and the cube's, front view
      const rings = [shapeSample('blob', 1), shapeSample('cube', 1)].map((s) => radialResample(s.mesh, s.center!, { latitudes: 15, longitudes: 48 }).positions);
      const mid = interpolateVertices(rings[0]!, rings[1]!, 0.5, new Float64Array(rings[0]!.length));
      const ring = (p: Float64Array, cx: number) => {
        const out = new Float64Array(3 * 49), first = 1 + 7 * 48, cy = p[3 * first + 1]!;
        for (let j = 0; j <= 48; j++) { const v = 3 * (first + (j % 48)); out.set([cx + 26 * p[v]!, 60 - 26 * (p[v + 1]! - cy), 0], 3 * j); }
        return out;
      };
      return (
        <svg width={W} height={H} aria-hidden="true">
          {[rings[0]!, mid, rings[1]!].map((p, n) => <path key={n} d={d(ring(p, 40 + 70 * n))} className={n === 1 ? 'pic-curve' : 'pic-ghost'} />)}
        </svg>
      );
    }
    case 'ffd': {
      // a flat lattice (2 x 2 cells, quadratic) with its middle point pulled up, and a grid of lines deformed through it
      const lattice = createLattice({ origin: [20, 20, -1], axes: [[180, 0, 0], [0, 80, 0], [0, 0, 2]], divisions: [2, 2, 1] });
      const middle = ((1 * 3 + 1) * 2) * 3;
      for (const k of [0, 3]) lattice.controlPoints[middle + k + 1] = 2;
      const rows: Float64Array[] = [];
      for (let r = 0; r <= 6; r++) {
        const line = new Float64Array(3 * 41);
        for (let i = 0; i <= 40; i++) line.set([22 + (176 * i) / 40, 22 + (76 * r) / 6, 0], 3 * i);
        rows.push(createFfd(lattice, line).apply(new Float64Array(line.length)));
      }
      return (
        <svg width={W} height={H} aria-hidden="true">
          {rows.map((row, i) => <path key={i} d={d(row)} className="pic-curve" />)}
          {[0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => {
            const p = ((i * 3 + j) * 2) * 3;
            return <circle key={`${i}${j}`} cx={lattice.controlPoints[p]} cy={lattice.controlPoints[p + 1]} r={3.5} className="pic-key" />;
          }))}
        </svg>
      );
    }
  }
}

/** `#/`: one card per technique, each with a picture and a sentence, opening its demo. */
export function Gallery() {
  return (
    <div className="gallery">
      <header>
        <h1>inbetween</h1>
        <p>The frames between an animator's keys: every technique of the interpolation chapter, to see and to shape. Pick one to open its demo.</p>
      </header>
      <ul className="cards">
        {GALLERY.map((card) => (
          <li key={card.id}>
            <a className="card" href={card.href} data-testid={`card-${card.id}`}>
              <Picture kind={card.picture} />
              <strong>{card.title}</strong>
              <span>{card.sentence}</span>
            </a>
          </li>
        ))}
      </ul>
    </div>
  );
}
