import type { DeformerKind, Project, TrackTarget } from '../../../document/index';

/** One number of a deformer as the inspector shows it. */
export interface NumberSpec {
  readonly field: string;
  readonly label: string;
  readonly help: string;
  readonly step: number;
  readonly digits: number;
  readonly unit?: string;
  readonly min?: number;
  readonly max?: number;
}

const region = (lo: string, hi: string, what: string): NumberSpec[] => [
  { field: lo, label: lo, help: `Where the ${what} starts along the axis`, step: 0.05, digits: 3 },
  { field: hi, label: hi, help: `Where the ${what} ends along the axis; beyond it the shape follows the end rigidly`, step: 0.05, digits: 3 },
];

/** The numbers of each kind that are typed, scrubbed and keyed (the avars of a deformer). */
export const NUMBER_SPECS: Record<DeformerKind, readonly NumberSpec[]> = {
  taper: [
    ...region('zMin', 'zMax', 'taper'),
    { field: 'scaleMin', label: 'r(zMin)', help: 'Scale across the axis at zMin', step: 0.01, digits: 3, min: 0.001 },
    { field: 'scaleMax', label: 'r(zMax)', help: 'Scale across the axis at zMax', step: 0.01, digits: 3, min: 0.001 },
  ],
  twist: [
    ...region('zMin', 'zMax', 'twist'),
    { field: 'angleMinDeg', label: 'θ(zMin)', help: 'Turn about the axis at zMin', step: 1, digits: 1, unit: '°' },
    { field: 'angleMaxDeg', label: 'θ(zMax)', help: 'Turn about the axis at zMax', step: 1, digits: 1, unit: '°' },
  ],
  bend: [
    ...region('yMin', 'yMax', 'bend'),
    { field: 'y0', label: 'y0', help: 'The centre of the bend: where the bend angle is zero', step: 0.05, digits: 3 },
    { field: 'rate', label: 'rate', help: 'Bend per unit of length (1 / the radius of the bend), in radians', step: 0.01, digits: 3, unit: 'rad/unit' },
  ],
  warp: [
    { field: 'displacement.0', label: 'dx', help: 'How far the seed vertices move in x', step: 0.01, digits: 3 },
    { field: 'displacement.1', label: 'dy', help: 'How far the seed vertices move in y', step: 0.01, digits: 3 },
    { field: 'displacement.2', label: 'dz', help: 'How far the seed vertices move in z', step: 0.01, digits: 3 },
    { field: 'power', label: 'k', help: 'The fall-off S(i): 0 linear, below 0 elastic (a sharp pull), above 0 rigid (a broad one)', step: 0.1, digits: 2, min: -10, max: 10 },
  ],
  grid: [],
  polyline: [],
  lattice: [],
  cylinder: [],
  hinge: [
    { field: 'angleDeg', label: 'angle', help: 'The joint angle: 0 straight, up to 180 degrees; the joint lattice keeps the skin from folding', step: 1, digits: 1, unit: '°', min: 0, max: 180 },
    { field: 'center', label: 'joint at', help: 'Where along y the joint is centred', step: 0.05, digits: 3 },
    { field: 'jointLength', label: 'joint', help: 'How long the joint lattice is along y', step: 0.05, digits: 3, min: 0.001 },
    { field: 'radius', label: 'radius', help: 'The limb\'s radius (the lattices are 1.25 times it either side)', step: 0.01, digits: 3, min: 0.001 },
    { field: 'muscleUpper', label: 'upper muscle', help: 'How much the upper link swells as the joint bends', step: 0.05, digits: 2, min: 0, max: 1 },
    { field: 'muscleLower', label: 'lower muscle', help: 'How much the lower link swells as the joint bends', step: 0.05, digits: 2, min: 0, max: 1 },
  ],
};

/** A deformer's keyed number in words: the inspector's label, or a lattice point by its (i, j, k) and axis. */
export function deformerFieldLabel(project: Project, target: TrackTarget): string | undefined {
  const record = target.collection === 'deformers' ? project.deformers[target.recordId] : undefined;
  if (!record) return undefined;
  const spec = NUMBER_SPECS[record.kind].find((s) => s.field === target.field);
  if (spec) return spec.label;
  const [name, index] = target.field.split('.');
  if (index === undefined) return target.field;
  const n = Number(index), axis = 'xyz'[n % 3];
  if (name === 'points' && record.kind === 'lattice') {
    const [, m, k] = record.divisions;
    const q = Math.floor(n / 3), kk = q % (k + 1), j = Math.floor(q / (k + 1)) % (m + 1), i = Math.floor(q / ((k + 1) * (m + 1)));
    return `point (${i}, ${j}, ${kk}) ${axis}`;
  }
  return name === 'points' ? `point ${Math.floor(n / 3)} ${axis}` : `${name} ${axis}`;
}
