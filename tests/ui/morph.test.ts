import { describe, expect, it } from 'vitest';
import { pictureKind } from '../../src/ui/techniques/morph/MorphPanel';

describe('ui/techniques/morph/MorphPanel', () => {
  describe('pictureKind', () => {
    it('knows a PNG and a JPEG by their first bytes and nothing else (a GIF, text, an empty file)', () => {
      expect(pictureKind(Uint8Array.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]))).toBe('image/png');
      expect(pictureKind(Uint8Array.from([0xff, 0xd8, 0xff, 0xe0]))).toBe('image/jpeg');
      expect(pictureKind(Uint8Array.from([0x47, 0x49, 0x46, 0x38, 0x39, 0x61]))).toBeNull();
      expect(pictureKind(new TextEncoder().encode('not a picture'))).toBeNull();
      expect(pictureKind(new Uint8Array(0))).toBeNull();
    });
  });
});
