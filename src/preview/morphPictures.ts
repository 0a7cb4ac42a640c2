import type { Image2D } from '../engine/index';
import type { MorphImageSource } from '../document/index';
import type { Picture8 } from './morphGl';

/**
 * The morph's pictures as pixels: a sample (public/samples/morph/{name}.png) or a picture kept
 * in the project (its data URL), decoded by the browser and drawn at the morph's working size
 * (stretched, as the morph is defined on that frame). Each (source, size) is decoded once.
 */
const cache = new Map<string, Promise<Picture8>>();

/** Where the browser reads a source from. */
export function pictureUrl(source: MorphImageSource): string {
  return source.kind === 'sample' ? `${import.meta.env.BASE_URL}samples/morph/${source.sample}.png` : source.dataUrl;
}

/** Decodes an image URL and draws it at width x height: RGBA bytes, rows from the top. */
export async function decodePicture(url: string, width: number, height: number): Promise<Picture8> {
  const image = new Image();
  image.src = url;
  await image.decode();
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const context = canvas.getContext('2d', { willReadFrequently: true })!;
  context.imageSmoothingQuality = 'high';
  context.drawImage(image, 0, 0, width, height);
  return { width, height, data: context.getImageData(0, 0, width, height).data };
}

/** The picture of `source` at the working size (cached; a failed decode is dropped, so a retry can work). */
export function loadPicture(source: MorphImageSource, width: number, height: number): Promise<Picture8> {
  const url = pictureUrl(source), key = `${width}x${height} ${url.length > 200 ? `${url.length}:${url.slice(-120)}` : url}`;
  let loading = cache.get(key);
  if (!loading) {
    loading = decodePicture(url, width, height);
    cache.set(key, loading);
    loading.catch(() => cache.delete(key));
  }
  return loading;
}

/** 8-bit RGBA to the engine's image (v / 255, Float32). */
export function toImage2D(picture: Picture8): Image2D {
  const data = new Float32Array(picture.data.length);
  for (let k = 0; k < data.length; k++) data[k] = picture.data[k]! / 255;
  return { width: picture.width, height: picture.height, data };
}

/** The engine's image to 8-bit RGBA (rounded to the nearest level, as a GL colour buffer stores it). */
export function toPicture8(image: Image2D, out = new Uint8ClampedArray(image.data.length)): Picture8 {
  for (let k = 0; k < out.length; k++) out[k] = Math.round(image.data[k]! * 255);
  return { width: image.width, height: image.height, data: out };
}
