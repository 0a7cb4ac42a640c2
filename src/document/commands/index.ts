export { indexOfId, updateItem, updateRecord } from './records';
export * from './path';
export * from './timing';
export * from './rotation';
export * from './camera';
export * from './project';
export * from './deform';
export * from './track';
