import type { TechniqueFamily } from '../../kit/family';
import { SmoothPanel } from './SmoothPanel';

/** Paths drawn by hand (the chapter's digitized paths): smoothing them and fitting keys to them. The Draw tool is the Path panel's. */
export const smoothFamily: TechniqueFamily = {
  id: 'smooth',
  label: 'Smooth a drawn path',
  panels: [{ id: 'smooth', slot: 'tab', title: () => 'Smooth', component: SmoothPanel }],
  previewLayers: [],
  selectionParts: [],
};
