import { describe, expect, it } from 'vitest';
import { keyIdsByRow, keysStillThere } from '../../src/ui/techniques/tracks/rows';

interface Ref { readonly trackId: string; readonly keyId: string }
const ref = (trackId: string, keyId: string): Ref => ({ trackId, keyId });

describe('ui/techniques/tracks/rows', () => {
  const rows: Record<string, ReadonlyArray<{ id: string; value: number }>> = {
    a: [{ id: 'k1', value: 1 }, { id: 'k2', value: 2 }],
    b: [{ id: 'k1', value: 10 }],
  };
  const of = (picked: readonly Ref[]) => keysStillThere(picked, (r) => r.trackId, (r) => r.keyId, (id) => rows[id]);

  describe('keysStillThere', () => {
    it('hands back the refs themselves, and their keys in order, when every key is there', () => {
      const picked = [ref('b', 'k1'), ref('a', 'k2'), ref('a', 'k1')];
      const { refs, keys } = of(picked);
      expect(refs).toBe(picked);
      expect(keys.map((k) => k.value)).toEqual([10, 2, 1]);
    });

    it('drops the refs whose key or whose row is gone (an undo took it), keeping the others in order', () => {
      const { refs, keys } = of([ref('a', 'k3'), ref('a', 'k1'), ref('gone', 'k1'), ref('b', 'k1')]);
      expect(refs).toEqual([ref('a', 'k1'), ref('b', 'k1')]);
      expect(keys.map((k) => k.value)).toEqual([1, 10]);
    });

    it('reads each row\'s keys once, however many of its keys are picked', () => {
      let reads = 0;
      const many = Array.from({ length: 500 }, (_, i) => ref('a', `k${1 + (i % 2)}`));
      keysStillThere(many, (r) => r.trackId, (r) => r.keyId, (id) => { reads++; return rows[id]; });
      expect(reads).toBe(1);
    });
  });

  describe('keyIdsByRow', () => {
    it('groups the picked key ids by row', () => {
      const byRow = keyIdsByRow([ref('a', 'k1'), ref('b', 'k1'), ref('a', 'k2')], (r) => r.trackId, (r) => r.keyId);
      expect([...byRow.get('a')!]).toEqual(['k1', 'k2']);
      expect([...byRow.get('b')!]).toEqual(['k1']);
    });
  });
});
