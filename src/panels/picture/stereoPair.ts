/**
 * Two eyes (§1): the article's picture is for one eye; binocular vision sees two, from eyes a
 * few centimetres apart. Here the picture for each eye, side by side for parallel or crossed
 * viewing, or as a red–cyan anaglyph (red the left eye, cyan the right, on a neutral ground),
 * and depth recovered from disparity, the idea behind photogrammetry: a corner's two images lie
 * d·b/z apart horizontally for eyes b apart (Eq 1 for each eye), so z = d·b/disparity.
 */
import type { LabState, LabStore, World } from '../../state';
import { renderMath } from '../../render/katex';
import { ANAGLYPH_LEFT, ANAGLYPH_RIGHT } from '../../render/stereo';
import { texNumber, textNumber } from '../../render/tex';
import { h } from '../panel';
import { H, W, pictureFrame, scenePaths, svgEl } from './svg';

export interface StereoPair {
  readonly element: HTMLElement;
  /** Draws both eyes' pictures and the depth readout. */
  update(state: LabState, world: World): void;
  /** The depth readout only, for the corner now pointed at (the pictures do not change). */
  showDepth(state: LabState, world: World): void;
}

export function createStereoPair(store: LabStore): StereoPair {
  const svg = svgEl('svg', { class: 'stereo-svg', 'data-readout': 'stereo', role: 'img' });
  const caption = h('p', { class: 'hint' });
  const depth = h('div', { class: 'math', 'data-readout': 'disparity' });
  const depthNote = h('p', { class: 'readout-text', 'data-readout': 'disparity-note' });
  const element = h(
    'section',
    { class: 'readout stereo-section' },
    h('h3', {}, 'Two eyes (§1): a stereo pair, and depth from disparity'),
    svg,
    caption,
    depth,
    depthNote,
  );
  /** Depth from disparity, for the corner pointed at (or the first one both eyes see). */
  const showDepth = (s: LabState, world: World): void => {
    if (s.stereo === 'off') return;
    const eyes = store.derived.stereo;
    const left = pictureFrame({ ...s, eye: eyes.left, projection: 'linear' }, world);
    const right = pictureFrame({ ...s, eye: eyes.right, projection: 'linear' }, world);
    const centre = pictureFrame({ ...s, projection: 'linear' }, world);
    const seen = world.corners
      .map((c) => {
        const l = left.project(left.toView(c.p));
        const r = right.project(right.toView(c.p));
        return l && r ? { c, l, r, z: centre.toView(c.p)[2] } : null;
      })
      .filter((x) => x !== null);
    const chosen = seen.find((x) => x.c.id === store.hover) ?? seen[0];
    if (!chosen) {
      renderMath(depth, '');
      depthNote.textContent = 'No corner of this scene is in front of both eyes.';
      return;
    }
    const { c, l, r, z } = chosen;
    const disparity = l[0] - r[0];
    const b = s.separation;
    const n = (x: number) => texNumber(x, 4);
    const parts = [
      `u_L, v_L = ${n(l[0])},\\ ${n(l[1])}`,
      `u_R, v_R = ${n(r[0])},\\ ${n(r[1])}`,
      `u_L - u_R = ${texNumber(disparity, 5)}`,
      `z = \\frac{d\\,b}{u_L - u_R} = \\frac{${texNumber(s.d, 3)} \\times ${texNumber(b, 3)}}{${texNumber(disparity, 5)}} = ${n((s.d * b) / disparity)}`,
    ];
    renderMath(
      depth,
      [parts.join(',\\quad '), `\\begin{gathered} ${parts.join(' \\\\ ')} \\end{gathered}`],
      { display: true },
    );
    depthNote.textContent = `${c.label}: its true depth from the eyes is z = ${z.toFixed(4)}. The two images of a corner lie on one level (v_L = v_R) and are shifted sideways by d·b/z, so the shift gives the depth back exactly. Point at another corner in the picture or Table 1 to choose it.`;
  };
  return {
    element,
    showDepth,
    update(s, world) {
      element.hidden = s.stereo === 'off';
      if (s.stereo === 'off') return;
      const eyes = store.derived.stereo;
      const left = pictureFrame({ ...s, eye: eyes.left, projection: 'linear' }, world);
      const right = pictureFrame({ ...s, eye: eyes.right, projection: 'linear' }, world);
      const anaglyph = s.stereo === 'anaglyph';
      const pair = s.stereo === 'cross' ? [right, left] : [left, right];
      svg.setAttribute('viewBox', `0 0 ${anaglyph ? W : 2 * W} ${H}`);
      svg.classList.toggle('anaglyph', anaglyph);
      svg.replaceChildren();
      pair.forEach((frame, i) => {
        const isLeft = frame === left;
        const g = svgEl('g', {
          transform: anaglyph ? '' : `translate(${i * W} 0)`,
          'data-eye': isLeft ? 'left' : 'right',
          class: 'eye',
        });
        g.append(svgEl('rect', { x: 1, y: 1, width: W - 2, height: H - 2, class: 'pane' }));
        const paths = scenePaths(frame);
        const ink = anaglyph ? (isLeft ? ANAGLYPH_LEFT : ANAGLYPH_RIGHT) : null;
        g.append(
          svgEl('path', { d: paths.horizon, class: 'horizon', ...(ink ? { stroke: ink } : {}) }),
        );
        for (const line of paths.lines)
          g.append(
            svgEl('path', {
              d: line.d,
              stroke: ink ?? line.color,
              'stroke-width': Math.max(line.width, anaglyph ? 2 : 1.2),
              fill: 'none',
            }),
          );
        svg.append(g);
      });
      const words = {
        parallel:
          'Left eye’s picture on the left, right eye’s on the right: look through the screen, as through a stereoscope, until the two fuse.',
        cross:
          'Right eye’s picture on the left, left eye’s on the right: cross your eyes until the two fuse in the middle.',
        anaglyph:
          'Red lines for the left eye, cyan for the right, on a neutral ground: view with red–cyan glasses, red over the left eye.',
      } as const;
      caption.textContent = `${words[s.stereo]} Eyes ${textNumber(s.separation * 100, 1)} cm apart, at (${eyes.left.map((x) => textNumber(x, 3)).join(', ')}) and (${eyes.right.map((x) => textNumber(x, 3)).join(', ')}).`;
      svg.setAttribute(
        'aria-label',
        `A stereo pair of the picture, ${s.stereo === 'anaglyph' ? 'as a red–cyan anaglyph' : `for ${s.stereo} viewing`}.`,
      );

      showDepth(s, world);
    },
  };
}
