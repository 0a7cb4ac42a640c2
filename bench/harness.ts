/**
 * Timing and printing for the bench. Times are the CPU time of this process (user + system,
 * process.cpuUsage, in microseconds; its helper threads count too, so a side's garbage
 * collection is charged to it), not the wall clock: on a shared machine the wall clock also
 * counts the time other processes hold the core, which falls on whichever side happens to be
 * running then. Every comparison warms both sides up, calibrates how many calls make a
 * round, then runs the rounds of the sides interleaved (A B B A ...) so that what remains of
 * drift (caches and clocks shared with the other processes) hits them alike, and reports the
 * median round of each side.
 */

/** One side of a timing: `run` does `ops` operations and returns something to keep. */
export interface Timed {
  readonly ops: number;
  readonly run: () => number;
}

export interface TimingOptions {
  warmupMs?: number;
  roundMs?: number;
  rounds?: number;
}

/** Keeps results alive so the JIT cannot drop the work. */
export let sink = 0;

/** CPU time of this process in ms (see the file's comment), the clock of every timing here. */
export function cpuNow(): number {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
}

function calibrate(t: Timed, warmupMs: number, roundMs: number): number {
  let calls = 0;
  const start = cpuNow();
  let now = start;
  while (now - start < warmupMs || calls < 3) {
    sink += t.run();
    calls++;
    now = cpuNow();
  }
  const perCall = (now - start) / calls;
  return Math.max(1, Math.round(roundMs / Math.max(perCall, 1e-6)));
}

function round(t: Timed, reps: number): number {
  const start = cpuNow();
  for (let r = 0; r < reps; r++) sink += t.run();
  const elapsed = cpuNow() - start;
  return (elapsed * 1e6) / (reps * t.ops);
}

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
}

/** Median ns per operation of `a` and `b`, measured in interleaved rounds. */
export function compare(a: Timed, b: Timed, options: TimingOptions = {}): { a: number; b: number } {
  const warmupMs = options.warmupMs ?? 120;
  const roundMs = options.roundMs ?? 25;
  const rounds = options.rounds ?? 9;
  const repsA = calibrate(a, warmupMs, roundMs);
  const repsB = calibrate(b, warmupMs, roundMs);
  const ta: number[] = [], tb: number[] = [];
  for (let r = 0; r < rounds; r++) {
    if (r % 2 === 0) {
      ta.push(round(a, repsA));
      tb.push(round(b, repsB));
    } else {
      tb.push(round(b, repsB));
      ta.push(round(a, repsA));
    }
  }
  return { a: median(ta), b: median(tb) };
}

/**
 * Median ns per operation of each of `sides`, measured like `compare` but for any number of
 * sides: every side is warmed up twice over, then each round runs every side once, starting
 * from a different side each round.
 */
export function compareMany(sides: readonly Timed[], options: TimingOptions = {}): number[] {
  const warmupMs = options.warmupMs ?? 120;
  const roundMs = options.roundMs ?? 25;
  const rounds = options.rounds ?? 9;
  // two warm-up passes: code shared between sides (one engine function reached from several
  // sides) sees every side's types before any side is calibrated and timed
  for (const t of sides) calibrate(t, warmupMs / 2, roundMs);
  const reps = sides.map((t) => calibrate(t, warmupMs / 2, roundMs));
  const results: number[][] = sides.map(() => []);
  for (let r = 0; r < rounds; r++) {
    for (let k = 0; k < sides.length; k++) {
      const i = (r + k) % sides.length;
      results[i]!.push(round(sides[i]!, reps[i]!));
    }
  }
  return results.map(median);
}

/**
 * Runs every side given, in turns of a few ms, for `totalMs` in all: for a table whose rows
 * are timed one after another (compareMany each) on code they share (one engine function for
 * several key sets or orders), so that every row's paths are met before that code is first
 * optimized, and no row is timed while code compiled for the rows before it is thrown away and
 * made again. compareMany's own warm-up does this within one row.
 */
export function warmInTurns(sides: readonly Timed[], totalMs: number, turnMs = 2): void {
  for (const start = performance.now(); performance.now() - start < totalMs;) {
    for (const side of sides) for (const turn = performance.now(); performance.now() - turn < turnMs;) side.run();
  }
}

/** Seeded PRNG (mulberry32), so random orders are the same every run. */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export type Row = readonly [measure: string, ours: string, three: string, ratio: string, goal: string, met: string];

const HEADER: Row = ['measure', 'inbetween', 'three.js', 'ratio', 'goal', 'met?'];

/** Prints a plain-text table with the bench's fixed columns. */
export function printTable(title: string, rows: readonly Row[], notes: readonly string[] = []): void {
  printGrid(title, HEADER, rows, notes);
}

/** Prints a plain-text table with any columns: the first left-aligned, the rest right-aligned. */
export function printGrid(title: string, header: readonly string[], rows: ReadonlyArray<readonly string[]>, notes: readonly string[] = []): void {
  const all = [header, ...rows];
  const widths = header.map((_, c) => Math.max(...all.map((r) => r[c]!.length)));
  const line = (r: readonly string[]): string => r.map((cell, c) => (c === 0 ? cell.padEnd(widths[c]!) : cell.padStart(widths[c]!))).join(' | ');
  const rule = widths.map((w) => '-'.repeat(w)).join('-+-');
  console.log(`\n${title}`);
  console.log(line(header));
  console.log(rule);
  for (const r of rows) console.log(line(r));
  for (const n of notes) console.log(`  ${n}`);
}

/** 3 significant digits in exponent form: 1.23e-7; exact 0 as "0". */
export function sci(x: number): string {
  if (x === 0) return '0';
  return x.toExponential(2).replace('e+', 'e');
}

/** A time in ns with sensible precision, or in us/ms when large. */
export function ns(x: number): string {
  if (x >= 1e6) return `${(x / 1e6).toPrecision(3)} ms`;
  if (x >= 1e3) return `${(x / 1e3).toPrecision(3)} us`;
  return `${x.toPrecision(3)} ns`;
}

export function times(x: number): string {
  if (!Number.isFinite(x)) return 'inf';
  return x >= 100 ? `${x.toExponential(1).replace('e+', 'e')}x` : `${x.toPrecision(3)}x`;
}

/** A goal's verdict in a table: "yes", or "NO" to stand out. */
export function met(ok: boolean): string {
  return ok ? 'yes' : 'NO';
}
