import { readFileSync } from 'node:fs';
import { addDeformer, baseMesh, boundsOf, defaultDeformer, meshProject, type Project } from '../src/document/index';

/**
 * A v4 project like the sample flight (its plane, timing, rotation keys and camera) but with
 * `count` path keys k1..kN on a smooth curve: a widening spiral in the Top view (x, z) that
 * rises and falls in the Front view (x, y), so no two keys coincide in either view.
 */
export function projectWithKeys(count: number): string {
  const sample = JSON.parse(readFileSync(new URL('../public/samples/sample-flight.inbetween.json', import.meta.url), 'utf8'));
  // each key is the sample's first key with its id and position changed, so fields the schema adds later carry over
  const template = sample.paths.path.keys[0];
  const keys = [];
  for (let i = 0; i < count; i++) {
    const f = i / (count - 1);
    const angle = 3 * Math.PI * f;
    const radius = 2 + 6 * f;
    const round = (x: number) => Math.round(x * 1000) / 1000;
    keys.push({
      ...template,
      id: `k${i + 1}`,
      position: [round(radius * Math.cos(angle)), round(1.5 + Math.sin(5 * angle) * 0.8), round(radius * Math.sin(angle))],
      ...('timeSec' in template ? { timeSec: null } : {}),
    });
  }
  sample.name = `Perf ${count} keys`;
  sample.paths.path.keys = keys;
  return JSON.stringify(sample);
}

/** Run directly (npx tsx e2e/perfProject.ts 400 > file.json) to write the project to try it by hand. */
if (import.meta.url === `file://${process.argv[1]}`) process.stdout.write(projectWithKeys(Number(process.argv[2] ?? 40)));

/** 100 tracks of 100 keys (a lattice's first 100 coordinates, a key a frame): issue 11's 10 000 keys. */
export function tenThousandKeys(): Project {
  const source = { kind: 'sample' as const, sample: 'tube' as const, detail: 1 };
  let project = addDeformer(meshProject('10 000 keys', source), 'm1', defaultDeformer('lattice', boundsOf(baseMesh(source).positions))).project;
  const lattice = project.deformers.f1!;
  if (lattice.kind !== 'lattice') throw new Error('not a lattice');
  const tracks: Project['tracks'] = {};
  for (let f = 0; f < 100; f++) {
    const id = `a${f + 1}`;
    tracks[id] = {
      id, target: { collection: 'deformers', recordId: 'f1', field: `points.${f}` },
      keys: Array.from({ length: 100 }, (_, k) => ({
        id: `a${k + 1}`, timeSec: k / 24, value: lattice.points[f]! + 0.05 * Math.sin(k / 5 + f), interpolation: 'bezier' as const, handleType: 'auto-clamped' as const, inHandle: null, outHandle: null,
      })),
    };
  }
  project = { ...project, durationSec: 100 / 24, tracks };
  return project;
}

