import type { TechniqueFamily } from './kit/family';
import { cameraFamily } from './techniques/camera/index';
import { deformFamily } from './techniques/deform/index';
import { pathFamily } from './techniques/path/index';
import { rotationFamily } from './techniques/rotation/index';
import { shapesFamily } from './techniques/shapes/index';
import { smoothFamily } from './techniques/smooth/index';
import { speedFamily } from './techniques/speed/index';
import { tracksFamily } from './techniques/tracks/index';
import { surfaceFamily } from './techniques/surface/index';
import { morphFamily } from './techniques/morph/index';
import { solidFamily } from './techniques/solid/index';

/**
 * Every family of techniques the editor has, in the order the shell shows them (panels,
 * tabs, preview tools). The shell knows this list, never a family; a new family is its
 * folder under techniques/ and a line here.
 */
export const FAMILIES: readonly TechniqueFamily[] = [pathFamily, smoothFamily, speedFamily, rotationFamily, cameraFamily, deformFamily, tracksFamily, surfaceFamily, shapesFamily, morphFamily, solidFamily];

/** The families of `ids`, in registry order; an unknown id is refused in words. */
export function familiesOf(ids: readonly string[]): TechniqueFamily[] {
  for (const id of ids) {
    if (!FAMILIES.some((f) => f.id === id)) throw new Error(`No technique family "${id}" (there are ${FAMILIES.map((f) => f.id).join(', ')})`);
  }
  return FAMILIES.filter((f) => ids.includes(f.id));
}
