import { Color, type Material, type Mesh, type Object3D } from 'three';

/**
 * Tints and fades of an avatar's own materials (each loaded avatar has materials of its own).
 * The first call on a material keeps its authored colour, opacity and transparency in
 * userData, so tints do not compound and a fade returns the material exactly as it was.
 */
interface AuthoredLook {
  readonly color: Color | null;
  readonly opacity: number;
  readonly transparent: boolean;
}

const LOOK_KEY = 'hotenAuthoredLook';

function materialsOf(root: Object3D): Material[] {
  const out: Material[] = [];
  root.traverse((node) => {
    const mesh = node as Mesh;
    if (!mesh.isMesh) return;
    for (const material of Array.isArray(mesh.material) ? mesh.material : [mesh.material]) if (!out.includes(material)) out.push(material);
  });
  return out;
}

function authored(material: Material): AuthoredLook {
  const kept = material.userData[LOOK_KEY] as AuthoredLook | undefined;
  if (kept !== undefined) return kept;
  const color = (material as Material & { color?: Color }).color;
  const look: AuthoredLook = { color: color instanceof Color ? color.clone() : null, opacity: material.opacity, transparent: material.transparent };
  material.userData[LOOK_KEY] = look;
  return look;
}

/**
 * Tints an avatar: every material colour is its authored colour times `tint` (linear RGB
 * multipliers, [1, 1, 1] leaves it as authored).
 */
export function tintAvatar(root: Object3D, tint: readonly [number, number, number]): void {
  for (const material of materialsOf(root)) {
    const look = authored(material);
    const color = (material as Material & { color?: Color }).color;
    if (look.color === null || !(color instanceof Color)) continue;
    color.setRGB(look.color.r * tint[0], look.color.g * tint[1], look.color.b * tint[2]);
  }
}

/**
 * Shows an avatar at `opacity` in [0, 1]: 0 hides it, 1 shows it as authored, and between, its
 * materials blend (transparent only while fading, so a shown avatar draws as it always did).
 */
export function setAvatarOpacity(root: Object3D, opacity: number): void {
  const value = Math.min(1, Math.max(0, opacity));
  root.visible = value > 0;
  if (root.userData.hotenOpacity === value) return;
  root.userData.hotenOpacity = value;
  for (const material of materialsOf(root)) {
    const look = authored(material);
    const transparent = look.transparent || value < 1;
    material.opacity = look.opacity * value;
    if (material.transparent !== transparent) {
      material.transparent = transparent;
      material.needsUpdate = true;
    }
  }
}
