/**
 * The projective panel in words: what the theorem of the figure says now, on the board and in
 * the picture, for the panel's readout and its spoken summary; and what the circle became.
 */
import type { ProjectiveDerived } from '../../state/projective';
import { residualText } from './keptTable';

const KIND_WORDS = {
  ellipse: 'an ellipse: the circle lies wholly in front of the eye’s plane',
  parabola:
    'a parabola: the circle touches the eye’s plane at one point, whose picture is at infinity',
  hyperbola:
    'a hyperbola: the eye’s plane cuts the circle, whose two points on it go to infinity; its part behind the eye would be the other branch (dashed)',
  degenerate: 'a line: the board is seen edge-on',
} as const;

export function projectiveWords(p: ProjectiveDerived): { verdict: string; kind: string } {
  const kind = `The circle’s picture is ${KIND_WORDS[p.picture.conicKind]}.`;
  if (p.problem) return { verdict: p.problem, kind };
  const w = p.world;
  const q = p.picture;
  let verdict = '';
  if (p.figure === 'pascal' && w.pascal && q.pascal)
    verdict = `Pascal: X, Y, Z are off one line by ${residualText(w.pascal.residual)} on the board and by ${residualText(q.pascal.residual)} in the picture.`;
  else if (p.figure === 'brianchon' && w.brianchon && q.brianchon)
    verdict = `Brianchon: the three diagonals miss one point by ${residualText(w.brianchon.residual)} on the board and by ${residualText(q.brianchon.residual)} in the picture.`;
  else if (p.figure === 'desargues' && w.desargues && q.desargues) {
    const inPerspective = w.desargues.centreResidual < 1e-9;
    verdict = inPerspective
      ? `Desargues: in perspective from O, so X, Y, Z are on one line — off it by ${residualText(w.desargues.axisResidual)} on the board and ${residualText(q.desargues.axisResidual)} in the picture.`
      : `Desargues: the perspective is broken (AA′, BB′, CC′ miss one point by ${residualText(w.desargues.centreResidual)}), and X, Y, Z leave their line with it (off by ${residualText(w.desargues.axisResidual)}).`;
  } else if (p.figure === 'riemann')
    verdict =
      'On the Riemann sphere every line of the grid runs to N; in the picture the lines along the board run to their vanishing points, on the board’s vanishing line.';
  return { verdict, kind };
}
