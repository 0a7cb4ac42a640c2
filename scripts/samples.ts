// Writes the sample projects in public/samples from the code that makes them (npm run samples).
// tests/document/samples.test.ts checks the files are up to date.
import { mkdirSync, writeFileSync } from 'node:fs';
import { cameraDemos, drawMorphSample, MESH_DEMOS, MESH_SAMPLES, MORPH_SAMPLES, morphSampleProject, objText, sampleMesh, sampleProject, serializeProject, SHAPE_SAMPLES, shapeSample, solidSampleProject } from '../src/document/index';
import { encodePng } from './png';

export const SAMPLE_FILES: Record<string, () => string | Uint8Array> = {
  'sample-flight.inbetween.json': () => serializeProject(sampleProject()),
  ...Object.fromEntries(cameraDemos().map((d) => [`demo-${d.id}.inbetween.json`, () => serializeProject(d.project())])),
  ...Object.fromEntries(MESH_DEMOS.map((d) => [`${d.id}.inbetween.json`, () => serializeProject(d.project())])),
  // the sample meshes as OBJ files, to import into the deform workspace or anywhere else
  // the dense tube is the tube made finer (for the GPU preview): no file of its own
  ...Object.fromEntries(MESH_SAMPLES.filter((name) => name !== 'dense').map((name) => [`meshes/${name}.obj`, () => objText(sampleMesh(name, 1), name)])),
  // the morph workspace's sample project (its pictures are the samples, by name) and its pictures, drawn in code
  // (document/morphSample.ts) at the working size
  'fox-into-owl.inbetween.json': () => serializeProject(morphSampleProject()),
  ...Object.fromEntries(MORPH_SAMPLES.map((name) => [`morph/${name}.png`, () => encodePng(512, 512, drawMorphSample(name, 512, 512))])),
  // the shape workspace's sample project (its shapes are the samples, by name)
  'blob-into-cube.inbetween.json': () => serializeProject(solidSampleProject()),
  // the shape-interpolation objects (src/document/meshes/shapeSamples.ts), and the face's blend-shape targets (same vertices)
  ...Object.fromEntries(SHAPE_SAMPLES.map((name) => [`meshes/shape-${name}.obj`, () => objText(shapeSample(name, 1).mesh, `shape ${name}`)])),
  ...Object.fromEntries((shapeSample('face', 1).targets ?? []).map((target, k) => [`meshes/shape-face-${target.name}.obj`, () => {
    const face = shapeSample('face', 1);
    return objText({ positions: face.targets![k]!.positions, indices: face.mesh.indices }, `shape face ${target.name}`);
  }])),
};

if (process.argv[1]?.endsWith('samples.ts')) {
  mkdirSync(new URL('../public/samples/meshes', import.meta.url), { recursive: true });
  mkdirSync(new URL('../public/samples/morph', import.meta.url), { recursive: true });
  for (const [name, make] of Object.entries(SAMPLE_FILES)) writeFileSync(new URL(`../public/samples/${name}`, import.meta.url), make());
}
