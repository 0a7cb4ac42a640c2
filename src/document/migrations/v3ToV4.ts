/** The ids version 4 gives the records of a version-3 project (one object, path and camera). */
export const V3_IDS = { object: 'plane', path: 'path', camera: 'camera' } as const;

type Raw = Record<string, unknown>;
const isRecord = (x: unknown): x is Raw => typeof x === 'object' && x !== null && !Array.isArray(x);

/** Each item of a list as `make(item, i)`; anything that is not a list is left for the schema to refuse. */
function withIds<T>(list: unknown, make: (item: unknown, i: number) => T): unknown {
  return Array.isArray(list) ? list.map(make) : list;
}

/**
 * 4 keys every record by a stable id: the one path, the plane that flies it (with its
 * timing and orientation keys) and the camera that rides the plane become records of
 * `paths`, `objects` and `cameras`; every key gets an id (k1.. path keys, d1.. distance keys,
 * v1.. velocity keys, r1.. orientation keys, t1.. the camera target's path; path keys get no
 * time); the duration
 * moves from the timing to the project; the distance curve keeps its version-3 slopes. Malformed parts are carried over as they are, so the
 * schema names what is wrong in the new layout.
 */
export function v3ToV4(project: Raw): Raw {
  const { path, timing, rotation, camera, ...rest } = project;
  const timingRaw = isRecord(timing) ? timing : {};
  const { durationSec, distanceKeys, velocityKeys, ...timingRest } = timingRaw;
  const pathRecord = isRecord(path)
    ? { id: V3_IDS.path, name: 'Path', ...path, keys: withIds(path.keys, (key, i) => (isRecord(key) ? { id: `k${i + 1}`, ...key, timeSec: null } : key)) }
    : path;
  // orientation keys had no typed angles: they read their angles from their orientation
  const rotationRecord = isRecord(rotation)
    ? { ...rotation, eulerOrder: 'YXZ', keys: withIds(rotation.keys, (key, i) => (isRecord(key) ? { id: `r${i + 1}`, ...key, euler: null } : key)) }
    : rotation;
  const pair = (names: [string, string], prefix: string) => (key: unknown, i: number) =>
    Array.isArray(key) ? { id: `${prefix}${i + 1}`, [names[0]]: key[0], [names[1]]: key[1] } : key;
  const cameraRecord = isRecord(camera)
    ? {
      id: V3_IDS.camera, name: 'Camera', rides: V3_IDS.object, ...camera,
      lookAt: isRecord(camera.lookAt)
        ? { ...camera.lookAt, path: withIds(camera.lookAt.path, (position, i) => ({ id: `t${i + 1}`, position })) }
        : camera.lookAt,
    }
    : camera;
  return {
    ...rest,
    durationSec,
    objects: {
      [V3_IDS.object]: {
        id: V3_IDS.object, name: 'Plane', kind: 'plane', pathId: V3_IDS.path,
        timing: isRecord(timing)
          ? {
            ...timingRest,
            distanceKeys: withIds(distanceKeys, pair(['t', 's'], 'd')),
            // version 3 drew its distance curve with the monotone rule and its own end slopes
            distanceSlopes: { interior: 'harmonic', start: null, end: null },
            velocityKeys: withIds(velocityKeys, pair(['t', 'v'], 'v')),
          }
          : timing,
        rotation: rotationRecord,
      },
    },
    paths: { [V3_IDS.path]: pathRecord },
    cameras: { [V3_IDS.camera]: cameraRecord },
    tracks: {}, deformers: {}, lattices: {}, morphs: {},
  };
}
