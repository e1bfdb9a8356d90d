/**
 * Vanishing points (§2.1, Eq 3 and 4): where the images of each family of parallel edges meet,
 * marked in the picture and listed with their coordinates; with two perpendicular horizontal
 * families on a level view, Eq 4 (u_g = −d²/u_b) checked live. In Airy's projection a family of
 * lines meets at two points on opposite sides of the map, so none is listed.
 */
import type { Vec2 } from '../../core';
import { vanishingPoint } from '../../core';
import { texNumber, textNumber } from '../../render/tex';
import { h } from '../panel';
import { formulaList } from '../formulaList';
import type { PictureFrame } from './svg';
import { svgEl } from './svg';

export interface VanishingPoints {
  readonly element: HTMLElement;
  /** Marks the vanishing points in `layer` and lists them. */
  update(frame: PictureFrame, layer: SVGGElement): void;
}

export function createVanishingPoints(): VanishingPoints {
  const list = formulaList({ 'data-readout': 'vanishing' });
  const note = h('p', { class: 'readout-text' });
  const element = h(
    'section',
    { class: 'readout' },
    h('h3', {}, 'Vanishing points (Eq 3, 4)'),
    list.element,
    note,
  );
  return {
    element,
    update({ state: s, world, extent, X, Y, dirToView }, layer) {
      const vps: { label: string; p: Vec2 | null; color: string; id: string }[] =
        world.directions.map((d) => ({
          id: d.id,
          label: d.label,
          color: d.color,
          p: s.projection === 'linear' ? vanishingPoint(dirToView(d.dir), s.d) : null,
        }));
      for (const vp of vps) {
        if (!vp.p || Math.abs(vp.p[0]) > 6 * extent || Math.abs(vp.p[1]) > 6 * extent) continue;
        const g = svgEl('g', { class: 'vp', 'data-vp': vp.id });
        g.append(svgEl('circle', { cx: X(vp.p[0]), cy: Y(vp.p[1]), r: 5, fill: vp.color }));
        const t = svgEl('text', { x: X(vp.p[0]) + 8, y: Y(vp.p[1]) - 8 });
        t.textContent = `(${textNumber(vp.p[0], 3)}, ${textNumber(vp.p[1], 3)})`;
        g.append(t);
        layer.append(g);
      }
      const rows = vps
        .filter((v) => v.p)
        .map((v) => ({
          id: v.id,
          label: v.label,
          tex: `(${texNumber(v.p![0], 3)},\\ ${texNumber(v.p![1], 3)})`,
        }));
      const right = vps.find((v) => v.id === 'blue-0')?.p;
      const left = vps.find((v) => v.id === 'blue-1')?.p;
      if (right && left && s.pitch === 0)
        rows.push({
          id: 'eq4',
          label: 'Eq 4, u_g = −d²/u_b',
          tex: `u_g = ${texNumber(left[0], 4)},\\quad -d^2/u_b = ${texNumber((-s.d * s.d) / right[0], 4)}`,
        });
      list.show(rows);
      note.textContent = rows.length
        ? ''
        : s.projection === 'airy'
          ? 'In Airy’s projection parallel lines meet at two points, on opposite sides of the map.'
          : 'No finite vanishing points here.';
    },
  };
}
