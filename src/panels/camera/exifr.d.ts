/** exifr's smallest build (JPEG and TIFF; IFD0, EXIF and GPS), typed as the package's main entry. */
declare module 'exifr/dist/mini.esm.mjs' {
  export * from 'exifr';
}
