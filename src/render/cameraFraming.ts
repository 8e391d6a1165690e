/**
 * Camera framing presets, as a pure function of the avatar's height and the view's aspect.
 *
 * - full: the whole body with room for arms stretched out sideways (a T-pose is about as wide
 *   as the body is tall).
 * - upper: head and chest, as a webcam sees someone in a video call.
 *
 * Distances follow from the vertical field of view: a box of half-height h at distance d fills
 * the view when d = h / tan(fov / 2). Lengths in metres, the avatar stands at the origin facing
 * +z, the camera looks at it from +z.
 */
export type Framing = 'full' | 'upper';

export const FRAMINGS: readonly Framing[] = ['full', 'upper'];

/** Top of the head over hips height on the canonical skeleton (1.76 m / 1.0 m). */
export const HEIGHT_PER_HIPS_HEIGHT = 1.76;

export interface CameraPlacement {
  /** [3] camera position, metres. */
  readonly position: readonly [number, number, number];
  /** [3] point the camera looks at, metres. */
  readonly target: readonly [number, number, number];
}

interface FramingBox {
  /** Vertical centre, as a fraction of the avatar height. */
  readonly centre: number;
  /** Visible height and width, as fractions of the avatar height. */
  readonly height: number;
  readonly width: number;
  /** Camera height above the centre, as a fraction of the distance (a slight look down). */
  readonly lift: number;
}

const BOXES: Readonly<Record<Framing, FramingBox>> = {
  full: { centre: 0.5, height: 1.18, width: 1.15, lift: 0.08 },
  upper: { centre: 0.85, height: 0.4, width: 0.6, lift: 0.04 },
};

/**
 * Where to put the camera for a framing.
 *
 * @param avatarHeight standing height of the avatar, metres.
 * @param aspect view width / height.
 * @param fovDegrees vertical field of view of the camera.
 */
export function frameCamera(framing: Framing, avatarHeight: number, aspect: number, fovDegrees: number): CameraPlacement {
  const box = BOXES[framing];
  const halfHeight = Math.max(box.height / 2, box.width / 2 / Math.max(aspect, 1e-3)) * avatarHeight;
  const distance = halfHeight / Math.tan((fovDegrees * Math.PI) / 360);
  const centreY = box.centre * avatarHeight;
  return {
    position: [0, centreY + box.lift * distance, distance],
    target: [0, centreY, 0],
  };
}
