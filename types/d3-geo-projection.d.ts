// d3-geo-projection ships no types; declare the little the tests use as a peer oracle.
declare module 'd3-geo-projection' {
  export type RawProjection = ((lambda: number, phi: number) => [number, number]) & {
    invert?: (x: number, y: number) => [number, number];
  };
  export function geoAiryRaw(beta: number): RawProjection;
}
