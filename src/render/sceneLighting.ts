import { DirectionalLight, HemisphereLight, type Object3D } from 'three';

/**
 * The scene's lights as data, so that the room can compute how its flat walls look under them
 * (flatSurfaceColor.ts) and the lights are built from the same numbers. Colours are sRGB hex,
 * intensities three.js units (no π factor), positions metres.
 *
 * A warm hemisphere for soft ambient light, a soft front fill, a key light high in front (the
 * only shadow caster, so the shadow falls near the feet) and a cool rim light from behind that
 * separates the figure from the background.
 */
export interface HemisphereSpec {
  readonly sky: string;
  readonly ground: string;
  readonly intensity: number;
}

export interface DirectionalSpec {
  readonly name: string;
  readonly color: string;
  readonly intensity: number;
  /** [3] where the light is, metres. */
  readonly position: readonly [number, number, number];
  /** [3] what it points at, metres. */
  readonly target: readonly [number, number, number];
  readonly castShadow: boolean;
}

export interface SceneLighting {
  readonly hemisphere: HemisphereSpec;
  readonly directional: readonly DirectionalSpec[];
}

export const SCENE_LIGHTING: SceneLighting = Object.freeze({
  hemisphere: Object.freeze({ sky: '#f6f4f0', ground: '#8a837c', intensity: 1.25 }),
  directional: Object.freeze([
    Object.freeze({ name: 'fill', color: '#fff6ea', intensity: 0.55, position: [1.2, 1.6, 3.0], target: [0, 1.0, 0], castShadow: false } as const),
    Object.freeze({ name: 'key', color: '#fffaf2', intensity: 2.6, position: [-1.0, 4.5, 1.8], target: [0, 0.9, 0], castShadow: true } as const),
    Object.freeze({ name: 'rim', color: '#dfe8ff', intensity: 1.6, position: [1.8, 2.4, -2.8], target: [0, 1.0, 0], castShadow: false } as const),
  ]),
});

/** The three.js lights of `lighting` (each directional light with its target). Allocates. */
export interface BuiltLights {
  /** Everything to add to the scene: lights and their targets. */
  readonly objects: Object3D[];
  readonly directional: DirectionalLight[];
  /** The shadow caster, or null. */
  readonly shadowCaster: DirectionalLight | null;
}

export function buildLights(lighting: SceneLighting): BuiltLights {
  const { hemisphere } = lighting;
  const objects: Object3D[] = [new HemisphereLight(hemisphere.sky, hemisphere.ground, hemisphere.intensity)];
  const directional: DirectionalLight[] = [];
  let shadowCaster: DirectionalLight | null = null;
  for (const spec of lighting.directional) {
    const light = new DirectionalLight(spec.color, spec.intensity);
    light.name = spec.name;
    light.position.set(...spec.position);
    light.target.position.set(...spec.target);
    light.castShadow = spec.castShadow;
    if (spec.castShadow) shadowCaster ??= light;
    directional.push(light);
    objects.push(light, light.target);
  }
  return { objects, directional, shadowCaster };
}
