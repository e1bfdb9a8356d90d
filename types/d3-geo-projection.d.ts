// d3-geo-projection ships no types; declare the little the tests use as a peer oracle.
declare module 'd3-geo-projection' {
  export type RawProjection = ((lambda: number, phi: number) => [number, number]) & {
    invert?: (x: number, y: number) => [number, number];
  };
  export function geoAiryRaw(beta: number): RawProjection;
}

// d3-geo's raw azimuthal and cylindrical maps, the peer oracle of the picture sphere's family
// (azimuthalMaps.ts, pictureMaps.ts).
declare module 'd3-geo' {
  export type GeoRawProjection = (lambda: number, phi: number) => [number, number];
  export const geoGnomonicRaw: GeoRawProjection;
  export const geoStereographicRaw: GeoRawProjection;
  export const geoAzimuthalEquidistantRaw: GeoRawProjection;
  export const geoAzimuthalEqualAreaRaw: GeoRawProjection;
  export const geoOrthographicRaw: GeoRawProjection;
  export const geoEquirectangularRaw: GeoRawProjection;
  export const geoMercatorRaw: GeoRawProjection;
}
