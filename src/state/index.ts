export * from './keys';
export * from './presets';
export * from './store';
export * from './groups';
export * from './url';
export * from './derived';
export { rotationOf, reconcile } from './rotation';
export * from './continuity';
export * from './world';
