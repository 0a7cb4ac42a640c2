// Writes the sample projects in public/samples from the code that makes them (npm run samples).
// tests/document/samples.test.ts checks the files are up to date.
import { writeFileSync } from 'node:fs';
import { cameraDemos, sampleProject, serializeProject } from '../src/document/index';

export const SAMPLE_FILES: Record<string, () => string> = {
  'sample-flight.inbetween.json': () => serializeProject(sampleProject()),
  ...Object.fromEntries(cameraDemos().map((d) => [`demo-${d.id}.inbetween.json`, () => serializeProject(d.project())])),
};

if (process.argv[1]?.endsWith('samples.ts')) {
  for (const [name, make] of Object.entries(SAMPLE_FILES)) writeFileSync(new URL(`../public/samples/${name}`, import.meta.url), make());
}
