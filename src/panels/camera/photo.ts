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
  /** True when its EXIF orientation turned it by a quarter turn. */
  readonly reoriented: boolean;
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
  let reoriented = false;
  try {
    const raw = await createImageBitmap(file, { imageOrientation: 'none' });
    reoriented = raw.width !== upright.width || raw.height !== upright.height;
    raw.close();
  } catch {
    // Only the note is lost.
  }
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
  return { url: URL.createObjectURL(blob), width: w, height: h, name: file.name, reoriented };
}

export function closePhoto(photo: Photo | null): void {
  if (photo) URL.revokeObjectURL(photo.url);
}
