import type { Workspace } from '../ui/shell/workspace';
import { WORKSPACES } from '../ui/workspaces';

/** Each route a workspace of ui/workspaces.ts, by its id (`#/path`); `#/` is the gallery. */
const ROUTED: Readonly<Record<string, Workspace>> = WORKSPACES;

/** A route: the gallery, or a workspace with an optional panel to open and demo to load. */
export type Route =
  | { kind: 'gallery' }
  | { kind: 'workspace'; workspace: Workspace; tab: string | null; demo: string | null; show: readonly string[] }
  | { kind: 'unknown'; hash: string };

/** Reads `#/path?tab=camera&demo=helix` and the like; `show=name` turns a view setting on (`path.methods`). */
export function parseRoute(hash: string): Route {
  const [pathPart, query = ''] = hash.replace(/^#/, '').split('?');
  const name = (pathPart ?? '').replace(/^\/+|\/+$/g, '');
  if (name === '') return { kind: 'gallery' };
  const workspace = ROUTED[name];
  if (!workspace) return { kind: 'unknown', hash };
  const params = new URLSearchParams(query);
  return { kind: 'workspace', workspace, tab: params.get('tab'), demo: params.get('demo'), show: params.getAll('show') };
}

/** One card of the gallery: a technique of the chapter, what it is, and where its demo opens. */
export interface GalleryCard {
  readonly id: string;
  readonly title: string;
  readonly sentence: string;
  /** The route it opens. */
  readonly href: string;
  /** Which picture to draw (drawn in code from the engine: see Gallery.tsx). */
  readonly picture: 'curves' | 'arc-length' | 'speed' | 'rotation' | 'camera' | 'deform' | 'ffd' | 'shapes' | 'surface' | 'morph' | 'solid';
}

export const GALLERY: readonly GalleryCard[] = [
  { id: 'curves', title: 'Curves through keys', picture: 'curves', href: '#/path',
    sentence: 'Nine formulations from Lagrange to Kochanek-Bartels: drag keys in a top and a front view and switch the curve through them.' },
  { id: 'arc-length', title: 'Arc length', picture: 'arc-length', href: '#/path?tab=speed&show=path.methods',
    sentence: 'Ticks at equal distance against equal steps in u, and the chapter\'s six ways of measuring length side by side.' },
  { id: 'speed', title: 'Ease in, ease out', picture: 'speed', href: '#/path?tab=speed',
    sentence: 'Eases, distance-time keys and a velocity curve you draw: how fast the plane travels its path.' },
  { id: 'rotation', title: 'Orientation keys', picture: 'rotation', href: '#/path?tab=rotation',
    sentence: 'Quaternion keys turned by slerp, Bezier on the sphere, squad or a C2 spline, with the nose drawn on a sphere.' },
  { id: 'camera', title: 'A camera on a path', picture: 'camera', href: '#/path?tab=camera&demo=helix',
    sentence: 'Frenet frames flip; rotation-minimizing frames, head up and a center of interest do not. Fly the helix and see.' },
  { id: 'deform', title: 'Deformers', picture: 'deform', href: '#/deform',
    sentence: 'Taper, twist and bend a whole mesh along an axis (Barr), pull one vertex and let it fade over its neighbours, stack them and key them over time.' },
  { id: 'ffd', title: 'Free-form deformation', picture: 'ffd', href: '#/ffd',
    sentence: 'Drop a lattice round a mesh and drag its control points: the mesh follows smoothly (Sederberg and Parry). Box-select, mirror, key the lattice.' },
  { id: 'path-tools', title: 'Paths on a surface', picture: 'surface', href: '#/path-tools',
    sentence: 'Click two vertices for the path across a terrain or a sphere, or drop a ball and watch it roll downhill; then fly the plane along it, riding the surface.' },
  { id: 'timeline', title: 'Shape keys and tracks', picture: 'shapes', href: '#/timeline',
    sentence: 'Outlines drawn at key times, any number of points each, in-between by arc length (an egg splats); every keyed number in a dope sheet and a graph editor.' },
  { id: 'morph', title: 'Image morphing', picture: 'morph', href: '#/morph',
    sentence: 'A fox becomes an owl: pairs of feature lines (Beier and Neely) or a grid over both pictures (Smythe\'s two passes), t keyed over time, on the GPU while you drag; export PNG frames or a WebM.' },
  { id: 'shape', title: '3D shape interpolation', picture: 'solid', href: '#/shape',
    sentence: 'A blob becomes a cube, a vase a bent tube, a sphere a mug: rays, slices, the merge on a sphere or recursive sheets give both one topology; blend shapes on a face, weights keyed.' },
];
