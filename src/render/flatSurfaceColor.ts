import { Color, Vector3 } from 'three';
import type { SceneLighting } from './sceneLighting';

/** three.js's NeutralToneMapping (Khronos PBR Neutral), exposure 1, on a linear colour in place. */
export function neutralToneMap(color: Color): Color {
  const startCompression = 0.8 - 0.04;
  const desaturation = 0.15;
  const x = Math.min(color.r, color.g, color.b);
  const offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  color.r -= offset;
  color.g -= offset;
  color.b -= offset;
  const peak = Math.max(color.r, color.g, color.b);
  if (peak < startCompression) return color;
  const d = 1 - startCompression;
  const newPeak = 1 - (d * d) / (peak + d - startCompression);
  color.multiplyScalar(newPeak / peak);
  const g = 1 - 1 / (desaturation * (peak - newPeak) + 1);
  color.r += (newPeak - color.r) * g;
  color.g += (newPeak - color.g) * g;
  color.b += (newPeak - color.b) * g;
  return color;
}

const UP = new Vector3(0, 1, 0);

/**
 * What a flat, unshadowed MeshLambertMaterial surface with normal `normal` shows under
 * `lighting`, tone mapped (neutral): a linear colour for renderer.setClearColor, which three.js
 * turns into the canvas's sRGB but does not tone map. Directional lights and the hemisphere
 * light a plane uniformly, so the one colour is exact everywhere on it; a wall drawn as the
 * clear colour costs nothing per frame, which matters on a software renderer.
 *
 * The sum follows three.js's Lambert shading: (hemisphere(n) + Σ max(0, n·l) · light) · albedo / π
 * + emissive · emissiveIntensity. Allocates.
 *
 * @param albedo sRGB hex, as given to the material's `color`.
 * @param normal the surface normal (unit, world space).
 */
export function flatSurfaceColor(albedo: string, normal: Vector3, lighting: SceneLighting, emissive = '#000000', emissiveIntensity = 0): Color {
  const { hemisphere } = lighting;
  const irradiance = new Color(hemisphere.ground)
    .multiplyScalar(hemisphere.intensity)
    .lerp(new Color(hemisphere.sky).multiplyScalar(hemisphere.intensity), 0.5 * normal.dot(UP) + 0.5);
  const toLight = new Vector3();
  for (const light of lighting.directional) {
    toLight.set(...light.position).sub(new Vector3(...light.target)).normalize();
    irradiance.add(new Color(light.color).multiplyScalar(light.intensity * Math.max(0, normal.dot(toLight))));
  }
  const radiance = new Color(albedo).multiply(irradiance).multiplyScalar(1 / Math.PI);
  radiance.add(new Color(emissive).multiplyScalar(emissiveIntensity));
  return neutralToneMap(radiance);
}
