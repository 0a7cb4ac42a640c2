import { createHash } from 'node:crypto';
import { mkdirSync } from 'node:fs';
import { expect, type Locator, type Page } from '@playwright/test';

export const SCREENSHOTS = 'reports/screenshots';

/** Saves a screenshot where a person can look at it (Playwright wipes test-results/). */
export async function shoot(page: Page, name: string): Promise<void> {
  mkdirSync(SCREENSHOTS, { recursive: true });
  await page.screenshot({ path: `${SCREENSHOTS}/${name}.png` });
}

/** Opens the editor and waits for the path and the 3D preview. */
export async function openEditor(page: Page): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/#/path');
  await expect(page.getByTestId('curve-xz')).toHaveAttribute('d', /M.*L/);
  await expect(page.getByTestId('preview-canvas')).toBeVisible();
  await page.waitForFunction(() => (document.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement).width > 100);
  expect(errors).toEqual([]);
}

/** The preview canvas as a data URL (the renderer keeps its drawing buffer). */
export async function canvasImage(page: Page): Promise<string> {
  return page.getByTestId('preview-canvas').evaluate((canvas: HTMLCanvasElement) => canvas.toDataURL('image/png'));
}

/** How many distinct colours the canvas shows, from a coarse sample: a blank canvas has one. */
export async function canvasColourCount(page: Page): Promise<number> {
  return page.getByTestId('preview-canvas').evaluate((canvas: HTMLCanvasElement) => {
    const copy = document.createElement('canvas');
    copy.width = 160;
    copy.height = 100;
    const context = copy.getContext('2d')!;
    context.drawImage(canvas, 0, 0, copy.width, copy.height);
    const data = context.getImageData(0, 0, copy.width, copy.height).data;
    const colours = new Set<number>();
    for (let i = 0; i < data.length; i += 4) colours.add((data[i]! << 16) | (data[i + 1]! << 8) | data[i + 2]!);
    return colours.size;
  });
}

/** The centre of an element once layout has settled (two reads 100 ms apart agree). */
export async function centerOf(locator: Locator): Promise<{ x: number; y: number }> {
  let last = '';
  for (let attempt = 0; attempt < 30; attempt++) {
    const box = (await locator.boundingBox())!;
    const here = `${box.x.toFixed(1)},${box.y.toFixed(1)}`;
    if (here === last) return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
    last = here;
    await locator.page().waitForTimeout(100);
  }
  throw new Error('the element kept moving');
}

/** Drags like a hand does: press, several moves, release. */
export async function drag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move((from.x + to.x) / 2, (from.y + to.y) / 2, { steps: 4 });
  await page.mouse.move(to.x, to.y, { steps: 4 });
  await page.mouse.up();
}

export async function keyCount(page: Page): Promise<number> {
  return page.locator('[data-testid^="key-xz-"]').count();
}

/** Waits until the autosave has written the latest change. */
export async function waitForSave(page: Page): Promise<void> {
  await expect(page.getByTestId('save-state')).toHaveText('Saved');
}

/**
 * The path in world units, as the page shows it: every key's coordinates (from its
 * tooltip) and the length. Unlike the SVG path data it does not change when a view is
 * framed or resized, only when the path does.
 */
export async function pathSignature(page: Page): Promise<string> {
  await expect(page.locator('[data-testid^="key-xz-"]').first()).toBeAttached();
  const keys = await page.locator('[data-testid^="key-xz-"] title').allTextContents();
  const length = (await page.getByTestId('path-length').textContent()) ?? '';
  return `${keys.join(' ')} | ${length}`;
}

/**
 * A pixel of a three.js gizmo's pure colour on a canvas, in page coordinates: its x handle is
 * pure red (its ring when rotating, its arrow when moving), its y handle pure green. The
 * plane is a softer red, the scene has no pure green.
 */
export async function gizmoPixel(page: Page, testId: string, colour: 'red' | 'green'): Promise<{ x: number; y: number } | null> {
  const canvas = page.getByTestId(testId);
  const box = (await canvas.boundingBox())!;
  const found = await canvas.evaluate((element: HTMLCanvasElement, green: boolean) => {
    const copy = document.createElement('canvas');
    copy.width = element.clientWidth;
    copy.height = element.clientHeight;
    const context = copy.getContext('2d')!;
    context.drawImage(element, 0, 0, copy.width, copy.height);
    const { data, width, height } = context.getImageData(0, 0, copy.width, copy.height);
    for (let y = 0; y < height; y += 2) {
      for (let x = 0; x < width; x += 2) {
        const i = (y * width + x) * 4;
        const [r, g, b] = [data[i]!, data[i + 1]!, data[i + 2]!];
        if (green ? g > 200 && r < 50 && b < 50 : r > 200 && g < 50 && b < 50) return { x, y };
      }
    }
    return null;
  }, colour === 'green');
  return found ? { x: box.x + found.x, y: box.y + found.y } : null;
}

/** The gizmo's x handle (see gizmoPixel). */
export function redPixel(page: Page, testId: string): Promise<{ x: number; y: number } | null> {
  return gizmoPixel(page, testId, 'red');
}

/** Opens a mesh workspace (`#/deform`, `#/ffd`) on its sample and waits for its stack and the preview. */
export async function openMeshWorkspace(page: Page, route: string): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(route);
  await expect(page.getByTestId('deformer-stack')).toBeVisible();
  await page.waitForFunction(() => (document.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement | null)?.width! > 100);
  await page.waitForTimeout(300);
  expect(errors).toEqual([]);
}

/** The preview's picture as a short digest: a failed comparison prints two digests, not two images. */
export async function picture(page: Page): Promise<string> {
  return createHash('sha1').update(await canvasImage(page)).digest('hex');
}

/** The preview once two looks 200 ms apart agree (a change's drawing done). */
export async function settledPicture(page: Page): Promise<string> {
  let last = await picture(page);
  for (let i = 0; i < 20; i++) {
    await page.waitForTimeout(200);
    const now = await picture(page);
    if (now === last) return now;
    last = now;
  }
  return last;
}

/**
 * Where the dope sheet draws row `rowTestId` (dope-group-… or dope-row-…, from its row list)
 * at `frame`, in page px: the canvas has no elements, so its layout (data-x0, data-px-per-sec,
 * data-row-px, data-ruler-px) and the list's order place it. Scrolls the row into view first.
 */
export async function dopePoint(page: Page, rowTestId: string, frame: number): Promise<{ x: number; y: number }> {
  const index = await page.evaluate((id) => [...document.querySelectorAll('[data-testid=dope-rows] > li')].findIndex((li) => li.getAttribute('data-testid') === id), rowTestId);
  expect(index, `the dope sheet has a row ${rowTestId}`).toBeGreaterThanOrEqual(0);
  const canvas = page.getByTestId('dopesheet');
  const read = async (name: string) => Number(await canvas.getAttribute(name));
  const [x0, pxPerSec, rowPx, rulerPx] = [await read('data-x0'), await read('data-px-per-sec'), await read('data-row-px'), await read('data-ruler-px')];
  const projectFps = await read('data-fps');
  // the row in view: scrolled so it sits under the ruler's first rows
  await page.evaluate(([i, row]) => {
    const sheet = document.querySelector('.dopesheet')!;
    const top = i * row;
    if (top < sheet.scrollTop || top + row > sheet.scrollTop + sheet.clientHeight - 40) sheet.scrollTop = Math.max(0, top - 2 * row);
  }, [index, rowPx] as const);
  const scrollTop = await page.evaluate(() => document.querySelector('.dopesheet')!.scrollTop);
  const box = (await canvas.boundingBox())!;
  return { x: box.x + x0 + (frame / projectFps) * pxPerSec, y: box.y + rulerPx + index * rowPx + rowPx / 2 - scrollTop };
}

/** Opens a page with one <inbetween-editor> (widget.html) and waits for its path and its 3D preview, inside its shadow root. */
export async function openWidget(page: Page, url = '/widget.html'): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(url);
  await expect(page.getByTestId('curve-xz')).toHaveAttribute('d', /M.*L/);
  await page.waitForFunction(() => (document.querySelector('inbetween-editor')!.shadowRoot!.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement).width > 100);
  expect(errors).toEqual([]);
}

export type Decoded = (src: string) => Promise<Uint8ClampedArray>;
/** Puts `decodePicture(src)` on the page: an image URL's RGBA bytes as the browser decodes them. */
export async function installDecoder(page: Page): Promise<void> {
  await page.evaluate(() => {
    (globalThis as unknown as { decodePicture: Decoded }).decodePicture = async (src) => {
      const image = new Image();
      image.src = src;
      await image.decode();
      const c = document.createElement('canvas');
      c.width = image.width; c.height = image.height;
      const g = c.getContext('2d')!;
      g.drawImage(image, 0, 0);
      return g.getImageData(0, 0, c.width, c.height).data;
    };
  });
}

/** What the shape workspace's preview draws now (its test hook), or null before the first correspondence arrives. */
export type SolidShown = { vertices: number; triangles: number; newVertices: number; sum: number; t: number; keys: number; originals: number };
export const solidShown = (page: Page): Promise<SolidShown | null> =>
  page.evaluate(() => (globalThis as unknown as { inbetweenSolidShown?: () => SolidShown | null }).inbetweenSolidShown?.() ?? null);

/** Opens #/shape and waits for its sample's correspondence (the blob and the cube, radial: 1,154 vertices); returns the page errors heard from then on. */
export async function openShapeWorkspace(page: Page): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/#/shape');
  await expect.poll(() => solidShown(page).then((s) => s?.vertices ?? 0), { timeout: 15_000 }).toBe(1154);
  return errors;
}

/** Recursive sheets of the sample's blob and cube at detail 3, started: seconds in the worker, its bar on show. */
export async function startSheets(page: Page): Promise<void> {
  await page.getByTestId('solid-detail').fill('3');
  await page.getByTestId('solid-detail').press('Enter');
  await expect(page.getByTestId('solid-count-radial')).toContainText('1,154');
  await expect(page.getByTestId('solid-working')).toHaveCount(0);
  await page.getByTestId('solid-method-sheets').click();
  await expect(page.getByTestId('solid-working')).toBeVisible();
}

/**
 * The graph editor's keys as drawn (page px), each curve's from its data attributes (its keys
 * in its own units, mapped by the curve's screen matrix): the unselected keys have no element
 * of their own. In drawing order, the last curve's on top.
 */
export async function graphKeys(page: Page): Promise<{ trackId: string; keyId: string; x: number; y: number }[]> {
  return page.evaluate(() => [...document.querySelectorAll<SVGPathElement>('[data-testid^="graph-curve-"]')].flatMap((curve) => {
    const trackId = curve.getAttribute('data-testid')!.slice('graph-curve-'.length);
    const ids = curve.getAttribute('data-key-ids')!.split(' '), units = curve.getAttribute('data-keys')!.split(' ').map(Number);
    const m = curve.getScreenCTM()!;
    return ids.map((keyId, i) => {
      const p = new DOMPoint(units[2 * i], units[2 * i + 1]).matrixTransform(m);
      return { trackId, keyId, x: p.x, y: p.y };
    });
  }));
}

/** One graph-editor key's centre (page px), by its track and key ids. */
export async function graphKeyPoint(page: Page, trackId: string, keyId: string): Promise<{ x: number; y: number }> {
  const key = (await graphKeys(page)).find((k) => k.trackId === trackId && k.keyId === keyId);
  expect(key, `the graph shows key ${keyId} of ${trackId}`).toBeDefined();
  return { x: key!.x, y: key!.y };
}
