/**
 * A photograph opened from disk or dropped on the panel. It stays in the browser: it is decoded
 * here, turned upright by its EXIF orientation, and shown through an object URL that is
 * revoked when the photo is closed. Nothing of it goes into the state, the URL or the network.
 */
export interface Photo {
  readonly url: string;
  /** Pixels as shown, upright. */
  readonly width: number;
  readonly height: number;
  readonly name: string;
  /** Its EXIF orientation (1–8; 1 is upright as stored), which the browser has applied. */
  readonly orientation: number;
}

/** The largest side kept: enough for placing lines, small enough for a phone's memory. */
const MAX_SIDE = 2400;

/**
 * Decodes an image file. Throws an Error with a message for the learner when the file is not an
 * image that the browser can open.
 */
export async function openPhoto(file: File): Promise<Photo> {
  if (file.type && !file.type.startsWith('image/'))
    throw new Error(`${file.name} is not an image (${file.type})`);
  let upright: ImageBitmap;
  try {
    upright = await createImageBitmap(file, { imageOrientation: 'from-image' });
  } catch {
    throw new Error(`${file.name || 'That file'} is not an image this browser can open`);
  }
  const orientation = exifOrientation(await file.slice(0, 1 << 16).arrayBuffer());
  const scale = Math.min(1, MAX_SIDE / Math.max(upright.width, upright.height));
  const w = Math.max(1, Math.round(upright.width * scale));
  const h = Math.max(1, Math.round(upright.height * scale));
  const canvas = document.createElement('canvas');
  canvas.width = w;
  canvas.height = h;
  canvas.getContext('2d')?.drawImage(upright, 0, 0, w, h);
  upright.close();
  const blob = await new Promise<Blob | null>((resolve) =>
    canvas.toBlob(resolve, 'image/jpeg', 0.92),
  );
  if (!blob) throw new Error(`${file.name} could not be drawn`);
  return { url: URL.createObjectURL(blob), width: w, height: h, name: file.name, orientation };
}

/**
 * The EXIF orientation tag (0x0112) of a JPEG, from the start of its bytes: 1 (upright as
 * stored) when there is none or the bytes are not a JPEG with an EXIF block.
 */
export function exifOrientation(bytes: ArrayBuffer): number {
  const v = new DataView(bytes);
  if (v.byteLength < 4 || v.getUint16(0) !== 0xffd8) return 1;
  let at = 2;
  while (at + 4 <= v.byteLength) {
    const marker = v.getUint16(at);
    const size = v.getUint16(at + 2);
    if ((marker & 0xff00) !== 0xff00 || marker === 0xffda) return 1; // start of scan: no EXIF
    // APP1 holding "Exif\0\0", then a TIFF header.
    if (marker === 0xffe1 && at + 10 <= v.byteLength && v.getUint32(at + 4) === 0x45786966) {
      const tiff = at + 10;
      if (tiff + 8 > v.byteLength) return 1;
      const little = v.getUint16(tiff) === 0x4949;
      const ifd = tiff + v.getUint32(tiff + 4, little);
      if (ifd + 2 > v.byteLength) return 1;
      const count = v.getUint16(ifd, little);
      for (let i = 0; i < count; i++) {
        const entry = ifd + 2 + 12 * i;
        if (entry + 12 > v.byteLength) return 1;
        if (v.getUint16(entry, little) === 0x0112) {
          const o = v.getUint16(entry + 8, little);
          return o >= 1 && o <= 8 ? o : 1;
        }
      }
      return 1;
    }
    at += 2 + size;
  }
  return 1;
}

export function closePhoto(photo: Photo | null): void {
  if (photo) URL.revokeObjectURL(photo.url);
}
