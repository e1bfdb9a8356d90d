/**
 * The baseline of `bundle-embed-rotation`: a page that loads all of three.js and all of KaTeX
 * (its code and stylesheet; its fonts are counted apart), minified by the same Vite in the same
 * run. Every export is kept, so nothing is shaken out.
 */
import * as THREE from 'three';
import katex from 'katex';
import 'katex/dist/katex.min.css';

katex.render(String.raw`\mathbf{M}\mathbf{u} = \mathbf{u}`, document.getElementById('formula')!);
(window as unknown as { libraries: unknown }).libraries = { THREE, katex };
