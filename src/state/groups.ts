/**
 * Elements with the same `group` on one page share one store (embed-api.md). Without a group,
 * an element has a store of its own. A group's store lives while any element holds it.
 */
import { LabStore } from './store';

const groups = new Map<string, { store: LabStore; holders: number }>();

/** The store of `group` (created on first use), or a new private store without a group. */
export function acquireStore(group: string | null): LabStore {
  if (!group) return new LabStore();
  let entry = groups.get(group);
  if (!entry) {
    entry = { store: new LabStore(), holders: 0 };
    groups.set(group, entry);
  }
  entry.holders++;
  return entry.store;
}

/** Gives back a store taken with `acquireStore`; the group's store is dropped with its last holder. */
export function releaseStore(group: string | null): void {
  if (!group) return;
  const entry = groups.get(group);
  if (!entry) return;
  entry.holders--;
  if (entry.holders <= 0) groups.delete(group);
}

/** The number of live groups (for leak tests). */
export function groupCount(): number {
  return groups.size;
}
