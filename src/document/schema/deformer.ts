import { z } from 'zod';
import { LATTICE_FACES } from '../../engine/index';
import { finite, idSchema, nonZeroVec3, vec3 } from './common';

/**
 * The axis a global deformation runs along, in the mesh's own frame: Barr's taper and twist
 * act about his z and his bend along his y; `axis` names which of the mesh's axes plays that
 * part (the other two follow cyclically, so the frame stays right-handed).
 */
export const DEFORM_AXES = ['x', 'y', 'z'] as const;
/** The plane a 2D deformation (grid, polyline) works in: its first letter is the 2D x, the second the 2D y. */
export const DEFORM_PLANES = ['xy', 'zy', 'xz'] as const;

const PLANE_AXES: Record<(typeof DEFORM_PLANES)[number], readonly [number, number]> = { xy: [0, 1], zy: [2, 1], xz: [0, 2] };

/** The two mesh axes (0 x, 1 y, 2 z) a 2D plane's x and y are. */
export function planeAxes(plane: (typeof DEFORM_PLANES)[number]): readonly [number, number] {
  return PLANE_AXES[plane];
}

/** A box around a mesh: what new deformers fit their regions to. */
export interface Bounds {
  readonly min: readonly [number, number, number];
  readonly max: readonly [number, number, number];
}

/** How far past a full turn Barr's bend may go: the rate times the bent length, at most 2 pi. */
export const MAX_BEND_RADIANS = 2 * Math.PI;

const positive = finite.refine((x) => x > 0, 'must be positive');
const count = (max: number) => z.number().int('must be a whole number').min(1).max(max);
const base = { id: idSchema, name: z.string().max(200), enabled: z.boolean() };

const taper = z.object({
  ...base, kind: z.literal('taper'), axis: z.enum(DEFORM_AXES),
  zMin: finite, zMax: finite,
  /** r(z): the scale of the two other axes at zMin and at zMax, linear between, constant beyond. */
  scaleMin: positive, scaleMax: positive,
});
const twist = z.object({
  ...base, kind: z.literal('twist'), axis: z.enum(DEFORM_AXES),
  zMin: finite, zMax: finite,
  /** theta(z) in degrees at zMin and zMax, linear between, constant beyond (the engine takes radians). */
  angleMinDeg: finite, angleMaxDeg: finite,
});
const bend = z.object({
  ...base, kind: z.literal('bend'), axis: z.enum(DEFORM_AXES),
  /** The bent region along the axis; beyond it the mesh follows rigidly. */
  yMin: finite, yMax: finite,
  /** The centre of the bend along the axis, where the bend angle is 0. */
  y0: finite,
  /** Radians of bend per unit along the axis (1 / the bend radius); 0 is no bend. */
  rate: finite,
});
const warp = z.object({
  ...base, kind: z.literal('warp'),
  /** The vertices pulled (indices into the mesh), and how far. */
  seeds: z.array(z.number().int().nonnegative()).min(1, 'must name at least one vertex'),
  displacement: vec3,
  /** n: the pull reaches the vertices within n edges of a seed. */
  edges: z.number().int('must be a whole number').min(0).max(500),
  /** k: 0 linear, below 0 elastic, above 0 rigid (the chapter's power functions). */
  power: finite.refine((k) => k >= -10 && k <= 10, 'must lie in [-10, 10]'),
});
const grid = z.object({
  ...base, kind: z.literal('grid'), plane: z.enum(DEFORM_PLANES),
  origin: z.tuple([finite, finite]), size: z.tuple([positive, positive]),
  divisions: z.tuple([count(32), count(32)]),
  /** The grid's points as moved: (nx + 1)(ny + 1) points, 2 numbers each, row by row (index j (nx + 1) + i). */
  points: z.array(finite),
}).superRefine((g, ctx) => {
  const expected = 2 * (g.divisions[0] + 1) * (g.divisions[1] + 1);
  if (g.points.length !== expected) ctx.addIssue({ code: 'custom', path: ['points'], message: `must hold ${expected / 2} points (2 numbers each) for a ${g.divisions[0]} x ${g.divisions[1]} grid, got ${g.points.length} numbers` });
});
const polyline = z.object({
  ...base, kind: z.literal('polyline'), plane: z.enum(DEFORM_PLANES),
  /** The skeleton line as drawn over the shape (2 numbers a point) and as moved (the same count). */
  rest: z.array(finite).refine((p) => p.length % 2 === 0 && p.length >= 4, 'must hold at least 2 points, 2 numbers each'),
  points: z.array(finite),
}).superRefine((p, ctx) => {
  if (p.points.length !== p.rest.length) ctx.addIssue({ code: 'custom', path: ['points'], message: `must hold as many points as rest (${p.rest.length / 2}), got ${p.points.length / 2}` });
});

/** The most divisions a lattice axis may have (the degree of its Bernstein polynomials). */
export const MAX_LATTICE_DIVISIONS = 6;

const lattice = z.object({
  ...base, kind: z.literal('lattice'),
  /** Sederberg and Parry's P0 and the lattice's three edges S, T, U (not necessarily orthogonal, never coplanar). */
  origin: vec3, axes: z.tuple([vec3, vec3, vec3]),
  /** l, m, n: the lattice has (l + 1)(m + 1)(n + 1) control points. */
  divisions: z.tuple([count(MAX_LATTICE_DIVISIONS), count(MAX_LATTICE_DIVISIONS), count(MAX_LATTICE_DIVISIONS)]),
  /** The control points as moved, 3 numbers each, point (i, j, k) at index (i (m + 1) + j)(n + 1) + k. */
  points: z.array(finite),
  /**
   * Hierarchical FFD: the coarser lattice (later in the stack) this one is nested in, or
   * null. The child deforms first and its parent carries the result (H = F_parent o F_child),
   * so the child's own edits stay put in its parent's rest space whatever the parent does;
   * the editor draws and drags the child through its parent.
   */
  parentId: idSchema.nullable().default(null),
  /**
   * Joined lattices (the chapter's joined Bezier solids): this lattice's `face` lies on its
   * partner's `partnerFace` (the lattice just before it in the stack), and the two act as one
   * volume, each vertex moved by the one that holds it. C0 shares the face's points; C1 also
   * keeps the layers either side of the face collinear with it and spaced as at rest, so the
   * deformation is smooth across. Edits of either lattice move the other's dependent points.
   */
  join: z.object({
    partnerId: idSchema,
    partnerFace: z.enum(LATTICE_FACES),
    face: z.enum(LATTICE_FACES),
    continuity: z.enum(['C0', 'C1']),
  }).nullable().default(null),
}).superRefine((d, ctx) => {
  const [l, m, n] = d.divisions;
  const expected = 3 * (l + 1) * (m + 1) * (n + 1);
  if (d.points.length !== expected) ctx.addIssue({ code: 'custom', path: ['points'], message: `must hold ${expected / 3} points (3 numbers each) for a ${l} x ${m} x ${n} lattice, got ${d.points.length} numbers` });
  const [s, t, u] = d.axes;
  // S . (T x U): the volume the axes span, 0 when they are coplanar
  const volume = s[0] * (t[1] * u[2] - t[2] * u[1]) - s[1] * (t[0] * u[2] - t[2] * u[0]) + s[2] * (t[0] * u[1] - t[1] * u[0]);
  const scale = Math.hypot(...s) * Math.hypot(...t) * Math.hypot(...u);
  if (!(Math.abs(volume) > 1e-9 * scale) || scale === 0) ctx.addIssue({ code: 'custom', path: ['axes'], message: 'must not be coplanar (S, T and U must span a volume)' });
});

/** The most control angles round a cylindrical lattice's axis. */
export const MAX_CYLINDER_ANGLES = 32;

const cylinder = z.object({
  ...base, kind: z.literal('cylinder'),
  /** The centre of the base, the axis to the centre of the top (its length the height), the direction of angle 0, the radius. */
  origin: vec3, axis: nonZeroVec3, reference: nonZeroVec3, radius: positive,
  /** Radial, angular (3 or more, closing on itself) and height divisions. */
  divisions: z.tuple([count(MAX_LATTICE_DIVISIONS), z.number().int('must be a whole number').min(3).max(MAX_CYLINDER_ANGLES), count(MAX_LATTICE_DIVISIONS)]),
  /** The control points as moved: the axis points first (one a height), then ring by ring (the engine's order). */
  points: z.array(finite),
}).superRefine((d, ctx) => {
  const [r, a, h] = d.divisions;
  const expected = 3 * (h + 1) * (1 + r * a);
  if (d.points.length !== expected) ctx.addIssue({ code: 'custom', path: ['points'], message: `must hold ${expected / 3} points (3 numbers each) for ${r} rings of ${a} angles on ${h + 1} levels, got ${d.points.length} numbers` });
  const [ax, ay, az] = d.axis, [rx, ry, rz] = d.reference;
  const crossLength = Math.hypot(ay * rz - az * ry, az * rx - ax * rz, ax * ry - ay * rx);
  if (!(crossLength > 1e-9 * Math.hypot(ax, ay, az) * Math.hypot(rx, ry, rz))) ctx.addIssue({ code: 'custom', path: ['reference'], message: 'must not be parallel to the axis' });
});

const muscle = finite.refine((x) => x >= 0 && x <= 1, 'must lie in [0, 1]');
const hinge = z.object({
  ...base, kind: z.literal('hinge'),
  /** Where along the mesh's y the joint is centred, and the limb's radius. */
  center: finite, radius: positive,
  /** The links' and the joint's lengths along y (the upper link below the joint, the lower above it). */
  upperLength: positive, lowerLength: positive, jointLength: positive,
  /** The joint angle: 0 straight, up to 180; the lower link swings towards -z. */
  angleDeg: finite.refine((a) => a >= 0 && a <= 180, 'must lie in [0, 180] degrees'),
  /** How much each link's muscle swells as the joint bends (0 none, 1 doubling at 180 degrees). */
  muscleUpper: muscle, muscleLower: muscle,
});

export const deformerSchema = z.discriminatedUnion('kind', [taper, twist, bend, warp, grid, polyline, lattice, cylinder, hinge]).superRefine((d, ctx) => {
  if ((d.kind === 'taper' || d.kind === 'twist') && !(d.zMax > d.zMin)) ctx.addIssue({ code: 'custom', path: ['zMax'], message: 'must be greater than zMin' });
  if (d.kind === 'bend') {
    if (!(d.yMax > d.yMin)) ctx.addIssue({ code: 'custom', path: ['yMax'], message: 'must be greater than yMin' });
    else if (Math.abs(d.rate) * (d.yMax - d.yMin) > MAX_BEND_RADIANS) ctx.addIssue({ code: 'custom', path: ['rate'], message: 'bends past a full turn over the region (rate x (yMax - yMin) must be at most 2 pi)' });
  }
  if (d.kind === 'warp' && new Set(d.seeds).size !== d.seeds.length) ctx.addIssue({ code: 'custom', path: ['seeds'], message: 'names a vertex twice' });
});

export type DeformerDoc = z.infer<typeof deformerSchema>;
export type DeformerKind = DeformerDoc['kind'];
export type DeformAxis = (typeof DEFORM_AXES)[number];
export type DeformPlane = (typeof DEFORM_PLANES)[number];
export type GlobalDeformerDoc = Extract<DeformerDoc, { kind: 'taper' | 'twist' | 'bend' }>;
