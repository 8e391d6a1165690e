import { Color, Group, Mesh, MeshLambertMaterial, PlaneGeometry, ShadowMaterial, Vector3 } from 'three';
import { flatSurfaceColor } from './flatSurfaceColor';
import { type BackgroundSpec, CHROMA_GREEN } from './backgroundSpec';
import { SCENE_LIGHTING, type SceneLighting } from './sceneLighting';

// The backgrounds of backgroundSpec.ts (see there), drawn with three.js.

/** How the renderer clears and what stands behind the avatar for one background. */
export interface Backdrop {
  /** sRGB clear colour and alpha. */
  readonly clearColor: Color;
  readonly clearAlpha: number;
  /** Floor, walls or shadow catcher; empty for transparent and green. */
  readonly objects: Group;
  /** Whether the avatar should cast a shadow that something receives. */
  readonly shadows: boolean;
  dispose(): void;
}

/** Room colours, sRGB: a warm light floor and a paler wall. */
const ROOM_FLOOR = '#cdc6bd';
export const ROOM_WALL = '#e4e6e8';
/** How much the wall glows by itself, so it reads lighter than the floor. */
export const ROOM_WALL_GLOW = 0.25;
const ROOM_WALL_DISTANCE = 2.6; // metres behind the avatar
const ROOM_SIZE = 14; // metres, big enough that the edges never show
const WALL_NORMAL = new Vector3(0, 0, 1);

/**
 * Builds the objects and clear settings of a background. Allocates; call on change only.
 *
 * @param lighting the scene's lights, which give the room's wall its colour.
 */
export function createBackdrop(spec: BackgroundSpec, lighting: SceneLighting = SCENE_LIGHTING): Backdrop {
  const objects = new Group();
  objects.name = `background:${spec.kind}`;
  const disposables: Array<{ dispose(): void }> = [];
  const plane = (width: number, height: number, material: MeshLambertMaterial | ShadowMaterial): Mesh => {
    const geometry = new PlaneGeometry(width, height);
    disposables.push(geometry, material);
    const mesh = new Mesh(geometry, material);
    mesh.receiveShadow = true;
    objects.add(mesh);
    return mesh;
  };
  let clearColor = new Color(0x000000);
  let clearAlpha = 1;
  let shadows = false;
  switch (spec.kind) {
    case 'transparent':
      clearAlpha = 0;
      break;
    case 'green':
      clearColor = new Color(CHROMA_GREEN);
      break;
    case 'color': {
      clearColor = new Color(spec.color);
      const catcher = plane(ROOM_SIZE, ROOM_SIZE, new ShadowMaterial({ opacity: 0.22 }));
      catcher.rotation.x = -Math.PI / 2;
      shadows = true;
      break;
    }
    case 'room': {
      clearColor = flatSurfaceColor(ROOM_WALL, WALL_NORMAL, lighting, ROOM_WALL, ROOM_WALL_GLOW);
      // The floor ends at the wall: beyond it the clear colour is the wall.
      const floor = plane(ROOM_SIZE, ROOM_SIZE, new MeshLambertMaterial({ color: ROOM_FLOOR }));
      floor.rotation.x = -Math.PI / 2;
      floor.position.z = ROOM_SIZE / 2 - ROOM_WALL_DISTANCE;
      shadows = true;
      break;
    }
    default: {
      const unknown: never = spec;
      throw new Error(`unknown background ${JSON.stringify(unknown)}`);
    }
  }
  return {
    clearColor,
    clearAlpha,
    objects,
    shadows,
    dispose() {
      objects.removeFromParent();
      for (const item of disposables) item.dispose();
    },
  };
}
