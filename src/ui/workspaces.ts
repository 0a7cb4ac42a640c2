import { deformSampleProject, eggSplatProject, emptyMorphProject, ffdSampleProject, meshProject, morphSampleProject, pathToolsSampleProject, sampleProject, emptySolidProject, solidSampleProject } from '../document/index';
import type { Workspace } from './shell/workspace';

/**
 * The editor's workspaces: each a set of technique families with its sample project. The
 * app's routes open them (`#/path`); the widget embeds one. Each family issue adds its own.
 */
export const WORKSPACES = {
  path: {
    id: 'path',
    label: 'Paths, speed, rotation and camera',
    families: ['path', 'smooth', 'speed', 'rotation', 'camera', 'tracks'],
    sampleProject,
    defaultTab: 'speed',
  },
  deform: {
    id: 'deform',
    label: 'Deformers: warp, taper, twist, bend, 2D grid, polyline',
    families: ['deform', 'tracks'],
    sampleProject: deformSampleProject,
    emptyProject: () => meshProject('Untitled'),
    defaultTab: 'profiles',
  },
  ffd: {
    id: 'ffd',
    label: 'Free-form deformation: lattices',
    // the path and its speed for a mesh travelling through lattices, the Path panel as a tab
    families: ['path', 'smooth', 'speed', 'deform', 'tracks'],
    panelSlots: { path: 'tab' },
    sampleProject: ffdSampleProject,
    emptyProject: () => meshProject('Untitled'),
    defaultTab: 'profiles',
  },
  'path-tools': {
    id: 'path-tools',
    label: 'Path tools: drawn paths, surface paths and downhill',
    // the path the tools make lands in the Path panel, its speed and orientation keys in theirs
    families: ['path', 'smooth', 'speed', 'rotation', 'surface'],
    sampleProject: pathToolsSampleProject,
    defaultTab: 'surface',
  },
  timeline: {
    id: 'timeline',
    label: 'Keyframes: shape keys, the dope sheet and the graph editor',
    families: ['shapes', 'tracks'],
    sampleProject: eggSplatProject,
    emptyProject: () => ({ ...eggSplatProject(), name: 'Untitled', shapes: {} }),
    defaultTab: 'dopesheet',
  },
  morph: {
    id: 'morph',
    label: 'Image morphing: mesh warp and feature lines',
    // the morph's t keyed over time: the dope sheet and the graph editor show its track
    families: ['morph', 'tracks'],
    sampleProject: morphSampleProject,
    emptyProject: emptyMorphProject,
    defaultTab: 'dopesheet',
  },
  shape: {
    id: 'shape',
    label: '3D shape interpolation: blend shapes, rays, slices, sphere merge, sheets',
    // t and the blend-shape weights keyed over time: the dope sheet and the graph editor show their tracks
    families: ['solid', 'tracks'],
    sampleProject: solidSampleProject,
    emptyProject: emptySolidProject,
    defaultTab: 'dopesheet',
  },
} as const satisfies Record<string, Workspace>;
