/**
 * Global deformations (Barr 1984, "Global and local deformations of solid primitives"; the
 * chapter's "Global Transformations"): p' = M(p) p, a transformation that depends on where
 * the point is, in the shape's own frame. Taper and twist along z, bend along y, compounded
 * in the order given.
 *
 *   taper: r(z) = scaleMin + (scaleMax - scaleMin) (zc - zMin) / (zMax - zMin), zc = z clamped
 *          into [zMin, zMax]; x' = r x, y' = r y, z' = z.
 *   twist: theta(z) the same way from angleMin to angleMax; a right-handed turn about z:
 *          x' = x cos theta - y sin theta, y' = x sin theta + y cos theta, z' = z.
 *   bend:  yh = y clamped into [yMin, yMax], theta = rate (yh - y0), R = 1 / rate:
 *          x' = x, y' = -sin theta (z - R) + y0 + cos theta (y - yh),
 *          z' = cos theta (z - R) + R + sin theta (y - yh);
 *          the centre line z = 0 wraps onto the circle of radius R about (y0, R), its length
 *          kept; beyond [yMin, yMax] the shape turns rigidly with the ends. rate 0: identity
 *          (and |rate| < 1e-300, whose 1/rate overflows and whose bend is below rounding).
 *          Computed as y' = y0 - s z + s / rate + c (y - yh), z' = c z + (1 - c) / rate +
 *          s (y - yh), 1 - c from sinCos without cancellation, so a small rate loses nothing.
 *
 * Normals go by the inverse transpose of the Jacobian J (a normal n of a surface maps to
 * J^-T n, perpendicular to every deformed tangent J t), step by step: J = J_k ... J_1 gives
 * J^-T = J_k^-T ... J_1^-T, each at the point the step sees. Per step (x, y, z its input):
 *   taper: J = [[r, 0, r' x], [0, r, r' y], [0, 0, 1]]:  r J^-T n = (nx, ny, r nz - r' (x nx + y ny))
 *   twist: J = [[c, -s, -theta' y'], [s, c, theta' x'], [0, 0, 1]] (x', y' the twisted point):
 *          J^-T n = (c nx - s ny, s nx + c ny, nz + theta' (y' n'x - x' n'y))
 *   bend:  inside [yMin, yMax], J = diag(1, Rot(theta) diag(w, 1)) on (x, (y, z)), w = 1 - rate z,
 *          det w; beyond, w = 1: w J^-T n = (w nx, c ny - s w nz, s ny + c w nz)
 * where r' and theta' are the slopes inside [zMin, zMax] and 0 beyond. The scaled forms (times
 * r, times w) save a division; their sign is kept and the result made unit at the end. Where
 * r or w is 0 (within SINGULAR), J is singular and the normal undefined: refused.
 *
 * Speed: the steps are compiled once into flat constants (identity steps left out) and one
 * loop takes each vertex through all of them, its sines and cosines by sinCos (one range
 * reduction and two polynomials, no Math calls), with no allocation.
 */
import { InvalidInputError } from '../errors';
import { requireFlatPoints, requireOut } from '../mesh';
import { requireFinite } from '../validate';
import { sinCos } from '../rotation/trig';
import type { Deformer } from './deformer';

export type GlobalDeformation =
  | { kind: 'taper'; zMin: number; zMax: number; scaleMin: number; scaleMax: number }
  | { kind: 'twist'; zMin: number; zMax: number; angleMin: number; angleMax: number }
  | { kind: 'bend'; yMin: number; yMax: number; y0: number; rate: number };

export const GLOBAL_DEFORMATION_KINDS = ['taper', 'twist', 'bend'] as const;

/** A compound global deformation: positions and normals, 3 numbers a vertex. */
export interface GlobalDeformer extends Deformer {
  readonly steps: ReadonlyArray<Readonly<GlobalDeformation>>;
  /** The deformed positions. out may be positions. */
  apply(positions: Float64Array, out: Float64Array): Float64Array;
  /** The normals at `positions` carried by J^-T, unit ((0, 0, 0) stays). out may be normals. */
  applyToNormals(positions: Float64Array, normals: Float64Array, out: Float64Array): Float64Array;
  /** Both in one pass (each vertex's sines and cosines computed once); returns outPositions. */
  applyWithNormals(positions: Float64Array, normals: Float64Array, outPositions: Float64Array, outNormals: Float64Array): Float64Array;
}

/** |r| or |1 - rate z| at or below this is a singular Jacobian (refused for normals). */
export const SINGULAR = 1e-12;
/** A bend rate smaller than this in size is the identity (see compile). */
const TINY_RATE = 1e-300;

const TAPER = 0, TWIST = 1, BEND = 2;
/** sinCos's answer, reused for every vertex. */
const SC = new Float64Array(3);
/** The array passed for an input or output `run` does not touch. */
const NONE = new Float64Array(0);
/** Numbers a compiled step. */
const STRIDE = 13;
//   taper: lo, hi, scaleMin, slope, scaleMax
//   twist: lo, hi, angleMin, slope, cos/sin at lo, cos/sin at hi
//   bend:  lo, hi, y0, rate, then c, s, s/rate, (1 - c)/rate at lo and again at hi, 1/rate
// Steps that are the identity (taper scales 1, twist angles 0, bend rate 0 or below 1e-300
// in size) are left out.

function field(i: number, name: string): string {
  return `steps[${i}].${name}`;
}

function requireRange(step: Record<string, unknown>, i: number, lo: string, hi: string): [number, number] {
  const a = requireFinite(step[lo] as number, field(i, lo));
  const b = requireFinite(step[hi] as number, field(i, hi));
  if (!(b > a)) {
    throw new InvalidInputError(field(i, hi), `must be greater than ${lo} (${a}), got ${b}`, 'out-of-range', { min: a, value: b });
  }
  return [a, b];
}

/** c, s, s / rate, (1 - c) / rate of the bend angle theta, written at p[o..o+3]. */
function bendConstants(p: Float64Array, o: number, rate: number, theta: number): void {
  sinCos(theta, SC);
  p[o] = SC[1]!;
  p[o + 1] = SC[0]!;
  p[o + 2] = SC[0]! / rate;
  p[o + 3] = SC[2]! / rate;
}

/** The steps laid out for the kernel: the kind and constants of each step that does something. */
interface Compiled {
  readonly kinds: Int32Array;
  readonly params: Float64Array;
  /** The index in `steps` of each compiled step (for the field of a refusal). */
  readonly origin: Int32Array;
  readonly copy: GlobalDeformation[];
}

/** Checks the steps and lays them out for the kernel, leaving out the ones that are the identity. */
function compile(steps: ReadonlyArray<GlobalDeformation>): Compiled {
  if (!Array.isArray(steps)) throw new InvalidInputError('steps', 'must be an array of { kind: taper | twist | bend, ... }');
  const kinds: number[] = [], origin: number[] = [], rows: Float64Array[] = [];
  const copy: GlobalDeformation[] = [];
  steps.forEach((raw, i) => {
    if (!raw || typeof raw !== 'object') throw new InvalidInputError(`steps[${i}]`, 'must be a { kind, ... } object');
    const step = raw as unknown as Record<string, unknown>;
    const row = new Float64Array(STRIDE);
    let kind: number, identity: boolean;
    if (step.kind === 'taper' || step.kind === 'twist') {
      const [lo, hi] = requireRange(step, i, 'zMin', 'zMax');
      const taper = step.kind === 'taper';
      const [a, b] = taper ? ['scaleMin', 'scaleMax'] : ['angleMin', 'angleMax'];
      const vMin = requireFinite(step[a!] as number, field(i, a!)), vMax = requireFinite(step[b!] as number, field(i, b!));
      row.set([lo, hi, vMin, (vMax - vMin) / (hi - lo), vMax]);
      if (!taper) row.set([Math.cos(vMin), Math.sin(vMin), Math.cos(vMax), Math.sin(vMax)], 4);
      kind = taper ? TAPER : TWIST;
      identity = taper ? vMin === 1 && vMax === 1 : vMin === 0 && vMax === 0;
      copy.push(taper ? { kind: 'taper', zMin: lo, zMax: hi, scaleMin: vMin, scaleMax: vMax }
        : { kind: 'twist', zMin: lo, zMax: hi, angleMin: vMin, angleMax: vMax });
    } else if (step.kind === 'bend') {
      const [lo, hi] = requireRange(step, i, 'yMin', 'yMax');
      const y0 = requireFinite(step.y0 as number, field(i, 'y0'));
      const rate = requireFinite(step.rate as number, field(i, 'rate'));
      // a full turn is allowed, to rounding (a rate computed as 2 pi / (yMax - yMin) may land an ulp over)
      if (Math.abs(rate) * (hi - lo) > 2 * Math.PI * (1 + 1e-12)) {
        throw new InvalidInputError(field(i, 'rate'), `bends past a full turn: |rate| (yMax - yMin) = ${Math.abs(rate) * (hi - lo)} > 2 pi`,
          'out-of-range', { min: -2 * Math.PI / (hi - lo), max: 2 * Math.PI / (hi - lo), value: rate });
      }
      kind = BEND;
      // below TINY_RATE (1/rate would overflow) the bend moves no coordinate below 1e284 by
      // more than its rounding: rate (y - y0)^2 / 2 < ulp(y - y0)
      identity = Math.abs(rate) < TINY_RATE;
      if (!identity) {
        row.set([lo, hi, y0, rate]);
        bendConstants(row, 4, rate, rate * (lo - y0));
        bendConstants(row, 8, rate, rate * (hi - y0));
        row[12] = 1 / rate;
      }
      copy.push({ kind: 'bend', yMin: lo, yMax: hi, y0, rate });
    } else {
      throw new InvalidInputError(field(i, 'kind'), `must be one of ${GLOBAL_DEFORMATION_KINDS.join(', ')}, got ${String(step.kind)}`);
    }
    if (!identity) {
      kinds.push(kind);
      origin.push(i);
      rows.push(row);
    }
  });
  const params = new Float64Array(rows.length * STRIDE);
  rows.forEach((row, k) => params.set(row, k * STRIDE));
  return { kinds: Int32Array.from(kinds), params, origin: Int32Array.from(origin), copy };
}

/** Where run() stopped at a singular Jacobian: the compiled step (-1: it did not) and the vertex. */
let singularStep = -1, singularVertex = -1;

/**
 * The one loop: every vertex through every compiled step, positions and (with `normals`)
 * normals together. P and N are read for a vertex before anything is written for it, so
 * the outputs may be the inputs. `normals` false: N and outN are not touched (pass NONE);
 * `positions` false: outP is not written. (Always typed arrays, never null, so every load
 * and store compiles to a plain typed-array access.) At a singular Jacobian it stops, with
 * singularStep and singularVertex saying where; the vertices before it are written.
 */
function run(kinds: Int32Array, params: Float64Array, P: Float64Array, N: Float64Array,
  outP: Float64Array, outN: Float64Array, positions: boolean, normals: boolean): void {
  const steps = kinds.length, sc = SC, length3 = P.length;
  singularStep = -1;
  vertices: for (let v = 0; v < length3; v += 3) {
    let x = P[v]!, y = P[v + 1]!, z = P[v + 2]!;
    let nx = 0, ny = 0, nz = 0, sign = 1;
    if (normals) { nx = N[v]!; ny = N[v + 1]!; nz = N[v + 2]!; }
    for (let i = 0; i < steps; i++) {
      const o = i * STRIDE, kind = kinds[i]!;
      if (kind === TAPER) {
        const lo = params[o]!, hi = params[o + 1]!;
        let r: number, slope = 0;
        if (z < lo) r = params[o + 2]!;
        else if (z > hi) r = params[o + 4]!;
        else { slope = params[o + 3]!; r = params[o + 2]! + slope * (z - lo); }
        if (normals) {
          if (!(r > SINGULAR || r < -SINGULAR)) { singularStep = i; singularVertex = v / 3; break vertices; }
          nz = r * nz - slope * (x * nx + y * ny);
          if (r < 0) sign = -sign;
        }
        x *= r; y *= r;
      } else if (kind === TWIST) {
        const lo = params[o]!, hi = params[o + 1]!;
        let c: number, s: number, slope = 0;
        if (z < lo) { c = params[o + 4]!; s = params[o + 5]!; }
        else if (z > hi) { c = params[o + 6]!; s = params[o + 7]!; }
        else {
          slope = params[o + 3]!;
          sinCos(params[o + 2]! + slope * (z - lo), sc);
          s = sc[0]!; c = sc[1]!;
        }
        const tx = c * x - s * y, ty = s * x + c * y;
        x = tx; y = ty;
        if (normals) {
          const mx = c * nx - s * ny, my = s * nx + c * ny;
          nz += slope * (ty * mx - tx * my);
          nx = mx; ny = my;
        }
      } else {
        const lo = params[o]!, hi = params[o + 1]!, y0 = params[o + 2]!;
        let c: number, s: number, sr: number, cr: number, e: number, w = 1;
        if (y < lo) { c = params[o + 4]!; s = params[o + 5]!; sr = params[o + 6]!; cr = params[o + 7]!; e = y - lo; }
        else if (y > hi) { c = params[o + 8]!; s = params[o + 9]!; sr = params[o + 10]!; cr = params[o + 11]!; e = y - hi; }
        else {
          const rate = params[o + 3]!, inverse = params[o + 12]!;
          sinCos(rate * (y - y0), sc);
          s = sc[0]!; c = sc[1]!;
          sr = s * inverse;
          cr = sc[2]! * inverse;
          e = 0;
          w = 1 - rate * z;
        }
        if (normals) {
          if (!(w > SINGULAR || w < -SINGULAR)) { singularStep = i; singularVertex = v / 3; break vertices; }
          const my = c * ny - s * w * nz, mz = s * ny + c * w * nz;
          nx *= w; ny = my; nz = mz;
          if (w < 0) sign = -sign;
        }
        const by = y0 - s * z + sr + c * e;
        z = c * z + cr + s * e;
        y = by;
      }
    }
    if (positions) { outP[v] = x; outP[v + 1] = y; outP[v + 2] = z; }
    if (normals) {
      const length = Math.sqrt(nx * nx + ny * ny + nz * nz);
      const k = length > 0 ? sign / length : 0;
      outN[v] = nx * k; outN[v + 1] = ny * k; outN[v + 2] = nz * k;
    }
  }
}

/** Throws the refusal for where run() stopped, if it did. */
function refuseSingular(compiled: Compiled): void {
  if (singularStep < 0) return;
  const i = compiled.origin[singularStep]!;
  const what = compiled.kinds[singularStep] === TAPER ? "the taper's scale r(z) is 0"
    : "the point is on the bend's axis, z = 1 / rate (1 - rate z = 0)";
  throw new InvalidInputError(`steps[${i}]`, `${what} at vertex ${singularVertex}: the Jacobian is singular there and the normal undefined`,
    'invalid', { index: singularVertex });
}

function requireNormals(positions: Float64Array, normals: Float64Array): void {
  requireFlatPoints(positions, 3, 'positions');
  requireFlatPoints(normals, 3, 'normals');
  if (normals.length !== positions.length) {
    throw new InvalidInputError('normals', `must have one normal a vertex (${positions.length / 3}), got ${normals.length / 3}`);
  }
}

/**
 * A compound global deformation: `steps` applied in the order given (the first to the
 * shape as it is, each next one to the result). Refused: non-finite numbers, zMax <= zMin,
 * yMax <= yMin, and a bend whose angle over [yMin, yMax] passes a full turn
 * (|rate| (yMax - yMin) > 2 pi). The steps are copied; the deformer does not see later
 * changes to them. Normals are refused (field `steps[i]`) at a vertex where step i's
 * Jacobian is singular; out then holds the vertices before it.
 */
export function createGlobalDeformation(steps: ReadonlyArray<GlobalDeformation>): GlobalDeformer {
  const compiled = compile(steps);
  const { kinds, params } = compiled;
  const frozen = Object.freeze(compiled.copy.map((s) => Object.freeze(s)));
  return {
    steps: frozen,
    apply(positions, out) {
      requireFlatPoints(positions, 3, 'positions');
      requireOut(out, positions.length);
      run(kinds, params, positions, NONE, out, NONE, true, false);
      return out;
    },
    applyToNormals(positions, normals, out) {
      requireNormals(positions, normals);
      requireOut(out, normals.length);
      run(kinds, params, positions, normals, NONE, out, false, true);
      refuseSingular(compiled);
      return out;
    },
    applyWithNormals(positions, normals, outPositions, outNormals) {
      requireNormals(positions, normals);
      requireOut(outPositions, positions.length, 'outPositions');
      requireOut(outNormals, normals.length, 'outNormals');
      if (outPositions === outNormals) throw new InvalidInputError('outNormals', 'must be another array than outPositions');
      run(kinds, params, positions, normals, outPositions, outNormals, true, true);
      refuseSingular(compiled);
      return outPositions;
    },
  };
}
