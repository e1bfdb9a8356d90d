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
}

/** A file that cannot be opened as a photograph: its message is for the learner. */
export class PhotoError extends Error {
  override name = 'PhotoError';
}

/** The largest side kept: enough for placing lines, small enough for a phone's memory. */
const MAX_SIDE = 2400;

/**
 * Decodes an image file. Throws a PhotoError with a message for the learner when the file is not
 * an image that the browser can open.
 */
export async function openPhoto(file: File): Promise<Photo> {
  if (file.type && !file.type.startsWith('image/'))
    throw new PhotoError(`${file.name} is not an image (${file.type})`);
  let upright: ImageBitmap;
  try {
    upright = await createImageBitmap(file, { imageOrientation: 'from-image' });
  } catch {
    throw new PhotoError(`${file.name || 'That file'} is not an image this browser can open`);
  }
  const { orientation, focal35 } = await readExif(file);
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
  if (!blob) throw new PhotoError(`${file.name} could not be drawn`);
  return {
    url: URL.createObjectURL(blob),
    width: w,
    height: h,
    name: file.name,
    orientation,
    focal35,
  };
}

/** What a photo's EXIF block says that the panel uses. */
export interface PhotoExif {
  /** The orientation tag (0x0112), 1–8; 1 when absent. */
  readonly orientation: number;
  /** FocalLengthIn35mmFilm (0xA405) in mm, or null when absent. */
  readonly focal35: number | null;
}

/**
 * The EXIF orientation and 35 mm equivalent focal length of a JPEG or TIFF, read by exifr (its
 * smallest build, loaded only when a photo is opened). A file without EXIF, or of a format
 * exifr's build does not read (PNG, WebP), says nothing: orientation 1, no focal length.
 */
export async function readExif(file: Blob): Promise<PhotoExif> {
  const exifr = await import('exifr/dist/mini.esm.mjs');
  let tags: Record<string, unknown> | undefined;
  try {
    tags = (await exifr.parse(file, {
      ifd0: { pick: [0x0112] },
      exif: { pick: [0xa405] },
      translateKeys: false,
      translateValues: false,
      reviveValues: false,
    })) as Record<string, unknown> | undefined;
  } catch (e) {
    // exifr refuses what is not a JPEG or TIFF ("Unknown file format"): such a file has no EXIF.
    if (e instanceof Error) return { orientation: 1, focal35: null };
    throw e;
  }
  const o = Number(tags?.[0x0112]);
  const f = Number(tags?.[0xa405]);
  return {
    orientation: Number.isInteger(o) && o >= 1 && o <= 8 ? o : 1,
    focal35: f > 0 && Number.isFinite(f) ? f : null,
  };
}

export function closePhoto(photo: Photo | null): void {
  if (photo) URL.revokeObjectURL(photo.url);
}
