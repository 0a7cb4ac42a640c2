import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { unzipSync } from 'fflate';
import { expect, test, type Page } from '@playwright/test';
import { type Decoded, installDecoder, shoot, waitForSave } from './helpers';

/**
 * The morph workspace (issue 13): the fox and the owl, feature lines drawn by dragging, t
 * scrubbed, the mesh's points dragged, the GPU's in-between against the CPU engine's (within
 * one 8-bit level for both shaders), grids and lines keyed at two frames (grid sequences), a
 * file that is not a picture refused, pictures kept over a reload, a short WebM export.
 */

type Comparison = { mode: string; width: number; height: number; t: number; maxDiff: number; meanDiff: number; overOne: number; overOneSmooth: number };
const check = (page: Page) => page.evaluate(() => (globalThis as unknown as { inbetweenMorphCheck: () => Comparison | null }).inbetweenMorphCheck());
/** What the preview draws now ("mode t", or null before the pictures are in): cheap to poll, where check draws and compares. */
const shown = (page: Page) => page.evaluate(() => {
  const now = (globalThis as unknown as { inbetweenMorphShown?: () => { mode: string; t: number } | null }).inbetweenMorphShown?.();
  return now ? `${now.mode} ${now.t}` : null;
});

async function openMorph(page: Page): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/#/morph');
  await expect(page.getByTestId('morph-view-a')).toBeVisible();
  await page.waitForFunction(() => (document.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement | null)?.width! > 100);
  // the pictures decoded and the in-between drawn
  await expect.poll(() => shown(page), { timeout: 15_000 }).not.toBeNull();
  await installDecoder(page);
  return errors;
}

// one page for the lot (each load decodes the pictures and starts WebGL in software: seconds); the tests run in order
test.describe.configure({ mode: 'serial' });
let page: Page;
let errors: string[];
test.beforeAll(async ({ browser }, info) => {
  const { baseURL, viewport, userAgent, deviceScaleFactor } = info.project.use;
  page = await (await browser.newContext({ baseURL, viewport, userAgent, deviceScaleFactor })).newPage();
  errors = await openMorph(page);
});
test.afterAll(async () => { await page.context().close(); });

test('the fox and the owl: the GPU in-between agrees with the engine; mesh drags move it, a border point stays on its border, one drag one undo step; the grid keyed at two frames runs between them', async () => {
  await shoot(page, '70-morph-features');
  const lines: string[] = [];
  for (const mode of ['features', 'mesh'] as const) {
    await page.getByTestId(`morph-mode-${mode}`).click();
    await page.getByTestId('morph-t').fill('0.5');
    await page.getByTestId('morph-t').press('Enter');
    // the preview takes the change at its next frame
    await expect.poll(() => shown(page)).toBe(`${mode} 0.5`);
    const c = (await check(page))!;
    lines.push(`${mode}, t = ${c.t}: ${c.width} x ${c.height}, max ${c.maxDiff} levels, mean ${c.meanDiff.toFixed(4)}, ${(100 * c.overOne).toFixed(3)} % of pixels over 1 level (${(100 * c.overOneSmooth).toFixed(3)} % away from edges)`);
    console.log(lines.at(-1));
    // both shaders within one 8-bit level of the engine everywhere (the mesh's passes average by area on the GPU too)
    expect(c.maxDiff).toBeLessThanOrEqual(1);
  }
  await shoot(page, '71-morph-mesh');
  // SwiftShader is a software renderer: auto draws the in-between on the CPU; the button forces the GPU
  await expect(page.getByTestId('morph-path')).toHaveAttribute('data-path', 'cpu');
  await page.getByTestId('morph-path').click();
  await expect(page.getByTestId('morph-path')).toHaveAttribute('data-path', 'gpu');
  const renderer = await page.evaluate(() => {
    const gl = (document.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement).getContext('webgl2')!;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : 'unknown';
  });
  lines.push(`renderer: ${renderer}`);
  mkdirSync('reports', { recursive: true });
  writeFileSync('reports/morph-gpu.txt', `${lines.join('\n')}\n`);
  // back to auto (the CPU on SwiftShader: the GPU's two passes take a good part of a second a draw in software here)
  await page.getByTestId('morph-path').click();
  await page.getByTestId('morph-path').click();
  await expect(page.getByTestId('morph-path')).toHaveAttribute('data-mode', 'auto');
  // mesh mode: a grid point dragged on A moves the in-between, a border point stays on its border, one drag one undo step
  await setT(page, 0.5);
  const point = page.getByTestId('morph-point-a-2-2'), border = page.getByTestId('morph-point-b-2-0');
  const before = await pixels(page, 'cpu');
  const [cx, cy] = [Number(await point.getAttribute('cx')), Number(await point.getAttribute('cy'))];
  const box = await boxOf(page, 'a');
  await page.mouse.move(box.x + cx, box.y + cy);
  await page.mouse.down();
  await page.mouse.move(box.x + cx + 25, box.y + cy + 15, { steps: 3 });
  await page.mouse.up();
  await expect.poll(async () => Number(await point.getAttribute('cx'))).toBeCloseTo(cx + 25, 0);
  const after = await pixels(page, 'cpu');
  let changed = 0;
  for (let k = 0; k < after.data.length; k += 4) if (Math.abs(after.data[k]! - before.data[k]!) > 8) changed++;
  expect(changed).toBeGreaterThan(500);
  // the top border point of B dragged down and sideways: it slides along y = 0
  const bx = Number(await border.getAttribute('cx')), bbox = await boxOf(page, 'b');
  await page.mouse.move(bbox.x + bx, bbox.y + 1);
  await page.mouse.down();
  await page.mouse.move(bbox.x + bx - 20, bbox.y + 60, { steps: 2 });
  await page.mouse.up();
  await expect.poll(async () => Number(await border.getAttribute('cx'))).toBeCloseTo(bx - 20, 0);
  expect(Number(await border.getAttribute('cy'))).toBe(0);
  await shoot(page, '74-morph-mesh-drag');
  const c = (await check(page))!;
  console.log(`mesh after the drags: GPU vs CPU max ${c.maxDiff}, mean ${c.meanDiff.toFixed(3)}, ${(100 * c.overOne).toFixed(2)} % over 1 level`);
  expect(c.maxDiff).toBeLessThanOrEqual(1);
  await page.keyboard.press('Control+z');
  expect(Number(await border.getAttribute('cx'))).toBeCloseTo(bx, 3);
  await page.keyboard.press('Control+z');
  expect(Number(await point.getAttribute('cx'))).toBeCloseTo(cx, 3);
  // a grid sequence: the grid keyed at frame 0, a point dragged at the last frame (which keys the grid there); half way
  // the point is between, the in-between drawn from that grid (the GPU still within a level); undo takes the keys back
  const times = page.getByTestId('morph-key-grid-times');
  await page.getByTestId('morph-key-grid').click();
  await expect(times).toHaveText('grid keyed at frame 0');
  await setFrame(page, 72);
  await page.mouse.move(box.x + cx, box.y + cy);
  await page.mouse.down();
  await page.mouse.move(box.x + cx + 40, box.y + cy, { steps: 2 });
  await page.mouse.up();
  await expect(times).toHaveText('grid keyed at frames 0, 72');
  await expect(page.getByTestId('morph-key-grid')).toHaveAttribute('data-state', 'key');
  await setFrame(page, 36);
  await expect(page.getByTestId('morph-key-grid')).toHaveAttribute('data-state', 'animated');
  const half = Number(await point.getAttribute('cx'));
  expect(half).toBeGreaterThan(cx + 5);
  expect(half).toBeLessThan(cx + 35);
  await shoot(page, '76-morph-grid-sequence');
  // the preview takes the frame at its next draw: its t then is the panel's (t is keyed too)
  const tNow = Number(await page.getByTestId('morph-t').inputValue());
  await expect.poll(() => shown(page).then((c) => Number(c?.split(' ')[1]).toFixed(3))).toBe(tNow.toFixed(3));
  const sequenced = (await check(page))!;
  console.log(`grid sequence, frame 36: GPU vs CPU max ${sequenced.maxDiff} levels, point at ${((half - cx) / 40).toFixed(3)} of the way`);
  expect(sequenced.maxDiff).toBeLessThanOrEqual(1);
  await page.keyboard.press('Control+z');
  await expect(times).toHaveText('grid keyed at frame 0');
  await page.keyboard.press('Control+z');
  await expect(times).toHaveText('key grid');
  expect(errors).toEqual([]);
});

async function setFrame(page: Page, frame: number): Promise<void> {
  await page.getByTestId('frame').fill(String(frame));
  await page.getByTestId('frame').press('Enter');
  await expect(page.getByTestId('frame')).toHaveValue(String(frame));
  await expect(page.getByTestId('time-readout')).toHaveText(`${Number((frame / 24).toFixed(2))} s`);
}

/** The box of picture `side`'s svg overlay, in page pixels. */
const boxOf = async (page: Page, side: 'a' | 'b') => (await page.getByTestId(`morph-svg-${side}`).boundingBox())!;

async function dragLine(page: Page, side: 'a' | 'b', from: [number, number], to: [number, number]): Promise<void> {
  const box = await boxOf(page, side);
  await page.mouse.move(box.x + from[0], box.y + from[1]);
  await page.mouse.down();
  await page.mouse.move(box.x + to[0], box.y + to[1], { steps: 4 });
  await page.mouse.up();
}

async function setT(page: Page, t: number): Promise<void> {
  await page.getByTestId('morph-t').fill(String(t));
  await page.getByTestId('morph-t').press('Enter');
  await expect.poll(() => shown(page).then((c) => Number(c?.split(' ')[1]))).toBe(t);
}

/** The in-between now, as the preview draws it (GPU) or the engine makes it (CPU): RGBA bytes. */
const pixels = async (page: Page, path: 'gpu' | 'cpu') => {
  const got = await page.evaluate((p) => (globalThis as unknown as { inbetweenMorphPixels: (p: string) => { width: number; base64: string } }).inbetweenMorphPixels(p), path);
  return { width: got.width, data: new Uint8Array(Buffer.from(got.base64, 'base64')) };
};

test('three line pairs drawn by dragging carry the pictures: at t = 1/2 every pixel comes from half the pairs\' shift; the lines keyed at two frames run between them', async () => {
  await page.getByTestId('new').click();
  await expect(page.getByTestId('morph-status')).toContainText('0 line pairs');
  // three lines on A (the eyes, the nose line) and partners on B all shifted by the same k CSS pixels: B's lines are A's
  // translated by k / scale picture pixels, so Beier and Neely's map is that translation (any weights), halved at t = 1/2
  const k = 30;
  const pairs: Array<[[number, number], [number, number]]> = [[[110, 170], [150, 172]], [[185, 170], [225, 168]], [[168, 180], [170, 270]]];
  for (const [p, q] of pairs) {
    await dragLine(page, 'a', p, q);
    await expect(page.getByTestId('morph-status')).toContainText('partner on B');
    await dragLine(page, 'b', [p[0] + k, p[1]], [q[0] + k, q[1]]);
  }
  await expect(page.getByTestId('morph-status')).toContainText('3 line pairs');
  await expect(page.getByTestId('morph-line-b-2')).toBeVisible();
  const scale = (await boxOf(page, 'a')).width / 512, shift = k / scale;
  await page.getByTestId('morph-dissolve').selectOption('late');
  await setT(page, 0.5);
  await shoot(page, '72-morph-three-pairs');
  // expected at pixel (i, j): 3/4 of A at x - shift/2 and 1/4 of B at x + shift/2 (bilinear, clamped), from the PNGs themselves
  const result = await page.evaluate(async ({ shift }) => {
    const decode = (globalThis as unknown as { decodePicture: Decoded }).decodePicture;
    const [A, B] = [await decode('samples/morph/fox.png'), await decode('samples/morph/owl.png')];
    const sample = (img: Uint8ClampedArray, x: number, y: number, c: number) => {
      const fx = Math.min(511, Math.max(0, x - 0.5)), fy = Math.min(511, Math.max(0, y - 0.5));
      const i0 = Math.floor(fx), j0 = Math.floor(fy), i1 = Math.min(511, i0 + 1), j1 = Math.min(511, j0 + 1), ax = fx - i0, ay = fy - j0;
      const at = (i: number, j: number) => img[4 * (j * 512 + i) + c]!;
      return (1 - ay) * ((1 - ax) * at(i0, j0) + ax * at(i1, j0)) + ay * ((1 - ax) * at(i0, j1) + ax * at(i1, j1));
    };
    const hooks = globalThis as unknown as { inbetweenMorphPixels: (p: string) => { base64: string } };
    const out: Record<string, { worst: number; mean: number }> = {};
    for (const path of ['cpu', 'gpu']) {
      const got = Uint8Array.from(atob(hooks.inbetweenMorphPixels(path).base64), (ch) => ch.charCodeAt(0));
      let worst = 0, sum = 0, n = 0;
      for (let j = 2; j < 512; j += 5) {
        for (let i = 2; i < 512; i += 5) {
          const x = i + 0.5, y = j + 0.5;
          for (let c = 0; c < 3; c++) {
            const want = 0.75 * sample(A, x - shift / 2, y, c) + 0.25 * sample(B, x + shift / 2, y, c);
            const d = Math.abs(got[4 * (j * 512 + i) + c]! - want);
            worst = Math.max(worst, d); sum += d; n++;
          }
        }
      }
      out[path] = { worst, mean: sum / n };
    }
    return out;
  }, { shift });
  console.log(`three pairs shifted by ${shift.toFixed(2)} px, t = 1/2, late dissolve: CPU worst ${result.cpu!.worst.toFixed(2)} levels (mean ${result.cpu!.mean.toFixed(3)}), GPU worst ${result.gpu!.worst.toFixed(2)} (mean ${result.gpu!.mean.toFixed(3)})`);
  expect(result.cpu!.worst).toBeLessThan(1.01);
  expect(result.gpu!.worst).toBeLessThan(1.51);
  // and t = 0 is A itself, t = 1 is B
  await setT(page, 0);
  const atZero = await pixels(page, 'cpu');
  expect(Array.from(atZero.data.slice(4 * (262 * 512 + 202), 4 * (262 * 512 + 202) + 3)).every((v) => v < 60)).toBe(true);   // the fox's eye
  // select a pair, delete it (one undo step brings it back)
  await page.getByTestId('morph-end-a-0-0').click();
  await page.keyboard.press('Delete');
  await expect(page.getByTestId('morph-status')).toContainText('2 line pairs');
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('morph-status')).toContainText('3 line pairs');
  await page.getByTestId('morph-field').check();
  await expect(page.getByTestId('morph-field-a')).toBeVisible();
  await shoot(page, '73-morph-field');
  await page.getByTestId('morph-end-a-0-1').click();
  await shoot(page, '73-morph-field-selected');
  await page.getByTestId('morph-field').uncheck();
  // the lines keyed over time: keyed at frame 12, an end dragged at frame 0 keys them there; at frame 6 the end is between
  const times = page.getByTestId('morph-key-lines-times'), end = page.getByTestId('morph-end-b-1-1');
  await setFrame(page, 12);
  await page.getByTestId('morph-key-lines').click();
  await expect(times).toHaveText('lines keyed at frame 12');
  await setFrame(page, 0);
  const [ex, ey] = [Number(await end.getAttribute('cx')), Number(await end.getAttribute('cy'))], bbox = await boxOf(page, 'b');
  await page.mouse.move(bbox.x + ex, bbox.y + ey);
  await page.mouse.down();
  await page.mouse.move(bbox.x + ex, bbox.y + ey + 40, { steps: 2 });
  await page.mouse.up();
  await expect(times).toHaveText('lines keyed at frames 0, 12');
  const moved = Number(await end.getAttribute('cy')) - ey;
  expect(moved).toBeGreaterThan(30);
  await setFrame(page, 6);
  const between = Number(await end.getAttribute('cy')) - ey;
  expect(between).toBeGreaterThan(0.3 * moved);
  expect(between).toBeLessThan(0.7 * moved);
  await page.keyboard.press('Control+z');
  await expect(times).toHaveText('lines keyed at frame 12');
  await page.keyboard.press('Control+z');
  await expect(times).toHaveText('key lines');
  expect(errors).toEqual([]);
});

test('a file that is not a picture is refused, the project kept; an opened picture comes back after a reload; a WebM export plays for the shot\'s duration, the PNG zip\'s first and last frames are A and B; an export cancelled', async () => {
  const srcA = await page.getByTestId('morph-view-a').locator('img').getAttribute('src');
  await page.getByTestId('morph-file-a').setInputFiles({ name: 'notes.txt', mimeType: 'text/plain', buffer: Buffer.from('not a picture at all') });
  await expect(page.getByTestId('notice')).toContainText('notes.txt is not a PNG or JPEG picture');
  await expect(page.getByTestId('notice')).toContainText('The project was not changed');
  expect(await page.getByTestId('morph-view-a').locator('img').getAttribute('src')).toBe(srcA);
  // a real PNG (a screenshot of the page, 1440 x 900) as picture B: kept at the working size, saved, back after a reload
  const png = await page.screenshot();
  await page.getByTestId('morph-file-b').setInputFiles({ name: 'screen.png', mimeType: 'image/png', buffer: png });
  await expect(page.getByTestId('notice')).toContainText('Opened screen.png as picture B (512 x 512)');
  await expect(page.getByTestId('morph-view-b').locator('img')).toHaveAttribute('src', /^data:image\/png;base64,/);
  await waitForSave(page);
  await page.reload();
  await expect(page.getByTestId('morph-view-b').locator('img')).toHaveAttribute('src', /^data:image\/png;base64,/);
  await expect(page.getByTestId('morph-view-a').locator('img')).toHaveAttribute('src', srcA!);
  await expect.poll(() => shown(page), { timeout: 15_000 }).not.toBeNull();
  await installDecoder(page);                                 // a new page since the reload
  await shoot(page, '75-morph-opened-b');
  // the export: a WebM that plays for the project's duration, with progress; an export cancelled
  // the sample project file, made half a second long (13 frames) so the export is short, opened as a person opens a file
  const sample = JSON.parse(readFileSync('public/samples/fox-into-owl.inbetween.json', 'utf8'));
  sample.durationSec = 0.5;
  sample.tracks.a1.keys[1].timeSec = 0.5;
  await page.getByTestId('open-file').setInputFiles({ name: 'short.inbetween.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(sample)) });
  await expect(page.getByTestId('morph-export')).toContainText('Export 13 frames');
  const downloading = page.waitForEvent('download', { timeout: 60_000 });
  await page.getByTestId('morph-export-webm').click();
  await expect(page.getByTestId('morph-export-progress')).toBeVisible();
  const file = await downloading;
  expect(file.suggestedFilename()).toBe('Fox_into_owl.webm');
  const bytes = await readFile((await file.path())!);
  const duration = await page.evaluate(async (b64) => {
    const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const video = document.createElement('video');
    video.src = URL.createObjectURL(new Blob([data], { type: 'video/webm' }));
    await new Promise((resolve, reject) => { video.onloadedmetadata = resolve; video.onerror = () => reject(new Error('the video did not load')); });
    return { duration: video.duration, width: video.videoWidth, height: video.videoHeight };
  }, bytes.toString('base64'));
  console.log(`WebM: ${bytes.length} bytes, ${duration.duration} s, ${duration.width} x ${duration.height}`);
  expect(duration.duration).toBeGreaterThan(0.45);
  expect(duration.duration).toBeLessThan(0.6);
  expect([duration.width, duration.height]).toEqual([512, 512]);
  // PNG frames in a zip: 13 of them, the first the fox itself (t = 0), the last the owl (t = 1)
  const zipping = page.waitForEvent('download', { timeout: 60_000 });
  await page.getByTestId('morph-export-png').click();
  const zip = await zipping;
  expect(zip.suggestedFilename()).toBe('Fox_into_owl-frames.zip');
  const files = unzipSync(new Uint8Array(await readFile((await zip.path())!)));
  const names = Object.keys(files).sort();
  expect(names).toHaveLength(13);
  expect([names[0], names[12]]).toEqual(['frame-0001.png', 'frame-0013.png']);
  const same = await page.evaluate(async ([first, last]) => {
    const pixelsOf = (globalThis as unknown as { decodePicture: Decoded }).decodePicture;
    const differ = (x: Uint8ClampedArray, y: Uint8ClampedArray) => x.length === y.length ? x.reduce((n, v, k) => Math.max(n, Math.abs(v - y[k]!)), 0) : Infinity;
    return [differ(await pixelsOf(`data:image/png;base64,${first}`), await pixelsOf('samples/morph/fox.png')),
      differ(await pixelsOf(`data:image/png;base64,${last}`), await pixelsOf('samples/morph/owl.png'))];
  }, [Buffer.from(files[names[0]!]!).toString('base64'), Buffer.from(files[names[12]!]!).toString('base64')]);
  expect(same).toEqual([0, 0]);
  // a PNG export cancelled part way: nothing downloaded, said so
  await page.getByTestId('morph-export-png').click();
  await expect(page.getByTestId('morph-export-progress')).toBeVisible();
  await page.getByTestId('morph-export-cancel').click();
  await expect(page.getByTestId('notice')).toContainText('The export was cancelled');
  await expect(page.getByTestId('morph-export-progress')).toHaveCount(0);
  expect(errors).toEqual([]);
});
