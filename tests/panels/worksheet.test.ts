/**
 * Worksheets: tables as CSV (RFC 4180) and as a LaTeX tabular, exactly.
 */
import { describe, expect, it } from 'vitest';
import { tableToCsv, tableToLatex } from '../../src/panels/worksheet';

const T = {
  caption: 'Table 1: corners (x, y, z) & their images; 100% of them',
  head: ['corner', 'x', 'u'],
  rows: [
    ['blue top 1', '1.000', '0.250'],
    ['a "quoted", odd one', '−1.000', '—'],
  ],
};

describe('tableToCsv', () => {
  it('writes a header and rows, quoting only where RFC 4180 needs it, with CRLF', () => {
    expect(tableToCsv(T)).toBe(
      '\uFEFFcorner,x,u\r\nblue top 1,1.000,0.250\r\n"a ""quoted"", odd one",-1.000,—\r\n',
    );
  });
  it('writes numbers with the ASCII minus a spreadsheet reads, and leaves text as it is', () => {
    const csv = tableToCsv({
      caption: '',
      head: ['a', 'b', 'c', 'd', 'e'],
      rows: [['−0.518', '−1e−7', '−', 'x − y', '(−1.000, 0)']],
    });
    expect(csv).toBe('\uFEFFa,b,c,d,e\r\n-0.518,-1e-7,−,x − y,"(−1.000, 0)"\r\n');
    // A spreadsheet's number parser: every numeric cell parses, to its value.
    expect(Number(csv.split('\r\n')[1]!.split(',')[0])).toBe(-0.518);
  });
});

describe('tableToLatex', () => {
  it('escapes LaTeX’s specials, sets minus signs in math, aligns numbers right', () => {
    const tex = tableToLatex(T);
    expect(tex).toContain('\\caption{Table 1: corners (x, y, z) \\& their images; 100\\% of them}');
    expect(tex).toContain('\\begin{tabular}{lrr}');
    expect(tex).toContain('    corner & x & u \\\\');
    expect(tex).toContain('    a "quoted", odd one & $-$1.000 & — \\\\');
    expect(tex.trim().endsWith('\\end{table}')).toBe(true);
  });
});
