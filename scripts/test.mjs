#!/usr/bin/env node
// npm test: type check, unit tests, the packed package's tests, production build (with its
// bundle sizes), browser tests; then one line
// `total: N passed, N failed, N skipped` summed from the Vitest and Playwright JSON reports
// (the type check and the build count as one test each).
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';

const totals = { passed: 0, failed: 0, skipped: 0 };
const failures = [];

function run(label, command, args) {
  console.log(`\n== ${label}: ${command} ${args.join(' ')}`);
  const result = spawnSync(command, args, { stdio: 'inherit', env: process.env });
  return result.status === 0;
}

function readJson(path) {
  try {
    return JSON.parse(readFileSync(path, 'utf8'));
  } catch {
    return null;
  }
}

function step(label, ok) {
  if (ok) totals.passed += 1;
  else {
    totals.failed += 1;
    failures.push(label);
  }
}

mkdirSync('reports', { recursive: true });
for (const file of ['reports/unit.json', 'reports/pack.json', 'reports/e2e.json']) rmSync(file, { force: true });

step('typecheck', run('typecheck', 'npx', ['tsc', '--noEmit']));

/** A Vitest run, its JSON report summed into the totals. */
function vitest(label, report, extra = []) {
  const ok = run(label, 'npx', ['vitest', 'run', ...extra, '--reporter=default', '--reporter=json', `--outputFile=${report}`]);
  const result = readJson(report);
  if (result) {
    totals.passed += result.numPassedTests;
    totals.failed += result.numFailedTests;
    totals.skipped += result.numPendingTests + result.numTodoTests;
    if (result.numFailedTests > 0 || (!ok && result.numFailedTests === 0)) failures.push(label);
    if (!ok && result.numFailedTests === 0) totals.failed += 1; // a suite failed to load
  } else {
    step(`${label} (no report)`, false);
  }
}

vitest('unit tests', 'reports/unit.json');
// the packed package installed in a scratch folder, used from Node, TypeScript and a vite build
vitest('package tests', 'reports/pack.json', ['-c', 'vitest.pack.config.ts']);

const built = run('build', 'npm', ['run', 'build']);
step('build', built);

if (built) {
  const e2eOk = run('browser tests', 'npx', ['playwright', 'test', '-c', 'e2e/playwright.config.ts']);
  const e2e = readJson('reports/e2e.json');
  if (e2e?.stats) {
    totals.passed += e2e.stats.expected + (e2e.stats.flaky ?? 0);
    totals.failed += e2e.stats.unexpected;
    totals.skipped += e2e.stats.skipped;
    if (!e2eOk && e2e.stats.unexpected === 0) {
      totals.failed += 1;
      failures.push('browser tests (run failed)');
    } else if (e2e.stats.unexpected > 0) failures.push('browser tests');
  } else {
    step('browser tests (no report)', false);
  }
} else {
  step('browser tests (not run: the build failed)', false);
}

if (failures.length) console.log(`\nfailed: ${failures.join(', ')}`);
if (existsSync('reports/screenshots')) console.log('screenshots: reports/screenshots/');
console.log(`total: ${totals.passed} passed, ${totals.failed} failed, ${totals.skipped} skipped`);
process.exit(totals.failed > 0 ? 1 : 0);
