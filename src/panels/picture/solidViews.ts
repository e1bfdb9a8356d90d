/**
 * The picture panel's solid views (§4, Fig 23): the scene rendered into a cube map at the eye,
 * then remapped per pixel through linear perspective (Eq 1) and through Airy's projection at
 * the same field of view, so the two can be compared side by side up to 350°.
 */
import type { PictureProjection } from '../../core';
import {
  balanceCoefficient,
  directionFromViewer,
  pictureHalfWidth,
  projectionLimit,
} from '../../core';
import { MAP_WORDS } from '../mapNames';
import type { LabState, LabStore } from '../../state';
import { worldOf } from '../../state';
import { AmbientLight, Color, DirectionalLight, HemisphereLight, Scene } from 'three';
import { Disposer } from '../../render/axes';
import { getSharedRenderer, webglFailure } from '../../render/sharedRenderer';
import { softwareRendering } from '../../render/viewContexts';
import type { SolidViewSettings } from '../../render/solidView';
import { SolidRenderer } from '../../render/solidView';
import { composeStereo, eyeSize } from '../../render/stereo';
import { timed } from '../../render/timing';
import { createWorldMeshes } from '../../render/worldMeshes';
import { textNumber } from '../../render/tex';
import { h } from '../panel';
import { trackDue } from '../../render/settle';
import { DEG } from '../../core/units';

export interface SolidViews {
  readonly element: HTMLElement;
  /** Draws both views on the next frame (captures the cube map again if the eye moved). */
  draw(): void;
  destroy(): void;
}

export function createSolidViews(store: LabStore): SolidViews {
  const st = (): LabState => store.state;
  // Solid, shaded pictures (WebGL), linear and Airy at the same field of view.
  const solidCanvases = [0, 1].map((i) => {
    const c = h('canvas', {
      class: 'solid',
      role: 'img',
      'aria-label':
        i === 0 ? 'Solid picture, linear perspective' : 'Solid picture, Airy’s projection',
      'data-solid': i === 0 ? 'linear' : 'airy',
    });
    return c;
  });
  const solidCaptions = [h('figcaption', {}), h('figcaption', {})];
  const solidNote = h('p', { class: 'hint', 'data-readout': 'solid-note' });
  const solidHeading = h(
    'h3',
    {},
    'Solid pictures at the same field of view: linear (left) and Airy (right)',
  );
  const solidSection = h(
    'section',
    { class: 'readout' },
    solidHeading,
    h(
      'div',
      { class: 'solid-views' },
      ...solidCanvases.map((c, i) => h('figure', {}, c, solidCaptions[i]!)),
    ),
    solidNote,
  );
  const solid = getSharedRenderer() ? new SolidRenderer() : null;
  const worldScene = new Scene();
  worldScene.background = new Color('#dfe9f5');
  worldScene.add(new AmbientLight('#ffffff', 1.6));
  worldScene.add(new HemisphereLight('#ffffff', '#b9ad95', 1.4));
  const sun = new DirectionalLight('#ffffff', 2.4);
  sun.position.set(6, 12, 4);
  worldScene.add(sun);
  let worldDisposer = new Disposer();
  let worldKey = '';
  let captured = '';
  let solidFrame = 0;
  let airyFrame = 0;
  /** Whether the pictures have been drawn once (their first draws are spread over frames). */
  let firstDrawn = false;
  /**
   * The capture's and the picture's pipelines: made in pieces before the first capture through
   * the context (SolidRenderer.warm, on a software rasteriser), being made, or not yet.
   */
  let warmed: 'no' | 'warming' | 'yes' = 'no';
  let leftSolid: SolidRenderer | null = null;
  let rightSolid: SolidRenderer | null = null;
  let capturedStereo = '';
  const leftCanvas = document.createElement('canvas');
  const rightCanvas = document.createElement('canvas');
  // A lost WebGL context takes the cube map with it: capture again once it is back.
  const stopRestore = getSharedRenderer()?.onRestore(() => {
    captured = '';
    capturedStereo = '';
    warmed = 'no';
    drawSolid();
  });
  if (!solid)
    solidNote.textContent = `The solid pictures need WebGL, which could not start here (${webglFailure() || 'no WebGL'}). The vector picture above and every number still work.`;

  const drawSolid = (): void => {
    if (!solid) return;
    cancelAnimationFrame(solidFrame);
    cancelAnimationFrame(airyFrame);
    airyFrame = 0;
    solidFrame = requestAnimationFrame(() => {
      solidFrame = 0;
      const s = st();
      const key = `${s.scene}/${s.wheel.join(',')}/${s.scene === 't' ? store.derived.quat.join(',') : ''}`;
      if (key !== worldKey) {
        worldKey = key;
        worldScene.children.filter((c) => c.userData.world).forEach((c) => worldScene.remove(c));
        worldDisposer.dispose();
        worldDisposer = new Disposer();
        const g = createWorldMeshes(worldOf(s, store.derived.quat), s.scene, worldDisposer);
        const floor = g.getObjectByName('floor');
        if (floor) floor.visible = false;
        g.userData.world = true;
        worldScene.add(g);
        captured = '';
      }
      if (warmed === 'no' && !softwareRendering()) warmed = 'yes'; // a GPU makes them at once
      if (warmed !== 'yes') {
        // Drawn once the pipelines are made (a software rasteriser's, in pieces).
        if (warmed === 'no') {
          warmed = 'warming';
          const done = (): void => {
            warmed = 'yes';
            drawSolid();
          };
          solid.warm(worldScene).then(done, done);
        }
        return;
      }
      const eyeKey = `${key}|${s.eye.join(',')}`;
      if (eyeKey !== captured && solid.capture(worldScene, s.eye as [number, number, number])) {
        captured = eyeKey;
        // Six renders of the world into the cube map are a frame's work on a software
        // rasteriser: the pictures are drawn from it in the next frame (a drag of the view
        // captures nothing and draws in every frame).
        if (!firstDrawn) {
          drawSolid();
          return;
        }
      }
      // Two eyes (§1): each eye's own cube map, captured where that eye is.
      const eyes = s.stereo === 'off' ? null : store.derived.stereo;
      if (eyes) {
        leftSolid ??= new SolidRenderer();
        rightSolid ??= new SolidRenderer();
        const stereoKey = `${key}|${eyes.left.join(',')}|${eyes.right.join(',')}`;
        if (
          stereoKey !== capturedStereo &&
          leftSolid.capture(worldScene, eyes.left as [number, number, number]) &&
          rightSolid.capture(worldScene, eyes.right as [number, number, number])
        )
          capturedStereo = stereoKey;
      }
      /** One view: as the one eye sees it, or the two eyes' pictures made into one. */
      const view = (canvas: HTMLCanvasElement, settings: SolidViewSettings): void => {
        const box = boxes.get(canvas) ?? { width: canvas.clientWidth, height: canvas.clientHeight };
        const dpr = Math.min(window.devicePixelRatio || 1, 2);
        if (!eyes || !leftSolid || !rightSolid || s.stereo === 'off') {
          solid.draw(canvas, settings, {
            width: Math.max(1, Math.round(box.width * dpr)),
            height: Math.max(1, Math.round(box.height * dpr)),
          });
          return;
        }
        const width = Math.max(2, Math.round(box.width * dpr));
        const height = Math.max(1, Math.round(box.height * dpr));
        const size = eyeSize(s.stereo, width, height);
        leftSolid.draw(leftCanvas, { ...settings, eye: eyes.left }, size);
        rightSolid.draw(rightCanvas, { ...settings, eye: eyes.right }, size);
        composeStereo(canvas, leftCanvas, rightCanvas, s.stereo, width, height);
      };
      const cols = [
        directionFromViewer([1, 0, 0], s.yaw * DEG, s.pitch * DEG),
        directionFromViewer([0, 1, 0], s.yaw * DEG, s.pitch * DEG),
        directionFromViewer([0, 0, 1], s.yaw * DEG, s.pitch * DEG),
      ];
      const viewToWorld = cols.flat();
      const beta = s.balance * DEG;
      const cBal = balanceCoefficient(beta);
      const linearFov = Math.min(s.fov, 170);
      // Beside linear perspective, the picture's own map (Airy's when the picture is linear).
      const other: PictureProjection = s.projection === 'linear' ? 'airy' : s.projection;
      const otherHalf = pictureHalfWidth(other, (s.fov / 2) * DEG, 1, beta);
      const limit = projectionLimit(other);
      const otherFov = Math.min(s.fov, (2 * limit.angle) / DEG - (limit.open ? 10 : 0), 350);
      const first = !firstDrawn;
      firstDrawn = true;
      timed('solid-linear', () =>
        view(solidCanvases[0]!, {
          map: 'linear',
          halfWidth: Math.tan((linearFov / 2) * DEG),
          balanceCoefficient: cBal,
          rMax: 1e9,
          viewToWorld,
          eye: s.eye as [number, number, number],
        }),
      );
      // The first time, each picture in a frame of its own (each compiles its program).
      const drawOther = (): void => {
        airyFrame = 0;
        timed('solid-airy', () =>
          view(solidCanvases[1]!, {
            map: other,
            halfWidth: otherHalf,
            balanceCoefficient: cBal,
            rMax: otherHalf,
            viewToWorld,
            eye: s.eye as [number, number, number],
          }),
        );
      };
      if (first) airyFrame = requestAnimationFrame(drawOther);
      else drawOther();
      solidCanvases[1]!.setAttribute('data-solid', other);
      solidCanvases[1]!.setAttribute('aria-label', `Solid picture, ${MAP_WORDS[other].inSentence}`);
      solidCaptions[0]!.textContent =
        s.fov > 170
          ? `linear, ${linearFov}° — it cannot show ${textNumber(s.fov, 0)}°: at 180° the picture plane would be infinite`
          : `linear, ${textNumber(s.fov, 0)}°`;
      solidCaptions[1]!.textContent =
        other === 'airy'
          ? `Airy${s.balance ? `, β = ${textNumber(s.balance, 1)}°` : ' (Eq 26)'}, ${textNumber(otherFov, 0)}°`
          : `${MAP_WORDS[other].name}, ${textNumber(otherFov, 0)}°`;
      solidHeading.textContent = `Solid pictures at the same field of view: linear (left) and ${other === 'airy' ? 'Airy' : MAP_WORDS[other].inSentence} (right)`;
      solidNote.textContent =
        s.fov < 120
          ? 'Widen the field of view: linear perspective stretches things towards its edge, Airy’s projection bends straight lines instead.'
          : '';
    });
  };

  /**
   * Each picture's box (CSS px), from the resize observer: read from the canvas in a frame whose
   * picture and readouts have just changed, it would make the browser lay the page out early.
   */
  const boxes = new Map<Element, { width: number; height: number }>();
  const resize = new ResizeObserver((entries) => {
    for (const e of entries)
      boxes.set(e.target, { width: e.contentRect.width, height: e.contentRect.height });
    drawSolid();
  });
  solidCanvases.forEach((c) => resize.observe(c));
  // A picture asked for in the next frame is work due (settle.ts).
  const untrack = trackDue(() => solidFrame !== 0 || airyFrame !== 0);
  return {
    element: solidSection,
    draw: drawSolid,
    destroy() {
      stopRestore?.();
      untrack();
      cancelAnimationFrame(solidFrame);
      cancelAnimationFrame(airyFrame);
      resize.disconnect();
      worldDisposer.dispose();
      solid?.dispose();
      leftSolid?.dispose();
      rightSolid?.dispose();
    },
  };
}
