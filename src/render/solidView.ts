/**
 * A solid, shaded picture of the world as the eye sees it, through any map of the picture sphere
 * (core pictureMaps.ts) at any field of view: the world is rendered once into a cube map at the
 * eye, then every pixel of the picture is traced back to its direction — through Eq 1 for linear
 * perspective, the inverse of Airy's r(θ) (Newton's method in the shader) for Airy, the closed
 * inverses of the other azimuthal maps and panoramas — and looked up in the cube map. One
 * program serves every map (a branch on a uniform), so a change of map compiles nothing.
 */
import type { PictureProjection } from '../core';
import {
  Color,
  CubeCamera,
  HalfFloatType,
  Matrix3,
  Mesh,
  OrthographicCamera,
  PlaneGeometry,
  Scene,
  ShaderMaterial,
  Vector3,
  WebGLCubeRenderTarget,
} from 'three';
import type { Camera, Group } from 'three';
import { getSharedRenderer } from './sharedRenderer';
import { warmPipelines } from './pipelineWarmup';

const vertexShader = /* glsl */ `
varying vec2 vUv;
void main() {
  vUv = uv;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}`;

const fragmentShader = /* glsl */ `
precision highp float;
uniform samplerCube envMap;
uniform int map;           // the picture's map: MAP_CODES below
uniform float halfWidth;   // half the picture's width, in picture units (d = 1)
uniform float aspect;      // width / height
uniform float c;           // Airy's balance coefficient ln cos(β/2)/tan²(β/2) (−1/2 for Eq 26)
uniform float rMax;        // the edge of the map
uniform mat3 viewToWorld;  // viewer frame → article frame
uniform float eyeHeight;   // the eye above the ground, in metres
varying vec2 vUv;

// Where the world has nothing (the cube map is clear there), the ground runs on to the horizon
// and the sky rises above it: level in every direction, so a wide view shows a true horizon
// and a 350° view a ground disc, not the edges of a finite floor.
vec3 groundAndSky(vec3 w) {
  vec3 horizon = vec3(0.80, 0.84, 0.88);
  if (w.y < -1e-4 && eyeHeight > 0.0) {
    float t = eyeHeight / -w.y;
    vec2 at = w.xz * t;
    // A faint metre grid that fades with distance, so that the ground reads as a plane.
    vec2 g = abs(fract(at) - 0.5);
    float line = smoothstep(0.47, 0.5, max(g.x, g.y)) * exp(-t / 25.0);
    vec3 ground = mix(vec3(0.80, 0.74, 0.63), vec3(0.66, 0.60, 0.50), line * 0.6);
    return mix(ground, horizon, 1.0 - exp(-t / 80.0));
  }
  return mix(horizon, vec3(0.62, 0.76, 0.92), sqrt(clamp(w.y, 0.0, 1.0)));
}

float lnCosHalf(float t) { return log(max(cos(t * 0.5), 1e-30)); }
float airyR(float t) {
  if (t < 1e-3) return t * (0.5 - c) + t * t * t * (-1.0 / 48.0 - c / 12.0);
  float T = tan(t * 0.5);
  return -2.0 * lnCosHalf(t) / T - 2.0 * c * T;
}
float airyDr(float t) {
  if (t < 1e-3) return 0.5 - c;
  float T = tan(t * 0.5);
  return 1.0 + (1.0 + T * T) * (lnCosHalf(t) / (T * T) - c);
}

void main() {
  vec2 p = (vUv * 2.0 - 1.0) * vec2(halfWidth, halfWidth / aspect);
  vec3 dir;
  // The map's rim, blended over about a pixel (fwidth), so its circle has a smooth edge.
  vec3 paper = vec3(0.96, 0.95, 0.92);
  float outside = 0.0;
  if (map == 0) {
    dir = normalize(vec3(p, 1.0));
  } else if (map >= 6) {
    // The panoramas: azimuth λ and elevation ϕ from the picture point.
    float lambda = map == 8 ? 2.0 * atan(p.x * 0.5) : p.x;
    float phi = map == 8 ? atan(p.y * (1.0 + cos(lambda)) * 0.5)
      : map == 7 ? 2.0 * atan(exp(p.y)) - 1.5707963
      : p.y;
    if (map == 6) {
      float edge = fwidth(p.y);
      outside = smoothstep(1.5707963 - edge, 1.5707963 + edge, abs(p.y));
      if (outside >= 1.0) { gl_FragColor = vec4(paper, 1.0); return; }
      phi = clamp(phi, -1.5707963, 1.5707963);
    }
    dir = vec3(cos(phi) * sin(lambda), sin(phi), cos(phi) * cos(lambda));
  } else {
    float r = length(p);
    float edge = fwidth(r);
    outside = smoothstep(rMax - edge, rMax + edge, r);
    if (outside >= 1.0) { gl_FragColor = vec4(paper, 1.0); return; }
    r = min(r, rMax);
    float t;
    if (map == 1) {
      // Invert Airy's r(θ): Newton's method from θ = r, kept inside (0, π).
      t = clamp(r, 1e-4, 3.0);
      for (int i = 0; i < 12; i++) {
        t = clamp(t - (airyR(t) - r) / max(airyDr(t), 1e-3), 1e-5, 3.1415);
      }
    } else if (map == 2) {
      t = 2.0 * atan(r * 0.5);
    } else if (map == 3) {
      t = r;
    } else if (map == 4) {
      t = 2.0 * asin(min(r * 0.5, 1.0));
    } else {
      t = asin(min(r, 1.0));
    }
    float phi = atan(p.y, p.x);
    dir = vec3(sin(t) * cos(phi), sin(t) * sin(phi), cos(t));
  }
  vec3 w = viewToWorld * dir;
  vec4 seen = textureCube(envMap, vec3(w.x, w.y, -w.z));
  vec3 colour = mix(groundAndSky(normalize(w)), seen.rgb, clamp(seen.a, 0.0, 1.0));
  gl_FragColor = vec4(mix(colour, paper, outside), 1.0);
}`;

/** The ground's height in the article's frame: the arches' floor, below every box. */
export const GROUND_Y = -3;

/** The shader's number for each map of the picture (one program, a branch per map). */
export const MAP_CODES: Readonly<Record<PictureProjection, number>> = {
  linear: 0,
  airy: 1,
  stereographic: 2,
  equidistant: 3,
  'equal-area': 4,
  orthographic: 5,
  equirectangular: 6,
  mercator: 7,
  pannini: 8,
};

export interface SolidViewSettings {
  /** The picture's map of the sphere of directions. */
  readonly map: PictureProjection;
  readonly halfWidth: number;
  readonly balanceCoefficient: number;
  readonly rMax: number;
  /** Columns: the viewer's x, y, z axes in the article's frame. */
  readonly viewToWorld: readonly number[];
  /** The eye in the article's frame. */
  readonly eye: readonly [number, number, number];
}

export class SolidRenderer {
  readonly target = new WebGLCubeRenderTarget(512, { type: HalfFloatType });
  readonly cube = new CubeCamera(0.05, 400, this.target);
  readonly quadScene = new Scene();
  readonly camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  readonly material: ShaderMaterial;
  readonly #quad: Mesh;

  constructor() {
    this.material = new ShaderMaterial({
      vertexShader,
      fragmentShader,
      uniforms: {
        envMap: { value: this.target.texture },
        map: { value: 0 },
        halfWidth: { value: 1 },
        aspect: { value: 4 / 3 },
        c: { value: -0.5 },
        rMax: { value: 10 },
        viewToWorld: { value: new Matrix3() },
        eyeHeight: { value: 3 },
      },
      depthTest: false,
      depthWrite: false,
    });
    this.#quad = new Mesh(new PlaneGeometry(2, 2), this.material);
    this.quadScene.add(this.#quad);
  }

  /**
   * Makes the pipelines of the world's capture and of the picture one object at a time, in
   * tasks that yield (pipelineWarmup.ts), before the first capture through this context: on a
   * software rasteriser each is a compile of its own, together a task of 300–450 ms otherwise.
   * Resolves at once without WebGL or with the context lost.
   */
  warm(world: Scene): Promise<void> {
    const shared = getSharedRenderer();
    if (!shared || shared.lost) return Promise.resolve();
    const face = this.cube.children[0] as Camera;
    return warmPipelines(shared.renderer, world, face, this.target).then(() =>
      warmPipelines(shared.renderer, this.quadScene, this.camera),
    );
  }

  /** Renders the world's cube map at the eye (once per change of world or eye). */
  capture(world: Scene | Group, eye: readonly [number, number, number]): boolean {
    const shared = getSharedRenderer();
    if (!shared || shared.lost) return false;
    this.cube.position.copy(new Vector3(eye[0], eye[1], -eye[2]));
    // Clear to nothing (alpha 0): the picture fills what the world leaves with ground and sky.
    const renderer = shared.renderer;
    const colour = renderer.getClearColor(new Color());
    const alpha = renderer.getClearAlpha();
    const background = (world as Scene).background ?? null;
    if ('background' in world) (world as Scene).background = null;
    renderer.setClearColor(0x000000, 0);
    try {
      this.cube.update(renderer, world as Scene);
    } finally {
      renderer.setClearColor(colour, alpha);
      if ('background' in world) (world as Scene).background = background;
    }
    return true;
  }

  /**
   * Draws the picture for these settings into a canvas: sized to its box, or to `size` in device
   * pixels for a canvas off the page.
   */
  draw(
    canvas: HTMLCanvasElement,
    s: SolidViewSettings,
    size?: { readonly width: number; readonly height: number },
  ): boolean {
    const shared = getSharedRenderer();
    if (!shared) return false;
    const u = this.material.uniforms;
    u.map!.value = MAP_CODES[s.map];
    u.halfWidth!.value = s.halfWidth;
    u.aspect!.value = size
      ? size.width / Math.max(1, size.height)
      : canvas.clientWidth / Math.max(1, canvas.clientHeight);
    u.c!.value = s.balanceCoefficient;
    u.rMax!.value = s.rMax;
    (u.viewToWorld!.value as Matrix3).fromArray(s.viewToWorld as number[]);
    u.eyeHeight!.value = s.eye[1] - GROUND_Y;
    return shared.draw(this.quadScene, this.camera, canvas, size);
  }

  dispose(): void {
    this.target.dispose();
    this.material.dispose();
    this.#quad.geometry.dispose();
  }
}
