/**
 * Counts for leak tests, benchmarks and diagnostics (`PerspectiveLabElement.debug()`): live 3-D
 * views, WebGL contexts, what the last draw sent. A module of its own, free of three.js, so the
 * element can report them without loading the 3-D code.
 */
export const counters = {
  /** 3-D views that exist. */
  views: 0,
  /** WebGL contexts created by the page's renderers and not yet released. */
  contexts: 0,
  /** Of those, the views' own (at most MAX_CONTEXTS), and the most there ever were at once. */
  ownContexts: 0,
  maxOwnContexts: 0,
  /** The views' contexts run on a software rasteriser (so without multisampling). */
  software: false,
  /** What the last draw sent to WebGL (a benchmark baseline of the same triangle count). */
  lastDraw: { triangles: 0, calls: 0 },
  /**
   * Readouts typeset in full, and patched in place (numbers, signs), since the page opened; of
   * the full ones, how many were first typesettings run in slices that yield (settle.ts); and
   * how many were a narrower form, for a formula whose width, read after a frame, showed it did
   * not fit (katexMeasure.ts: these too run in slices).
   */
  typeset: { full: 0, patched: 0, sliced: 0, narrower: 0 },
  /** Steps of pipeline making run (pipelineWarmup.ts): each a draw into a pixel, read back. */
  pipelineSteps: 0,
};
