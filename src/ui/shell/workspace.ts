import type { Project } from '../../document/index';

/**
 * A workspace: a set of technique families the editor shows together, with the project it
 * opens when nothing was saved. Routes (src/app/routes.ts) name one each.
 */
export interface Workspace {
  readonly id: string;
  readonly label: string;
  /** Family ids from the registry, in the order they are laid out. */
  readonly families: readonly string[];
  sampleProject(): Project;
  /** What New opens (a blank project of this workspace's kind); the path workspace's empty flight if not given. */
  emptyProject?(): Project;
  /** Panels shown in another slot than their family's (panel id to slot). */
  readonly panelSlots?: Readonly<Record<string, 'main' | 'tab'>>;
  /** The tab the bottom area opens on, when nothing was remembered. */
  readonly defaultTab?: string;
}
