export type { Built } from './built';
export { attempt } from './built';
export { memoize, lazy } from './memo';
export * from './path';
export * from './timing';
export * from './rotation';
export * from './object';
export * from './camera';
export * from './project';
