/**
 * The baseline of `bundle`: the least a page can load to show a shaded three.js solid and one
 * KaTeX formula (the two libraries the app is built on), built by the same Vite in the same run.
 */
import katex from 'katex';
import 'katex/dist/katex.min.css';
import {
  AmbientLight,
  BoxGeometry,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  Scene,
  WebGLRenderer,
} from 'three';

katex.render(
  String.raw`\mathbf{M} = \begin{pmatrix} 0.612 & -0.612 & 0.500 \\ 0.707 & 0.707 & 0 \\ -0.354 & 0.354 & 0.866 \end{pmatrix}`,
  document.getElementById('formula')!,
  { displayMode: true },
);
const canvas = document.getElementById('view') as HTMLCanvasElement;
const renderer = new WebGLRenderer({ canvas, antialias: true });
renderer.setSize(400, 300, false);
const scene = new Scene();
scene.add(new AmbientLight('#ffffff', 2));
const cube = new Mesh(new BoxGeometry(1, 1, 1), new MeshStandardMaterial({ color: '#f08a24' }));
cube.rotation.set(0.5, 0.6, 0);
scene.add(cube);
const camera = new PerspectiveCamera(40, 4 / 3, 0.1, 100);
camera.position.set(0, 0, 4);
renderer.render(scene, camera);
