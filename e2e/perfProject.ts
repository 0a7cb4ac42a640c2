import { readFileSync } from 'node:fs';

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
