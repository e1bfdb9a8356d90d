import { describe, expect, it } from 'vitest';
import { EXIF_READ_BYTES, exifFromBytes } from '../../../src/panels/camera/exif';
import { headerSize, shownName } from '../../../src/panels/camera/photo';
import { exifApp1 } from '../../support/exifBlock';

/** A minimal JPEG: SOI, the given segments, a start of frame of w × h, then EOI. */
function jpeg(segments: Buffer[], w = 640, h = 480): ArrayBuffer {
  const sof = Buffer.from([
    0xff,
    0xc0,
    0x00,
    0x11,
    0x08,
    h >> 8,
    h & 255,
    w >> 8,
    w & 255,
    3,
    1,
    0x22,
    0,
    2,
    0x11,
    1,
    3,
    0x11,
    1,
  ]);
  const b = Buffer.concat([Buffer.from([0xff, 0xd8]), ...segments, sof, Buffer.from([0xff, 0xd9])]);
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);
}

describe('the EXIF reader (only the two tags the panel uses, with limits)', () => {
  it('reads the orientation and the 35 mm focal length', () => {
    expect(exifFromBytes(jpeg([exifApp1({ orientation: 6, focal35: 28 })]))).toEqual({
      orientation: 6,
      focal35: 28,
      warnings: [],
    });
    expect(exifFromBytes(jpeg([]))).toEqual({ orientation: 1, focal35: null, warnings: [] });
  });

  it('an orientation that claims 0x7FFFFFFF values is ignored, and costs nothing', () => {
    const app1 = exifApp1({ orientation: 3 });
    // The count of IFD0's first entry: APP1 header (4) + "Exif\0\0" (6) + TIFF header (8) + count (2) + tag, type (4).
    app1.writeUInt32LE(0x7fffffff, 4 + 6 + 8 + 2 + 4);
    const before = process.memoryUsage().arrayBuffers;
    const r = exifFromBytes(jpeg([app1]));
    expect(r).toEqual({ orientation: 1, focal35: null, warnings: [] });
    expect(process.memoryUsage().arrayBuffers - before).toBeLessThan(1e6);
  });

  it('reports implausible values and does not use them', () => {
    const r = exifFromBytes(jpeg([exifApp1({ orientation: 200, focal35: 65535 })]));
    expect(r.orientation).toBe(1);
    expect(r.focal35).toBeNull();
    expect(r.warnings).toEqual([
      expect.stringMatching(/orientation, 200, is none of the eight/),
      expect.stringMatching(/focal length, 65535 mm in 35 mm terms, is not a real lens/),
    ]);
  });

  it('never throws on truncated or garbage input', () => {
    const whole = new Uint8Array(jpeg([exifApp1({ orientation: 6, focal35: 50 })]));
    for (let n = 0; n < whole.length; n++)
      expect(() => exifFromBytes(whole.slice(0, n).buffer)).not.toThrow();
    let seed = 3;
    for (let k = 0; k < 200; k++) {
      const junk = new Uint8Array(300).map(() => (seed = (seed * 1103515245 + 12345) >>> 0) >>> 24);
      junk.set([0xff, 0xd8]);
      expect(() => exifFromBytes(junk.buffer)).not.toThrow();
    }
    expect(EXIF_READ_BYTES).toBe(131072);
  });
});

describe('a photo’s header', () => {
  it('gives a JPEG’s and a PNG’s size before decoding it', () => {
    expect(headerSize(jpeg([exifApp1({ orientation: 1 })], 30000, 20000))).toEqual({
      width: 30000,
      height: 20000,
    });
    const png = Buffer.alloc(33);
    png.writeUInt32BE(0x89504e47, 0);
    png.writeUInt32BE(0x0d0a1a0a, 4);
    png.writeUInt32BE(13, 8);
    png.writeUInt32BE(0x49484452, 12);
    png.writeUInt32BE(30000, 16);
    png.writeUInt32BE(30000, 20);
    expect(headerSize(png.buffer.slice(png.byteOffset, png.byteOffset + 33))).toEqual({
      width: 30000,
      height: 30000,
    });
    expect(headerSize(new ArrayBuffer(10))).toBeNull();
  });

  it('cuts a long file name as the other messages are', () => {
    const long = `${'a'.repeat(20000)}.jpg`;
    const shown = shownName(long);
    expect(shown.length).toBeLessThanOrEqual(60);
    expect(shown.endsWith('aaaaaaaa.jpg')).toBe(true);
    expect(shownName('')).toBe('That file');
  });
});
