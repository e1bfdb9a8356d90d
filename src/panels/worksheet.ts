/**
 * Worksheets: what a teacher takes away from a panel. Tables as CSV (RFC 4180) and as a LaTeX
 * `tabular`, pictures as a standalone SVG (the panel's styles written into it) or a PNG, each
 * offered as a download made in the browser. The buttons that offer them: ./downloads.ts.
 */
/** A table: a header row, then the body's rows, all as text. */
export interface TableText {
  readonly caption: string;
  readonly head: readonly string[];
  readonly rows: readonly (readonly string[])[];
}

/** A cell that is one number as the panels print it: a sign (− or -), digits, a decimal point. */
const NUMBER_CELL = /^[−-]?(?:\d+\.?\d*|\.\d+)(?:e[−+-]?\d+)?$/i;

/**
 * RFC 4180: fields with a comma, quote or line break are quoted, quotes doubled; CRLF lines. A
 * spreadsheet reads a number only with the ASCII hyphen-minus, so numeric cells printed with the
 * Unicode minus (−1.000) are written with it; the text starts with a UTF-8 byte-order mark, so
 * that a spreadsheet reads its other characters (°, θ, —) as UTF-8.
 */
export function tableToCsv(t: TableText): string {
  const number = (s: string): string => (NUMBER_CELL.test(s) ? s.replace(/−/g, '-') : s);
  const field = (raw: string): string => {
    const s = number(raw);
    return /[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
  };
  return '\uFEFF' + [t.head, ...t.rows].map((r) => r.map(field).join(',')).join('\r\n') + '\r\n';
}

/** LaTeX's special characters, escaped; the minus sign as a math minus. */
function latexCell(s: string): string {
  return s
    .replace(/\\/g, '\\textbackslash{}')
    .replace(/([&%$#_{}])/g, '\\$1')
    .replace(/~/g, '\\textasciitilde{}')
    .replace(/\^/g, '\\textasciicircum{}')
    .replace(/−/g, '$-$')
    .replace(/°/g, '$^\\circ$')
    .replace(/θ/g, '$\\theta$')
    .replace(/π/g, '$\\pi$')
    .replace(/√/g, '$\\surd$');
}

/** A `table` with a `tabular` (numbers right-aligned, the first column left) and its caption. */
export function tableToLatex(t: TableText): string {
  const cols = `l${'r'.repeat(Math.max(0, t.head.length - 1))}`;
  const line = (r: readonly string[]) => `    ${r.map(latexCell).join(' & ')} \\\\`;
  return [
    '\\begin{table}[ht]',
    '  \\centering',
    `  \\caption{${latexCell(t.caption)}}`,
    `  \\begin{tabular}{${cols}}`,
    '    \\hline',
    line(t.head),
    '    \\hline',
    ...t.rows.map(line),
    '    \\hline',
    '  \\end{tabular}',
    '\\end{table}',
    '',
  ].join('\n');
}

/** Offers `data` to the learner as a file called `name`. */
export function download(name: string, data: Blob | string, type = 'text/plain'): void {
  const blob = typeof data === 'string' ? new Blob([data], { type }) : data;
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 2000);
}

/** Properties of the panel's stylesheet that a standalone SVG file must carry itself. */
const SVG_PROPERTIES = [
  'fill',
  'fill-opacity',
  'stroke',
  'stroke-width',
  'stroke-dasharray',
  'stroke-opacity',
  'opacity',
  'font-family',
  'font-size',
  'font-weight',
  'text-anchor',
  'paint-order',
] as const;

/**
 * A standalone copy of an SVG drawn in a panel: every element's computed paint written into its
 * attributes (the panel's stylesheet stays behind in the shadow root), its size and background
 * set, no hooks for scripts.
 */
export function standaloneSvg(
  svg: SVGSVGElement,
  crop?: {
    readonly x: number;
    readonly y: number;
    readonly width: number;
    readonly height: number;
  },
): string {
  const copy = svg.cloneNode(true) as SVGSVGElement;
  const from = [svg, ...svg.querySelectorAll('*')];
  const to = [copy, ...copy.querySelectorAll('*')];
  from.forEach((el, i) => {
    const target = to[i]!;
    const cs = getComputedStyle(el);
    for (const p of SVG_PROPERTIES) {
      const v = cs.getPropertyValue(p);
      if (v && v !== 'normal') target.setAttribute(p, v);
    }
    if (cs.display === 'none' || cs.visibility === 'hidden') target.setAttribute('display', 'none');
    for (const a of [...target.attributes])
      if (a.name.startsWith('data-') || a.name === 'tabindex' || a.name === 'class')
        target.removeAttribute(a.name);
  });
  const [, , w, hgt] = crop
    ? [crop.x, crop.y, crop.width, crop.height]
    : (svg.getAttribute('viewBox') ?? '0 0 800 600').split(/\s+/).map(Number);
  if (crop) copy.setAttribute('viewBox', `${crop.x} ${crop.y} ${crop.width} ${crop.height}`);
  copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  copy.setAttribute('width', String(w));
  copy.setAttribute('height', String(hgt));
  copy.removeAttribute('style');
  const bg = getComputedStyle(svg).backgroundColor;
  const rect = document.createElementNS('http://www.w3.org/2000/svg', 'rect');
  rect.setAttribute('x', String(crop?.x ?? 0));
  rect.setAttribute('y', String(crop?.y ?? 0));
  rect.setAttribute('width', '100%');
  rect.setAttribute('height', '100%');
  rect.setAttribute('fill', bg && bg !== 'rgba(0, 0, 0, 0)' ? bg : '#ffffff');
  copy.insertBefore(rect, copy.firstChild);
  return `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(copy)}\n`;
}

/** The SVG as a PNG of `scale` times its size (2: sharp on paper and on a projector). */
export async function svgToPng(
  svgText: string,
  width: number,
  height: number,
  scale = 2,
): Promise<Blob> {
  const url = URL.createObjectURL(new Blob([svgText], { type: 'image/svg+xml' }));
  try {
    const img = new Image();
    img.width = width;
    img.height = height;
    await new Promise<void>((resolve, reject) => {
      img.onload = () => resolve();
      img.onerror = () => reject(new Error('The picture could not be drawn as a PNG'));
      img.src = url;
    });
    const canvas = document.createElement('canvas');
    canvas.width = Math.round(width * scale);
    canvas.height = Math.round(height * scale);
    const g = canvas.getContext('2d');
    if (!g) throw new Error('The picture could not be drawn as a PNG (no 2-D canvas)');
    g.drawImage(img, 0, 0, canvas.width, canvas.height);
    const blob = await new Promise<Blob | null>((r) => canvas.toBlob(r, 'image/png'));
    if (!blob) throw new Error('The picture could not be drawn as a PNG');
    return blob;
  } finally {
    URL.revokeObjectURL(url);
  }
}
