export * from './common';
export * from './path';
export * from './timing';
export * from './rotation';
export * from './camera';
export * from './object';
export * from './project';
