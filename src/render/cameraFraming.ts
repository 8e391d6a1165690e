import { BONE_INDEX, REST_END_SITES, REST_OFFSETS } from '../skeleton/canonicalSkeleton';

/**
 * Camera framing presets, as a pure function of the avatar's height and the view's aspect.
 *
 * - full: the whole reach of the body: feet above the control bar, fingertips of arms raised
 *   straight up (REACH_PER_HEIGHT), and arms stretched out sideways (a T-pose is about as wide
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

const B = BONE_INDEX;
const length = (offsets: ArrayLike<number>, bone: number): number => Math.hypot(offsets[bone * 3], offsets[bone * 3 + 1], offsets[bone * 3 + 2]);

/**
 * Height of the fingertips of an arm raised straight up, as a fraction of the standing height,
 * on the canonical skeleton: the shoulder joint (hips 1.0 + spine to the upper arm, 0.44) plus
 * upper arm, forearm and hand (0.28 + 0.25 + 0.18) over 1.76 m = 1.22. Avatars are framed by
 * their height, so their own arms scale with it.
 */
export const REACH_PER_HEIGHT = (() => {
  const shoulder = 1 + REST_OFFSETS[B.spine * 3 + 1] + REST_OFFSETS[B.chest * 3 + 1] + REST_OFFSETS[B.upperChest * 3 + 1] + REST_OFFSETS[B.leftShoulder * 3 + 1] + REST_OFFSETS[B.leftUpperArm * 3 + 1];
  const arm = length(REST_OFFSETS, B.leftLowerArm) + length(REST_OFFSETS, B.leftHand) + length(REST_END_SITES, B.leftHand);
  return (shoulder + arm) / HEIGHT_PER_HIPS_HEIGHT;
})();
/**
 * Room under the feet while the control bar is shown, as a fraction of the height: the bar and
 * its gap take about 52 px of a 540 px view (10 %), and 0.15 of the height puts the floor 10.7 %
 * above the bottom of a full framing. Without the controls (?ui=0, H) a small margin is left.
 */
export const CONTROLS_FLOOR_MARGIN = 0.15;
export const BARE_FLOOR_MARGIN = 0.03;
/** Room above the raised fingertips. */
const REACH_MARGIN = 0.03;

const FULL_TOP = REACH_PER_HEIGHT + REACH_MARGIN;

/** The full framing's box for a floor margin. */
function fullBox(floorMargin: number): FramingBox {
  return { centre: (FULL_TOP - floorMargin) / 2, height: FULL_TOP + floorMargin, width: 1.15, lift: 0.08 };
}

const BOXES: Readonly<Record<Framing, FramingBox>> = {
  full: fullBox(CONTROLS_FLOOR_MARGIN),
  upper: { centre: 0.85, height: 0.4, width: 0.6, lift: 0.04 },
};

/**
 * Where to put the camera for a framing.
 *
 * @param avatarHeight standing height of the avatar, metres.
 * @param aspect view width / height.
 * @param fovDegrees vertical field of view of the camera.
 * @param controlsShown whether the control bar is on the page (full framing leaves room under the feet for it).
 * @param spread how far from the middle the farthest of several people stands, metres: the
 *   box widens by it on both sides so that everyone stays in view (0 for one person).
 */
export function frameCamera(framing: Framing, avatarHeight: number, aspect: number, fovDegrees: number, controlsShown = true, spread = 0): CameraPlacement {
  const box = framing === 'full' && !controlsShown ? fullBox(BARE_FLOOR_MARGIN) : BOXES[framing];
  const halfWidth = (box.width / 2) * avatarHeight + Math.max(0, spread);
  const halfHeight = Math.max((box.height / 2) * avatarHeight, halfWidth / Math.max(aspect, 1e-3));
  const distance = halfHeight / Math.tan((fovDegrees * Math.PI) / 360);
  const centreY = box.centre * avatarHeight;
  return {
    position: [0, centreY + box.lift * distance, distance],
    target: [0, centreY, 0],
  };
}
