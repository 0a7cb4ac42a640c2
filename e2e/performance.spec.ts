import { cpus, loadavg } from 'node:os';
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { expect, test, type CDPSession, type Page } from '@playwright/test';
import { summarizeProfile, SourceMaps, type CpuProfile, type Hotspot } from './cpuProfile';
import { openEditor } from './helpers';
import { projectWithKeys } from './perfProject';

/**
 * Issue 16, defect 10: what one pointer move of a path-key drag costs on the main thread, for
 * 40 and 400 keys, in the production build. The numbers are reported (printed, and written to
 * reports/perf.json with a CPU profile summary; the raw profiles go to reports/perf-N.cpuprofile,
 * which DevTools opens), never asserted: machines are shared and noisy. The test asserts only
 * that the drag moved the key. Goal (issue 16): at most 4 ms a move for 40 keys.
 *
 * How: each move is one mouse event sent to the browser's input (the DevTools protocol's
 * Input.dispatchMouseEvent, as a real mouse's arrives) followed by an animation frame and a task
 * (the edit and the views' live parts in the event, the preview's redraw in its
 * requestAnimationFrame, any React commit and its passive effects all land in them). The
 * readouts that follow the drag when it rests (the key's numbers, the length) are measured
 * apart: the pointer held still REST_MS after the moves. Not page.mouse.move: with the button down, Playwright's drag
 * support runs two scripts of its own in the page per move (listeners for an HTML drag, a
 * timer), about 1 ms a move of script that is not the app's. The drag's first WARMUP_MOVES
 * moves (V8 compiling what a move runs) are reported on their own, apart from the moves after.
 * The DevTools protocol's Performance.getMetrics is read before and after, in two sessions:
 * thread time (CPU the main thread used: what the code costs; a loaded machine's preemption
 * does not count) and wall time (how long the main thread was busy, preempted or blocked
 * included). The same loop without a move gives the cost of the measuring itself.
 * Then more of the same drag runs under the V8 sampling profiler, summarized by function
 * through the build's source maps, per move.
 */

const COUNTS = [40, 400] as const;
const MOVES = 30;
/**
 * The drag's first moves, measured on their own: the code a move runs is compiled and
 * optimized by V8 over them (here the first moves cost 2-3 times a later one, and settle by
 * about the tenth), so the MOVES after them are the cost of a move of a drag under way.
 */
const WARMUP_MOVES = 10;
/** Moves under the profiler; PERF_PROFILED_MOVES=40 gives steadier hotspots in a longer run. */
const PROFILED_MOVES: Record<number, number> = { 40: Number(process.env.PERF_PROFILED_MOVES) || 12, 400: Number(process.env.PERF_PROFILED_MOVES) || 5 };
const results: Record<string, unknown> = {};
/** Longer than the editor's SETTLE_MS (250 ms, src/ui/kit/editorContext.tsx): the drag's readouts are brought up to date in it. */
const REST_MS = 400;

type Metrics = Record<string, number>;

async function metrics(cdp: CDPSession): Promise<Metrics> {
  const { metrics: list } = await cdp.send('Performance.getMetrics');
  return Object.fromEntries(list.map((m) => [m.name, m.value]));
}

/** Both clocks at once: thread time and wall time. */
async function both(thread: CDPSession, wall: CDPSession): Promise<[Metrics, Metrics]> {
  return [await metrics(thread), await metrics(wall)];
}

/** One mouse event as the browser's input delivers it (the left button held from press to release). */
async function mouse(cdp: CDPSession, type: 'mouseMoved' | 'mousePressed' | 'mouseReleased', x: number, y: number, held: boolean): Promise<void> {
  await cdp.send('Input.dispatchMouseEvent', { type, x, y, button: 'left', buttons: held ? 1 : 0, clickCount: type === 'mouseMoved' ? 0 : 1, pointerType: 'mouse' });
}

/** Waits an animation frame and a task: what a move scheduled (React, the preview's redraw, effects) has run. */
async function settle(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0))));
}

/** Milliseconds of each metric between two reads. */
function spent(before: Metrics, after: Metrics) {
  const ms = (name: string) => ((after[name] ?? 0) - (before[name] ?? 0)) * 1000;
  return { task: ms('TaskDuration'), script: ms('ScriptDuration'), layout: ms('LayoutDuration'), style: ms('RecalcStyleDuration') };
}
type Spent = ReturnType<typeof spent>;

const round = (x: number) => Math.round(x * 100) / 100;

function stats(values: number[]) {
  const sorted = [...values].sort((a, b) => a - b);
  const at = (q: number) => sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil(q * sorted.length) - 1))]!;
  return { median: round(at(0.5)), p90: round(at(0.9)), mean: round(values.reduce((a, b) => a + b, 0) / values.length), max: round(sorted[sorted.length - 1]!) };
}

function summarize(samples: Spent[]) {
  return {
    task: stats(samples.map((s) => s.task)),
    script: stats(samples.map((s) => s.script)),
    layout: stats(samples.map((s) => s.layout)),
    style: stats(samples.map((s) => s.style)),
  };
}

const pad = (s: string, n: number) => (s.length >= n ? s : s + ' '.repeat(n - s.length));
const num = (x: number) => x.toFixed(2).padStart(7);

test.describe('performance', () => {
  test.afterAll(() => {
    mkdirSync('reports', { recursive: true });
    writeFileSync('reports/perf.json', `${JSON.stringify({
      what: 'main-thread time per pointer move while dragging one path key in the Top view, in ms (not asserted): perMove* after the first moves of the drag, firstMovesThread those',
      goal: 'at most 4 ms a move for 40 keys (issue 16, defect 10)',
      clocks: 'thread: CPU time of the main thread (Performance.getMetrics, threadTicks); wall: time it was busy (timeTicks)',
      profile: 'V8 sampling profiler (100 us) over more moves of the same drag; selfMs/totalMs per move as sampled (wall, profiler overhead included); scaledSelfMs scales them to the thread time of those moves',
      when: new Date().toISOString(),
      machine: { cpu: cpus()[0]?.model, cores: cpus().length, loadavg: loadavg().map(round) },
      results,
    }, null, 2)}\n`);
  });

  for (const count of COUNTS) {
    test(`dragging a key of a ${count}-key path: main-thread time per pointer move (reported, not asserted)`, async ({ page }) => {
      test.setTimeout(90_000);
      await openEditor(page);
      await page.getByTestId('open-file').setInputFiles({ name: `perf-${count}.inbetween.json`, mimeType: 'application/json', buffer: Buffer.from(projectWithKeys(count)) });
      // opened, or the refusal says why
      await expect(page.getByTestId('notice')).toContainText(`Opened perf-${count}`);
      await expect(page.locator('[data-testid^="key-xz-"]')).toHaveCount(count);
      await expect(page.getByTestId('key-xz-0')).toHaveAttribute('data-key-id', 'k1');
      await expect(page.getByTestId(`key-xz-${count - 1}`)).toHaveAttribute('data-key-id', `k${count}`);
      await settle(page);
      await settle(page);

      // the key on top at the middle key's centre (with 400 keys the circles overlap)
      const target = await page.evaluate((middle) => {
        const box = document.querySelector(`[data-testid=key-xz-${middle}]`)!.getBoundingClientRect();
        const x = box.x + box.width / 2, y = box.y + box.height / 2;
        return { testId: document.elementFromPoint(x, y)?.getAttribute('data-testid') ?? null, x, y };
      }, Math.floor(count / 2));
      expect(target.testId).toMatch(/^key-xz-\d+$/);
      const key = page.getByTestId(target.testId!);
      const before = await key.locator('title').textContent();

      const thread = await page.context().newCDPSession(page);
      const wall = await page.context().newCDPSession(page);
      await thread.send('Performance.enable', { timeDomain: 'threadTicks' });
      await wall.send('Performance.enable', { timeDomain: 'timeTicks' });

      // the cost of measuring: the same loop with no move
      const baseline: Spent[] = [];
      for (let i = 0; i < 5; i++) {
        const [t0] = await both(thread, wall);
        await settle(page);
        baseline.push(spent(t0, await metrics(thread)));
      }

      let { x, y } = target;
      await mouse(thread, 'mouseMoved', x, y, false);
      await settle(page);
      let [t0, w0] = await both(thread, wall);
      await mouse(thread, 'mousePressed', x, y, true);
      await settle(page);
      const press = spent(t0, await metrics(thread));

      const moves: Spent[] = [], movesWall: Spent[] = [];
      const firstMoves: Spent[] = [];
      for (let i = 0; i < WARMUP_MOVES; i++) {
        x += 2;
        y += 1.5;
        [t0] = await both(thread, wall);
        await mouse(thread, 'mouseMoved', x, y, true);
        await settle(page);
        firstMoves.push(spent(t0, await metrics(thread)));
      }
      const roundTripMs: number[] = [];
      for (let i = 0; i < MOVES; i++) {
        x += 2;
        y += 1.5;
        [t0, w0] = await both(thread, wall);
        const started = performance.now();
        await mouse(thread, 'mouseMoved', x, y, true);
        await settle(page);
        roundTripMs.push(performance.now() - started);
        const [t1, w1] = await both(thread, wall);
        moves.push(spent(t0, t1));
        movesWall.push(spent(w0, w1));
      }

      // the pointer held still: the readouts follow the drag
      [t0] = await both(thread, wall);
      await page.waitForTimeout(REST_MS);
      await settle(page);
      const rest = spent(t0, await metrics(thread));

      // more of the same drag under the sampling profiler
      const profiled = PROFILED_MOVES[count]!;
      await thread.send('Profiler.enable');
      await thread.send('Profiler.setSamplingInterval', { interval: 100 });
      await thread.send('Profiler.start');
      [t0] = await both(thread, wall);
      for (let i = 0; i < profiled; i++) {
        x += 2;
        y += 1.5;
        await mouse(thread, 'mouseMoved', x, y, true);
        await settle(page);
      }
      const underProfiler = spent(t0, await metrics(thread));
      const { profile } = await thread.send('Profiler.stop');

      [t0] = await both(thread, wall);
      await mouse(thread, 'mouseReleased', x, y, false);
      await settle(page);
      const release = spent(t0, await metrics(thread));

      // the only assertion: the drag moved the key
      await expect(key.locator('title')).not.toHaveText(before!);

      const summary = summarizeProfile(profile as CpuProfile, new SourceMaps(fileURLToPath(new URL('../dist', import.meta.url))), profiled);
      mkdirSync('reports', { recursive: true });
      writeFileSync(`reports/perf-${count}.cpuprofile`, JSON.stringify(profile));
      // the profile samples wall time with the profiler's own overhead: scale to the thread time of those moves
      const scale = summary.busyMs > 0 ? underProfiler.task / profiled / summary.busyMs : 1;
      const top = (list: Hotspot[], n: number) => list.slice(0, n).map((h) => ({
        name: h.name, where: h.where, selfMs: round(h.selfMs), totalMs: round(h.totalMs), scaledSelfMs: round(h.selfMs * scale), scaledTotalMs: round(h.totalMs * scale),
      }));
      const app = summary.hotspots.filter((h) => h.where.startsWith('src/')).sort((a, b) => b.totalMs - a.totalMs);
      const perMove = summarize(moves), perMoveWall = summarize(movesWall);
      const measuring = summarize(baseline);
      const baselineTask = measuring.task;
      results[count] = {
        keys: count,
        draggedKey: target.testId,
        firstMovesThread: { moves: WARMUP_MOVES, ...summarize(firstMoves) },
        moves: MOVES,
        perMoveThread: perMove,
        perMoveWall,
        measuringAloneThread: measuring,
        pressThread: press,
        releaseThread: release,
        restThread: { restMs: REST_MS, ...rest },
        moveAndFrameRoundTripMs: stats(roundTripMs),
        profile: {
          moves: profiled,
          threadTaskMsPerMove: round(underProfiler.task / profiled),
          sampledBusyMsPerMove: round(summary.busyMs),
          scale: round(scale),
          byArea: summary.byArea.slice(0, 25).map((a) => ({ ...a, selfMs: round(a.selfMs), scaledSelfMs: round(a.selfMs * scale) })),
          bySelf: top(summary.hotspots, 40),
          appByTotal: top(app, 40),
        },
      };

      console.log([
        `\n${count} keys, ${MOVES} moves of ${target.testId} after its first ${WARMUP_MOVES}: main-thread ms per move (not asserted; goal <= 4 ms at 40 keys)`,
        `  thread task  median ${num(perMove.task.median)}  p90 ${num(perMove.task.p90)}  (script ${num(perMove.script.median)} / ${num(perMove.script.p90)}, layout ${num(perMove.layout.median)}, style ${num(perMove.style.median)})`,
        `  wall task    median ${num(perMoveWall.task.median)}  p90 ${num(perMoveWall.task.p90)}  (script ${num(perMoveWall.script.median)} / ${num(perMoveWall.script.p90)})`,
        `  first ${WARMUP_MOVES} moves  task median ${num(summarize(firstMoves).task.median)} (script ${num(summarize(firstMoves).script.median)}, max ${num(summarize(firstMoves).script.max)})`,
        `  measuring alone ${num(baselineTask.median)} (script ${num(measuring.script.median)}); press ${num(press.task)}; release ${num(release.task)}; at rest ${REST_MS} ms ${num(rest.task)} (script ${num(rest.script)}); move to frame round trip median ${num(stats(roundTripMs).median)}`,
        `  profile, ${profiled} moves: sampled ${summary.busyMs.toFixed(2)} ms/move for ${(underProfiler.task / profiled).toFixed(2)} ms thread time; scaled self ms/move by area:`,
        ...summary.byArea.slice(0, 10).map((a) => `    ${num(a.selfMs * scale)}  ${a.area}`),
        `  hottest functions, scaled self (total) ms/move:`,
        ...top(summary.hotspots, 20).map((h) => `    ${num(h.scaledSelfMs)} (${num(h.scaledTotalMs)})  ${pad(h.name, 34)} ${h.where}`),
        `  app functions by scaled total (self) ms/move:`,
        ...top(app, 20).map((h) => `    ${num(h.scaledTotalMs)} (${num(h.scaledSelfMs)})  ${pad(h.name, 34)} ${h.where}`),
      ].join('\n'));
    });
  }
});
