/**
 * A JPEG's EXIF block (APP1) made by hand for the tests: IFD0 with the Orientation tag and,
 * when asked, a pointer to an EXIF IFD holding FocalLengthIn35mmFilm (0xA405), little-endian.
 */
export function exifApp1(o: { orientation?: number; focal35?: number }): Buffer {
  const entries0: [number, number, number][] = []; // tag, type (3 SHORT, 4 LONG), value
  if (o.orientation !== undefined) entries0.push([0x0112, 3, o.orientation]);
  const exifAt = 8 + 2 + 12 * (entries0.length + (o.focal35 !== undefined ? 1 : 0)) + 4;
  if (o.focal35 !== undefined) entries0.push([0x8769, 4, exifAt]);
  const ifd = (entries: [number, number, number][]): Buffer => {
    const b = Buffer.alloc(2 + 12 * entries.length + 4);
    b.writeUInt16LE(entries.length, 0);
    entries.forEach(([tag, type, value], i) => {
      const at = 2 + 12 * i;
      b.writeUInt16LE(tag, at);
      b.writeUInt16LE(type, at + 2);
      b.writeUInt32LE(1, at + 4);
      if (type === 3) b.writeUInt16LE(value, at + 8);
      else b.writeUInt32LE(value, at + 8);
    });
    return b;
  };
  const header = Buffer.from([0x49, 0x49, 0x2a, 0x00, 0x08, 0x00, 0x00, 0x00]);
  const parts = [header, ifd(entries0)];
  if (o.focal35 !== undefined) parts.push(ifd([[0xa405, 3, o.focal35]]));
  const body = Buffer.concat([Buffer.from('Exif\0\0', 'binary'), ...parts]);
  return Buffer.concat([
    Buffer.from([0xff, 0xe1, (body.length + 2) >> 8, (body.length + 2) & 255]),
    body,
  ]);
}

/** A JPEG with the EXIF block put right after its start-of-image marker. */
export function withExif(jpeg: Buffer, o: { orientation?: number; focal35?: number }): Buffer {
  return Buffer.concat([jpeg.subarray(0, 2), exifApp1(o), jpeg.subarray(2)]);
}
