import { mkdirSync, writeFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';

/**
 * The morph's GPU frame time at 1024 x 1024 (issue 13's goal: 60 frames a second in Chromium),
 * reported, never asserted: the fox and the owl scaled up to 1024 x 1024, the feature-line
 * shader and the mesh's two passes each drawn into a target and finished (a one-pixel read)
 * a frame after one to warm up (two frames each: a software renderer takes seconds). Here WebGL is SwiftShader, a software
 * renderer on the machine's two shared cores, so the numbers say what this machine does, not
 * what a GPU does. Written to reports/morph-gpu-timing.txt. A measurement of 11-26 s here, so
 * there only when asked (the GPU's agreement with the engine is morph.spec's, every run):
 *   MORPH_GPU_TIMING=1 npx playwright test -c e2e/playwright.config.ts e2e/morphGpuTiming.spec.ts
 */
if (process.env.MORPH_GPU_TIMING === '1') test('the morph\'s GPU frame time at 1024 x 1024, feature lines and mesh (reported)', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/#/morph');
  const shown = () => page.evaluate(() => {
    const now = (globalThis as unknown as { inbetweenMorphShown?: () => { mode: string } | null }).inbetweenMorphShown?.();
    return now ? now.mode : null;
  });
  await expect.poll(shown, { timeout: 15_000 }).not.toBeNull();
  const lines: string[] = [];
  for (const mode of ['features', 'mesh'] as const) {
    await page.getByTestId(`morph-mode-${mode}`).click();
    await expect.poll(shown).toBe(mode);
    const timing = await page.evaluate(() => (globalThis as unknown as {
      inbetweenMorphGpuTiming: (side: number, frames: number) => { msPerFrame: number; frames: number } | null;
    }).inbetweenMorphGpuTiming(1024, 1));
    expect(timing).not.toBeNull();
    lines.push(`GPU frame time, ${mode}, 1024 x 1024: ${timing!.msPerFrame.toFixed(0)} ms a frame (${(1000 / timing!.msPerFrame).toFixed(2)} frames a second; goal 60), one frame after one to warm up`);
    console.log(lines.at(-1));
  }
  const renderer = await page.evaluate(() => {
    const gl = (document.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement).getContext('webgl2')!;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : 'unknown';
  });
  lines.push(`renderer: ${renderer}`);
  console.log(lines.at(-1));
  mkdirSync('reports', { recursive: true });
  writeFileSync('reports/morph-gpu-timing.txt', `${lines.join('\n')}\n`);
  expect(errors).toEqual([]);
});
