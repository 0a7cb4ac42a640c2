// Writes the sample projects in public/samples from the code that makes them (npm run samples).
// tests/document/samples.test.ts checks the files are up to date.
import { mkdirSync, writeFileSync } from 'node:fs';
import { cameraDemos, MESH_DEMOS, MESH_SAMPLES, objText, sampleMesh, sampleProject, serializeProject } from '../src/document/index';

export const SAMPLE_FILES: Record<string, () => string> = {
  'sample-flight.inbetween.json': () => serializeProject(sampleProject()),
  ...Object.fromEntries(cameraDemos().map((d) => [`demo-${d.id}.inbetween.json`, () => serializeProject(d.project())])),
  ...Object.fromEntries(MESH_DEMOS.map((d) => [`${d.id}.inbetween.json`, () => serializeProject(d.project())])),
  // the sample meshes as OBJ files, to import into the deform workspace or anywhere else
  // the dense tube is the tube made finer (for the GPU preview): no file of its own
  ...Object.fromEntries(MESH_SAMPLES.filter((name) => name !== 'dense').map((name) => [`meshes/${name}.obj`, () => objText(sampleMesh(name, 1), name)])),
};

if (process.argv[1]?.endsWith('samples.ts')) {
  mkdirSync(new URL('../public/samples/meshes', import.meta.url), { recursive: true });
  for (const [name, make] of Object.entries(SAMPLE_FILES)) writeFileSync(new URL(`../public/samples/${name}`, import.meta.url), make());
}
