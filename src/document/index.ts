export * from './schema';
export * from './io';
export * from './migrations';
export * from './history';
export * from './commands';
export * from './derive';
export * from './sample';
export * from './autosave';
