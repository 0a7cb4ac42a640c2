import { InvalidInputError } from '../errors';

/** How the segment that starts at a key runs to the next key (Blender's F-curve ipo). */
export type KeyInterpolation = 'constant' | 'linear' | 'bezier';
export const KEY_INTERPOLATIONS: readonly KeyInterpolation[] = ['constant', 'linear', 'bezier'];

/** How a key's two handles are set (Blender's handle types; 'auto-clamped' is HD_AUTO_ANIM). */
export type HandleType = 'free' | 'aligned' | 'vector' | 'auto' | 'auto-clamped';
export const HANDLE_TYPES: readonly HandleType[] = ['free', 'aligned', 'vector', 'auto', 'auto-clamped'];

/** A handle as an offset from its key: [dt, dv], in the track's time and value units. */
export type Handle = readonly [dt: number, dv: number];

/**
 * A key of an articulation variable (the chapter's avar): a value set at a time. The
 * handles are offsets from the key in time and value; the in handle reaches back in time
 * (dt <= 0), the out handle forward (dt >= 0).
 */
export interface ScalarKey {
  time: number;
  value: number;
  /** Of the segment that starts at this key; default 'bezier'. */
  interpolation?: KeyInterpolation;
  /** Default 'auto-clamped'. */
  handleType?: HandleType;
  inHandle?: Handle;
  outHandle?: Handle;
}

/** A key as the track uses it: every field present, handles resolved (see resolveHandles). */
export type ResolvedKey = Readonly<Required<ScalarKey>>;

/** The checked keys, one entry a key; a handle left out is null. */
export interface CheckedKeys {
  readonly times: Float64Array;
  readonly values: Float64Array;
  readonly interpolation: KeyInterpolation[];
  readonly handleType: HandleType[];
  readonly inHandle: Array<Handle | null>;
  readonly outHandle: Array<Handle | null>;
}

/**
 * Checks the keys of a track: at least one, each with a finite time and value, times
 * strictly increasing (the keys sorted, no two at one time), known interpolation and
 * handle type names, handles of two finite numbers. Every refusal names the field in the
 * caller's terms (`keys[3].time`, `keys[0].outHandle`).
 */
export function checkKeys(keys: ReadonlyArray<ScalarKey>): CheckedKeys {
  if (!Array.isArray(keys)) throw new InvalidInputError('keys', `must be an array of keys, got ${String(keys)}`);
  const n = keys.length;
  if (n < 1) throw new InvalidInputError('keys', 'needs at least 1 key, got 0', 'too-few-points', { needed: 1, got: 0 });
  const checked: CheckedKeys = {
    times: new Float64Array(n), values: new Float64Array(n),
    interpolation: [], handleType: [], inHandle: [], outHandle: [],
  };
  for (let i = 0; i < n; i++) {
    const key = keys[i] as ScalarKey | undefined;
    if (typeof key !== 'object' || key === null) throw new InvalidInputError(`keys[${i}]`, `must be a key { time, value }, got ${String(key)}`);
    const time = finite(key.time, i, 'time');
    if (i > 0) {
      const before = checked.times[i - 1]!, gap = time - before;
      if (!(gap > 0)) {
        throw new InvalidInputError(`keys[${i}].time`, `must be later than the key before (${before}), got ${time}: keys are sorted by time, no two at one time`);
      }
      if (!Number.isFinite(gap)) {
        throw new InvalidInputError(`keys[${i}].time`, `is too far from the key before (${before}): their distance overflows a double`);
      }
      if (!Number.isFinite(1 / gap)) {
        // below 2^-1024 (5.6e-309): a segment keeps 1 / span, which would overflow
        throw new InvalidInputError(`keys[${i}].time`, `is too close to the key before (${before}): keys must be at least 1e-308 apart`);
      }
    }
    checked.times[i] = time;
    checked.values[i] = finite(key.value, i, 'value');
    checked.interpolation.push(oneOf(key.interpolation, KEY_INTERPOLATIONS, 'bezier', i, 'interpolation'));
    checked.handleType.push(oneOf(key.handleType, HANDLE_TYPES, 'auto-clamped', i, 'handleType'));
    checked.inHandle.push(handle(key.inHandle, i, 'inHandle'));
    checked.outHandle.push(handle(key.outHandle, i, 'outHandle'));
  }
  return checked;
}

// the field names (keys[i].name) are built only for a refusal: a track of 10 000 keys
// would otherwise make 60 000 strings it never shows

function finite(value: unknown, i: number, name: string): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new InvalidInputError(`keys[${i}].${name}`, `must be a finite number, got ${String(value)}`, 'not-finite', { value: String(value) });
  }
  return value;
}

function oneOf<T extends string>(value: T | undefined, allowed: readonly T[], fallback: T, i: number, name: string): T {
  if (value === undefined) return fallback;
  if (!allowed.includes(value)) throw new InvalidInputError(`keys[${i}].${name}`, `must be one of ${allowed.join(', ')}, got ${String(value)}`);
  return value;
}

function handle(value: Handle | undefined, i: number, name: string): Handle | null {
  if (value === undefined) return null;
  if (!value || typeof value !== 'object' || value.length !== 2) {
    throw new InvalidInputError(`keys[${i}].${name}`, `must be an offset [dt, dv] from its key, got ${String(value)}`);
  }
  for (let d = 0; d < 2; d++) {
    const x = value[d];
    if (typeof x !== 'number' || !Number.isFinite(x)) {
      throw new InvalidInputError(`keys[${i}].${name}`, `${d === 0 ? 'dt' : 'dv'} must be a finite number, got ${String(x)}`, 'not-finite', { value: String(x) });
    }
  }
  // read at once into the resolved handles: no copy needed
  return value;
}
