import { mkdirSync, writeFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { canvasImage, type Decoded, installDecoder, openMeshWorkspace, redPixel, shoot } from './helpers';

/**
 * The GPU path of the lattice (issue 10): the vertex shader's deformation agrees with the
 * engine's (read back by transform feedback), and dragging a control point on the dense tube
 * (1 040 210 vertices) and on the tube at detail 6 (55 730) is timed on the GPU and on the CPU
 * path. Times are reported (reports/ffd-gpu.txt and stdout), never asserted: the machine is
 * shared, and headless Chromium's "GPU" is SwiftShader, on the same two cores.
 */

const REPORT = 'reports/ffd-gpu.txt';
const WARM = 2;

type Mode = 'auto' | 'gpu' | 'cpu';

async function setMode(page: Page, mode: Mode): Promise<void> {
  const button = page.getByTestId('ffd-gpu');
  for (let i = 0; i < 3 && (await button.getAttribute('data-mode')) !== mode; i++) await button.click();
  await expect(button).toHaveAttribute('data-mode', mode);
}

/**
 * Waits until the page has drawn a frame after what it was given and the GL work of that frame
 * is done (a pixel read back); returns how long the read waited for the GL, ms.
 */
function presented(page: Page): Promise<number> {
  return page.evaluate(() => new Promise((resolve) => {
    setTimeout(() => requestAnimationFrame(() => {
      const before = performance.now();
      const canvas = document.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement;
      const gl = canvas.getContext('webgl2')!;
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      resolve(performance.now() - before);
    }), 0);
  }));
}

/** A step's time from the mouse move to its frame presented; of it the page's script (Chrome's ScriptDuration, less the read's wait) and the read's wait for the GL, ms. */
interface Step { total: number; script: number; gl: number }

async function setField(page: Page, testId: string, value: string): Promise<void> {
  await page.getByTestId(testId).fill(value);
  await page.getByTestId(testId).press('Enter');
}

/** Drags the gizmo's x arrow `steps` steps of 3 px (after WARM unmeasured ones): each step's time from the move to its frame presented, ms. */
async function timedDrag(page: Page, steps: number): Promise<Step[]> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const scriptSeconds = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'ScriptDuration')!.value;
  await presented(page);
  await expect.poll(() => redPixel(page, 'preview-canvas')).not.toBeNull();
  const arrow = (await redPixel(page, 'preview-canvas'))!;
  await page.mouse.move(arrow.x, arrow.y);
  await page.mouse.down();
  const times: Step[] = [];
  for (let i = 1; i <= WARM + steps; i++) {
    const script = await scriptSeconds();
    const start = performance.now();
    await page.mouse.move(arrow.x + 3 * i, arrow.y);
    const gl = await presented(page);
    const total = performance.now() - start;
    if (i > WARM) times.push({ total, script: 1000 * (await scriptSeconds() - script) - gl, gl });
  }
  await page.mouse.up();
  await presented(page);
  await page.keyboard.press('Control+z');
  return times;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;
const summary = (steps: Step[]) => {
  const totals = steps.map((s) => s.total);
  return `move to frame presented median ${median(totals).toFixed(0)} ms (min ${Math.min(...totals).toFixed(0)}, max ${Math.max(...totals).toFixed(0)}, ${steps.length} steps);`
    + ` of it the page's script ${median(steps.map((s) => s.script)).toFixed(0)} ms, the last frame's wait for the GL to finish ${median(steps.map((s) => s.gl)).toFixed(0)} ms`;
};

/** The share of pixels of two canvas pictures that differ by more than 24 in some channel. */
async function differing(page: Page, a: string, b: string): Promise<number> {
  await installDecoder(page);
  return page.evaluate(async ([a, b]) => {
    const load = (globalThis as unknown as { decodePicture: Decoded }).decodePicture;
    const [x, y] = [await load(a!), await load(b!)];
    let count = 0;
    for (let i = 0; i < x.length; i += 4) {
      if (Math.abs(x[i]! - y[i]!) > 24 || Math.abs(x[i + 1]! - y[i + 1]!) > 24 || Math.abs(x[i + 2]! - y[i + 2]!) > 24) count++;
    }
    return count / (x.length / 4);
  }, [a, b]);
}

/**
 * The dense tube's timing takes some three minutes here (SwiftShader draws its 2 million
 * triangles in seconds, twice a drag step): only with FFD_GPU_DENSE=1, e.g.
 *   FFD_GPU_DENSE=1 npx playwright test -c e2e/playwright.config.ts e2e/ffd-gpu.spec.ts
 */
const DENSE = process.env.FFD_GPU_DENSE === '1';
/** The drag timings (half a minute on the tube here) run with FFD_GPU_TIMING=1 (or FFD_GPU_DENSE=1); the agreement check always. */
const TIMING = DENSE || process.env.FFD_GPU_TIMING === '1';
const SIZES = [
  ...(DENSE ? [{ sample: 'dense', vertices: '1,040,210', steps: 3 }] : []),
  ...(TIMING ? [{ sample: 'tube', vertices: '55,730', steps: 6 }] : []),
] as const;

test(`the lattice on the GPU: agrees with the engine${TIMING ? `; drag frame times on ${SIZES.map((s) => s.vertices).join(' and ')} vertices, GPU beside CPU` : ''}`, async ({ page }) => {
  test.setTimeout(DENSE ? 400_000 : 120_000);
  const lines: string[] = [];
  await openMeshWorkspace(page, '/#/ffd');
  // a plain tube (detail 2) and a new lattice of unequal degrees, 2 x 3 x 3, its upper points moved across
  await page.getByTestId('new').click();
  await page.getByTestId('add-deformer').selectOption('lattice');
  await setField(page, 'lattice-l', '2');
  await expect(page.getByTestId('deformer-inspector')).toContainText('48 points');
  await page.getByTestId('view-front').click();
  const canvas = (await page.getByTestId('preview-canvas').boundingBox())!;
  await page.keyboard.press('b');
  await page.mouse.move(canvas.x + canvas.width / 2 - 300, canvas.y + 10);
  await page.mouse.down();
  await page.mouse.move(canvas.x + canvas.width / 2 + 300, canvas.y + canvas.height * 0.4, { steps: 5 });
  await page.mouse.up();
  await expect(page.getByTestId('lattice-selection')).toContainText(/\d+ of 48 points selected/);
  for (let i = 0; i < 4; i++) await page.getByTestId('lattice-nudge-x-plus').click();
  // and, from the top, one quadrant's points up: the moves now differ along all three axes (so a weight swapped on any is seen)
  await page.getByTestId('view-top').click();
  await page.keyboard.press('b');
  // (pressed away from the gizmo, which sits at the middle of the selection)
  await page.mouse.move(canvas.x + canvas.width / 2 + 300, canvas.y + canvas.height - 5);
  await page.mouse.down();
  await page.mouse.move(canvas.x + canvas.width / 2 + 2, canvas.y + canvas.height / 2 + 2, { steps: 5 });
  await page.mouse.up();
  await expect(page.getByTestId('lattice-selection')).toContainText(/\b([1-9]|1\d) of 48 points selected/);
  for (let i = 0; i < 3; i++) await page.getByTestId('lattice-nudge-y-plus').click();
  await page.getByTestId('view-front').click();

  await setMode(page, 'gpu');
  await expect(page.getByTestId('ffd-gpu')).toHaveAttribute('data-path', 'gpu');
  await presented(page);
  const check = await page.evaluate(() => (globalThis as unknown as { inbetweenFfdGpuCheck: () => Record<string, number> }).inbetweenFfdGpuCheck());
  lines.push(`correctness (tube detail 2, 2x3x3 lattice, points moved unevenly): ${check.vertices} vertices, largest |GPU - CPU| ${check.maxPositionError!.toExponential(1)}`
    + ` for moves up to ${check.maxMove!.toFixed(2)}; normals (Jacobian vs faces) ${check.meanNormalDeg!.toFixed(2)} deg mean, ${check.p99NormalDeg!.toFixed(2)} deg at the 99th percentile`);
  // the mesh moved, and both paths put every vertex within float rounding of each other (a wrong weight is off by 1e-2 or more)
  expect(check.maxMove).toBeGreaterThan(0.2);
  expect(check.maxPositionError).toBeLessThan(1e-4);
  expect(check.p99NormalDeg).toBeLessThan(10);
  const gpuPicture = await canvasImage(page);
  await shoot(page, '55-ffd-gpu-path');
  await setMode(page, 'cpu');
  await expect(page.getByTestId('ffd-gpu')).toHaveAttribute('data-path', 'cpu');
  await presented(page);
  const cpuPicture = await canvasImage(page);
  await shoot(page, '56-ffd-cpu-path');
  const share = await differing(page, gpuPicture, cpuPicture);
  lines.push(`pictures GPU vs CPU: ${(100 * share).toFixed(2)} % of pixels differ by more than 24 levels (shading: Jacobian vs face normals)`);
  expect(share).toBeLessThan(0.02);

  // timing: the same lattice on the dense tube (with FFD_GPU_DENSE=1), then on the tube at detail 6
  for (const { sample, vertices, steps } of SIZES) {
    await page.getByTestId('mesh-source').selectOption(sample);
    await setField(page, 'mesh-detail', '6');
    await expect(page.getByTestId('mesh-status')).toContainText(`${vertices} vertices`, { timeout: 60_000 });
    for (const mode of ['gpu', 'cpu'] as const) {
      await setMode(page, mode);
      await expect(page.getByTestId('ffd-gpu')).toHaveAttribute('data-path', mode);
      const times = await timedDrag(page, steps);
      lines.push(`${sample} (${vertices} vertices), ${mode.toUpperCase()}: ${summary(times)}`);
      console.log(lines.at(-1));
      if (sample === 'dense' && mode === 'gpu') await shoot(page, '57-ffd-gpu-dense');
    }
  }
  const renderer = await page.evaluate(() => {
    const gl = (document.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement).getContext('webgl2')!;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : 'unknown';
  });
  lines.push(`renderer: ${renderer}; viewport 1440 x 900`);
  mkdirSync('reports', { recursive: true });
  writeFileSync(REPORT, `${lines.join('\n')}\n`);
  console.log(`ffd-gpu report:\n${lines.join('\n')}`);
});
