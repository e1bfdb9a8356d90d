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
  /** Its EXIF FocalLengthIn35mmFilm, mm, or null: the focal length its camera claims. */
  readonly focal35: number | null;
  /** What its EXIF block said that is not plausible, and was not used. */
  readonly warnings: readonly string[];
}

import { EXIF_READ_BYTES, exifFromBytes } from './exif';
export type { PhotoExif } from './exif';
export { readExif } from './exif';

/** A file that cannot be opened as a photograph: its message is for the learner. */
export class PhotoError extends Error {
  override name = 'PhotoError';
}

/** The largest side kept: enough for placing lines, small enough for a phone's memory. */
const MAX_SIDE = 2400;

/** The most pixels a photo may have (150 MP: a 12,000 × 12,000 scan; today's phones take 50–200). */
export const MAX_PIXELS = 150e6;

/** A file's name as a message shows it: at most 60 characters. */
export function shownName(name: string): string {
  const n = name || 'That file';
  return n.length > 60 ? `${n.slice(0, 40)}…${n.slice(-12)}` : n;
}

/** Width and height from a PNG's or a JPEG's header, or null (another format, or none found). */
export function headerSize(bytes: ArrayBuffer): { width: number; height: number } | null {
  const v = new DataView(bytes);
  if (v.byteLength >= 24 && v.getUint32(0) === 0x89504e47 && v.getUint32(12) === 0x49484452)
    return { width: v.getUint32(16), height: v.getUint32(20) };
  if (v.byteLength < 4 || v.getUint16(0) !== 0xffd8) return null;
  let at = 2;
  while (at + 9 <= v.byteLength) {
    if (v.getUint8(at) !== 0xff) return null;
    const marker = v.getUint8(at + 1);
    const length = v.getUint16(at + 2);
    // A start of frame (baseline, progressive, …; not DHT, JPG or DAC).
    if (marker >= 0xc0 && marker <= 0xcf && ![0xc4, 0xc8, 0xcc].includes(marker))
      return { width: v.getUint16(at + 7), height: v.getUint16(at + 5) };
    if (length < 2) return null;
    at += 2 + length;
  }
  return null;
}

function kindWords(file: File): 'svg' | 'heic' | null {
  const name = file.name.toLowerCase();
  if (file.type === 'image/svg+xml' || name.endsWith('.svg')) return 'svg';
  if (/^image\/hei[cf]/.test(file.type) || /\.hei[cf]$/.test(name)) return 'heic';
  return null;
}

/**
 * Decodes an image file. Throws a PhotoError with a message for the learner when the file is not
 * an image that the browser can open: not an image, a drawing (SVG), a HEIC the browser cannot
 * decode, or more than MAX_PIXELS.
 */
export async function openPhoto(file: File): Promise<Photo> {
  const name = shownName(file.name);
  const kind = kindWords(file);
  if (kind === 'svg') throw new PhotoError(`${name} is a drawing (SVG), not a photograph`);
  if (file.type && !file.type.startsWith('image/'))
    throw new PhotoError(`${name} is not an image (${file.type.slice(0, 40)})`);
  const head = await file.slice(0, EXIF_READ_BYTES).arrayBuffer();
  const size = headerSize(head);
  const tooLarge = (w: number, h: number): PhotoError =>
    new PhotoError(
      `${name} is too large (${w} × ${h} pixels, ${((w * h) / 1e6).toFixed(0)} MP; the limit is ${MAX_PIXELS / 1e6} MP): scale it down first`,
    );
  if (size && size.width * size.height > MAX_PIXELS) throw tooLarge(size.width, size.height);
  let upright: ImageBitmap;
  try {
    upright = await createImageBitmap(file, { imageOrientation: 'from-image' });
  } catch {
    throw new PhotoError(
      kind === 'heic'
        ? `${name} is a HEIC photo, which is not supported by this browser: export it as JPEG`
        : `${name} is not an image this browser can open`,
    );
  }
  if (upright.width * upright.height > MAX_PIXELS) {
    upright.close();
    throw tooLarge(upright.width, upright.height);
  }
  const { orientation, focal35, warnings } = exifFromBytes(head);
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
  if (!blob) throw new PhotoError(`${name} could not be drawn`);
  return {
    url: URL.createObjectURL(blob),
    width: w,
    height: h,
    name: file.name.slice(0, 200),
    orientation,
    focal35,
    warnings,
  };
}

export function closePhoto(photo: Photo | null): void {
  if (photo) URL.revokeObjectURL(photo.url);
}
