/**
 * The baseline of `rotation-frame`: a bare three.js page that draws one cube, turned every frame
 * by `frame(i)`, on a canvas of the size given in the address (?w=…&h=…), with about as many
 * triangles (?tris=…), the same lights, camera and antialiasing as the app's 3-D view.
 */
import {
  AmbientLight,
  BoxGeometry,
  DirectionalLight,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  Quaternion,
  Scene,
  Vector3,
  WebGLRenderer,
} from 'three';
import { wantAntialias } from '../../src/render/viewContexts';

const params = new URLSearchParams(location.search);
const w = Number(params.get('w') ?? 563);
const h = Number(params.get('h') ?? 422);
const tris = Number(params.get('tris') ?? 1200);
const canvas = document.getElementById('view') as HTMLCanvasElement;
canvas.style.width = `${w}px`;
canvas.style.height = `${h}px`;

// Multisampled only where the app's views are (on a GPU, not on a software rasteriser).
const renderer = new WebGLRenderer({ canvas, antialias: wantAntialias(), alpha: true });
renderer.setPixelRatio(1);
renderer.setSize(w, h, false);
const scene = new Scene();
scene.add(new AmbientLight('#ffffff', 1.4));
const sun = new DirectionalLight('#ffffff', 2.2);
sun.position.set(3, 5, 4);
const fill = new DirectionalLight('#ffffff', 0.8);
fill.position.set(-4, -2, -3);
scene.add(sun, fill);
// A box of s×s×s segments has 12·s² triangles.
const s = Math.max(1, Math.round(Math.sqrt(tris / 12)));
const cube = new Mesh(
  new BoxGeometry(1.3, 1.3, 1.3, s, s, s),
  new MeshStandardMaterial({ color: '#f08a24', roughness: 0.5 }),
);
scene.add(cube);
const camera = new PerspectiveCamera(40, w / h, 0.05, 100);
camera.position.set(2.7, 2.0, 4.0);
camera.lookAt(0, 0, 0);

const axis = new Vector3(1, 2, 3).normalize();
const q = new Quaternion();
Object.assign(window, {
  triangles: 12 * s * s,
  frame(i: number): void {
    cube.quaternion.copy(q.setFromAxisAngle(axis, (i * Math.PI) / 180));
    renderer.render(scene, camera);
  },
});
window.frame(0);

declare global {
  interface Window {
    frame(i: number): void;
  }
}
