import { addMesh } from './commands/deform';
import { baseMesh } from './evaluate/mesh';
import { terrainHeight } from './meshes/terrain';
import { flightProject, pathKeys } from './sample';
import type { MeshSource, Project, Vec3 } from './schema/index';

/** The terrain the path tools' sample opens on (detail 2: 65 x 65 vertices, 8 192 triangles). */
export const PATH_TOOLS_TERRAIN: MeshSource = { kind: 'sample', sample: 'terrain', detail: 2 };

/** How high over the ground the sample's path flies, in world units. */
const FLIGHT_HEIGHT_M = 1.2;

/**
 * The path tools' sample (`#/path-tools`): the flight project's plane flying a path 1.2 units
 * over the terrain (its keys over a valley between the hills, following the ground's rise and
 * fall), and the terrain as a mesh with an empty stack. The Surface panel makes a path across
 * it or down it, and sends that to the plane as its motion path, riding the ground.
 */
export function pathToolsSampleProject(): Project {
  // the mesh's heights are terrainHeight less its lowest vertex (it stands on the ground)
  const rest = baseMesh(PATH_TOOLS_TERRAIN).positions;
  let minY = Infinity;
  for (let i = 1; i < rest.length; i += 3) minY = Math.min(minY, rest[i]!);
  const above = (x: number, z: number): Vec3 => [x, Math.round((terrainHeight(x, z) - minY + FLIGHT_HEIGHT_M) * 1e6) / 1e6, z];
  const points: Vec3[] = [above(-4.2, -3.5), above(-2, -1.8), above(0, -0.6), above(1.8, 1.2), above(3.2, 3.6)];
  const flight = flightProject({
    name: 'Over the hills',
    durationSec: 6,
    path: { kind: 'catmull-rom', parameterization: 'centripetal', closed: false, keys: pathKeys(points) },
  });
  return addMesh(flight, 'Terrain', PATH_TOOLS_TERRAIN).project;
}
