/**
 * The two EXIF tags the camera panel uses — Orientation (0x0112) and FocalLengthIn35mmFilm
 * (0xA405) — read from a JPEG's APP1 block or a TIFF header, and nothing else. It reads at most
 * the file's first `EXIF_READ_BYTES`, follows at most the one pointer to the EXIF IFD, takes a
 * tag only as one SHORT (or LONG) value stored in its entry, and never allocates from a count or
 * an offset the file gives: a hostile file (a tag that claims 2³¹ values) costs what a harmless one
 * does. A value out of what a camera writes is reported, and not used.
 */

/** How much of a file is read for its EXIF block. */
export const EXIF_READ_BYTES = 128 * 1024;

/** How many entries of one IFD are looked at, at most. */
const MAX_ENTRIES = 512;

export interface PhotoExif {
  /** The orientation tag, 1–8; 1 when absent or implausible. */
  readonly orientation: number;
  /** FocalLengthIn35mmFilm in mm, or null when absent or implausible. */
  readonly focal35: number | null;
  /** What the file said that is not plausible, in words (it was not used). */
  readonly warnings: readonly string[];
}

/** The longest 35 mm equivalent focal length taken as real (a long telephoto). */
export const MAX_FOCAL_35 = 2000;

/** Where the TIFF header starts in `view` (a JPEG's Exif APP1 body, or the file itself), or -1. */
function tiffStart(view: DataView): number {
  if (view.byteLength < 8) return -1;
  const b0 = view.getUint8(0);
  const b1 = view.getUint8(1);
  if ((b0 === 0x49 && b1 === 0x49) || (b0 === 0x4d && b1 === 0x4d)) return 0; // a TIFF
  if (b0 !== 0xff || b1 !== 0xd8) return -1; // not a JPEG
  let at = 2;
  while (at + 4 <= view.byteLength) {
    if (view.getUint8(at) !== 0xff) return -1;
    const marker = view.getUint8(at + 1);
    if (marker === 0xda || marker === 0xd9) return -1; // image data: no EXIF before it
    const length = view.getUint16(at + 2);
    if (length < 2) return -1;
    if (
      marker === 0xe1 &&
      at + 10 <= view.byteLength &&
      view.getUint32(at + 4) === 0x45786966 && // "Exif"
      view.getUint16(at + 8) === 0
    )
      return at + 10;
    at += 2 + length;
  }
  return -1;
}

/** One tag's single SHORT or LONG value from the IFD at `ifd`, or null. */
function tagValue(
  view: DataView,
  tiff: number,
  ifd: number,
  tag: number,
  little: boolean,
): number | null {
  const base = tiff + ifd;
  if (ifd < 8 || base + 2 > view.byteLength) return null;
  const count = Math.min(view.getUint16(base, little), MAX_ENTRIES);
  for (let i = 0; i < count; i++) {
    const at = base + 2 + 12 * i;
    if (at + 12 > view.byteLength) return null;
    if (view.getUint16(at, little) !== tag) continue;
    const type = view.getUint16(at + 2, little);
    const n = view.getUint32(at + 4, little);
    if (n !== 1) return null; // these tags hold one value; any other count is not a camera's
    if (type === 3) return view.getUint16(at + 8, little);
    if (type === 4) return view.getUint32(at + 8, little);
    return null;
  }
  return null;
}

/** The two tags of an image file's first bytes (see the module's comment). Never throws. */
export function exifFromBytes(bytes: ArrayBuffer): PhotoExif {
  const view = new DataView(bytes);
  const tiff = tiffStart(view);
  const none: PhotoExif = { orientation: 1, focal35: null, warnings: [] };
  if (tiff < 0 || tiff + 8 > view.byteLength) return none;
  const order = view.getUint16(tiff);
  if (order !== 0x4949 && order !== 0x4d4d) return none;
  const little = order === 0x4949;
  if (view.getUint16(tiff + 2, little) !== 42) return none;
  const ifd0 = view.getUint32(tiff + 4, little);
  const warnings: string[] = [];
  let orientation = 1;
  const o = tagValue(view, tiff, ifd0, 0x0112, little);
  if (o !== null) {
    if (o >= 1 && o <= 8) orientation = o;
    else
      warnings.push(`its EXIF orientation, ${o}, is none of the eight a camera writes: not used`);
  }
  let focal35: number | null = null;
  const exifIfd = tagValue(view, tiff, ifd0, 0x8769, little);
  const f = exifIfd === null ? null : tagValue(view, tiff, exifIfd, 0xa405, little);
  if (f !== null && f > 0) {
    if (f <= MAX_FOCAL_35) focal35 = f;
    else
      warnings.push(
        `its EXIF focal length, ${f} mm in 35 mm terms, is not a real lens’s: not used`,
      );
  }
  return { orientation, focal35, warnings };
}

/** The EXIF tags of a file, from its first `EXIF_READ_BYTES` at most. */
export async function readExif(file: Blob): Promise<PhotoExif> {
  return exifFromBytes(await file.slice(0, EXIF_READ_BYTES).arrayBuffer());
}
