/**
 * The projective panel's worksheet row: the table of what a view keeps as CSV or LaTeX, and the
 * two drawings as standalone SVG (worksheet.ts, loaded only when a button is pressed).
 */
import { downloadButtons } from '../downloads';
import type { KeptTable } from './keptTable';
import type * as Sheets from '../worksheet';

type Worksheet = typeof Sheets;

export function projectiveWorksheet(
  kept: KeptTable,
  board: SVGSVGElement,
  picture: SVGSVGElement,
  report: (message: string | null) => void,
): HTMLElement {
  const later = (run: (w: Worksheet) => void) => async (): Promise<void> =>
    run(await import('../worksheet'));
  return downloadButtons(
    'The figure for a worksheet',
    [
      [
        'Table as CSV',
        'kept-csv',
        later((w) => w.download('what-a-view-keeps.csv', w.tableToCsv(kept.text()), 'text/csv')),
      ],
      [
        'as LaTeX',
        'kept-latex',
        later((w) =>
          w.download('what-a-view-keeps.tex', w.tableToLatex(kept.text()), 'application/x-tex'),
        ),
      ],
      [
        'Board as SVG',
        'board-svg',
        later((w) => w.download('board.svg', w.standaloneSvg(board), 'image/svg+xml')),
      ],
      [
        'Picture as SVG',
        'projective-picture-svg',
        later((w) => w.download('picture.svg', w.standaloneSvg(picture), 'image/svg+xml')),
      ],
    ],
    report,
  );
}
