import type { Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import { requireFinite, requireInRange, requireInteger } from '../validate';
import { adaptiveGaussTable } from './adaptiveGauss';
import { adaptiveSubdivisionTable } from './adaptiveSubdivision';
import { analyticTable } from './analytic';
import { forwardDifferencingTable } from './forwardDifferencing';
import { gaussTable } from './gauss';
import { MAX_GAUSS_ORDER } from './gaussLegendre';
import type { LengthTable } from './lengthTable';
import { supersamplingTable } from './supersampling';

/** The six ways the chapter names to compute arc length. */
export type ArcLengthMethod =
  | 'analytic'
  | 'forward-differencing'
  | 'supersampling'
  | 'adaptive'
  | 'gauss'
  | 'adaptive-gauss';

export const ARC_LENGTH_METHODS: readonly ArcLengthMethod[] = [
  'analytic', 'forward-differencing', 'supersampling', 'adaptive', 'gauss', 'adaptive-gauss',
];

export interface ArcLengthOptions {
  /** Default 'adaptive-gauss'. */
  method?: ArcLengthMethod;
  /**
   * Relative to the length, for 'adaptive' and 'adaptive-gauss' (and the Newton steps of
   * the inverse). Default 1e-12; 1e-8 for 'adaptive', whose chords converge only as h^2.
   */
  tolerance?: number;
  /** Total number of samples for 'forward-differencing' and 'supersampling'. Default 1000. */
  samples?: number;
  /** Points of the Gauss-Legendre rule for 'gauss' (default 16) and 'adaptive-gauss' (default 5). */
  order?: number;
  /** The part of the curve to measure, in u; default 0 and 1. */
  from?: number;
  to?: number;
}

export const DEFAULT_TOLERANCE = 1e-12;
export const DEFAULT_CHORD_TOLERANCE = 1e-8;
export const DEFAULT_SAMPLES = 1000;
export const DEFAULT_GAUSS_ORDER = 16;
export const DEFAULT_ADAPTIVE_GAUSS_ORDER = 5;

/** Builds the (u, s) table of `curve` over [from, to] by the chosen method. */
export function buildLengthTable(curve: Curve, options: ArcLengthOptions = {}): LengthTable {
  if (!curve || typeof curve.derivative !== 'function') {
    throw new InvalidInputError('curve', 'must be a Curve (see createCurve)');
  }
  const method = options.method ?? 'adaptive-gauss';
  const from = options.from ?? 0;
  const to = options.to ?? 1;
  requireInRange(from, 0, 1, 'from');
  requireInRange(to, 0, 1, 'to');
  if (to < from) throw new InvalidInputError('to', `must not be less than from (${from}), got ${to}`);
  const tolerance = options.tolerance ?? defaultTolerance(method);
  requireFinite(tolerance, 'tolerance');
  if (!(tolerance > 0 && tolerance < 1)) throw new InvalidInputError('tolerance', `must lie in (0, 1), got ${tolerance}`);
  const samples = requireInteger(options.samples ?? DEFAULT_SAMPLES, 1, 1e8, 'samples');
  switch (method) {
    case 'analytic':
      return analyticTable(curve, from, to);
    case 'forward-differencing':
      return forwardDifferencingTable(curve, from, to, samples);
    case 'supersampling':
      return supersamplingTable(curve, from, to, samples);
    case 'adaptive':
      return adaptiveSubdivisionTable(curve, from, to, tolerance);
    case 'gauss':
      return gaussTable(curve, from, to, requireInteger(options.order ?? DEFAULT_GAUSS_ORDER, 1, MAX_GAUSS_ORDER, 'order'));
    case 'adaptive-gauss':
      return adaptiveGaussTable(curve, from, to, tolerance,
        requireInteger(options.order ?? DEFAULT_ADAPTIVE_GAUSS_ORDER, 1, MAX_GAUSS_ORDER, 'order'));
    default:
      throw new InvalidInputError('method', `must be one of ${ARC_LENGTH_METHODS.join(', ')}, got ${String(method)}`);
  }
}

/**
 * Arc length of `curve` between u = from and u = to, s = integral |dP/du| du, by one of
 * the chapter's six methods (default: adaptive Gauss to 1e-12 relative).
 */
export function arcLength(curve: Curve, options: ArcLengthOptions = {}): number {
  const table = buildLengthTable(curve, options);
  const length = table.s[table.leafCount]!;
  if (!Number.isFinite(length)) {
    throw new InvalidInputError('curve', 'is too large to measure: its length overflows a double (coordinates near 1e308?)');
  }
  return length;
}

/** The tolerance a method uses when none is given. */
export function defaultTolerance(method: ArcLengthMethod): number {
  return method === 'adaptive' ? DEFAULT_CHORD_TOLERANCE : DEFAULT_TOLERANCE;
}
