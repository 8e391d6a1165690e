/**
 * The canonical avatar skeleton shared by the segment database, the synthesis and the avatar.
 *
 * Bone names follow the VRM humanoid names. The index order below is fixed: every flat buffer
 * in the project that holds one entry per bone (rotations [B×4], positions [B×3]) uses it.
 * Parents come before children, so a single forward pass does forward kinematics.
 *
 * Space: metres, y up, the body faces +z and its left side is +x (as glTF and VRM).
 * Rest pose: T-pose (arms straight out sideways, palms down, legs straight down). Every bone's
 * rest rotation is the identity, so a canonical pose whose local rotations are all identity IS
 * the T-pose, and a bone's rest offset is also its rest direction in world space.
 *
 * Hands: the skeleton ends at the wrist. CMU finger data is not worth using, so there are no
 * finger bones; an avatar's own finger bones keep the relaxed pose the avatar was modelled in.
 */
export const CANONICAL_BONES = [
  'hips',
  'spine',
  'chest',
  'upperChest',
  'neck',
  'head',
  'leftShoulder',
  'leftUpperArm',
  'leftLowerArm',
  'leftHand',
  'rightShoulder',
  'rightUpperArm',
  'rightLowerArm',
  'rightHand',
  'leftUpperLeg',
  'leftLowerLeg',
  'leftFoot',
  'leftToes',
  'rightUpperLeg',
  'rightLowerLeg',
  'rightFoot',
  'rightToes',
] as const;

export type CanonicalBoneName = (typeof CANONICAL_BONES)[number];

/** Number of canonical bones (B). */
export const BONE_COUNT = CANONICAL_BONES.length;

/** Index of each bone in the fixed order. */
export const BONE_INDEX: Readonly<Record<CanonicalBoneName, number>> = Object.freeze(
  Object.fromEntries(CANONICAL_BONES.map((name, index) => [name, index])) as Record<CanonicalBoneName, number>,
);

/** Parent of each bone (null for the root), as data. */
export const BONE_PARENT_NAME: Readonly<Record<CanonicalBoneName, CanonicalBoneName | null>> = Object.freeze({
  hips: null,
  spine: 'hips',
  chest: 'spine',
  upperChest: 'chest',
  neck: 'upperChest',
  head: 'neck',
  leftShoulder: 'upperChest',
  leftUpperArm: 'leftShoulder',
  leftLowerArm: 'leftUpperArm',
  leftHand: 'leftLowerArm',
  rightShoulder: 'upperChest',
  rightUpperArm: 'rightShoulder',
  rightLowerArm: 'rightUpperArm',
  rightHand: 'rightLowerArm',
  leftUpperLeg: 'hips',
  leftLowerLeg: 'leftUpperLeg',
  leftFoot: 'leftLowerLeg',
  leftToes: 'leftFoot',
  rightUpperLeg: 'hips',
  rightLowerLeg: 'rightUpperLeg',
  rightFoot: 'rightLowerLeg',
  rightToes: 'rightFoot',
});

/** Parent index of each bone in the fixed order; -1 for the root. */
export const BONE_PARENT: Int8Array = Int8Array.from(CANONICAL_BONES, (name) => {
  const parent = BONE_PARENT_NAME[name];
  return parent === null ? -1 : BONE_INDEX[parent];
});

/** World position of the hips joint in the rest pose, metres (feet on the floor at y = 0). */
export const REST_ROOT_POSITION: Readonly<[number, number, number]> = [0, 1.0, 0];

/**
 * Rest offsets [B×3], metres: the position of each bone's joint relative to its parent's joint
 * in the T-pose (the root's entry is zero; its rest position is REST_ROOT_POSITION). Proportions
 * are those of an average adult about 1.76 m tall, close to the CMU subjects of the database.
 */
export const REST_OFFSETS: Float32Array = Float32Array.from([
  0, 0, 0, // hips
  0, 0.1, 0, // spine
  0, 0.12, 0, // chest
  0, 0.12, 0, // upperChest
  0, 0.12, 0, // neck
  0, 0.1, 0, // head
  0.03, 0.1, 0, // leftShoulder
  0.15, 0, 0, // leftUpperArm
  0.28, 0, 0, // leftLowerArm
  0.25, 0, 0, // leftHand
  -0.03, 0.1, 0, // rightShoulder
  -0.15, 0, 0, // rightUpperArm
  -0.28, 0, 0, // rightLowerArm
  -0.25, 0, 0, // rightHand
  0.09, -0.08, 0, // leftUpperLeg
  0, -0.42, 0, // leftLowerLeg
  0, -0.42, 0, // leftFoot
  0, -0.06, 0.13, // leftToes
  -0.09, -0.08, 0, // rightUpperLeg
  0, -0.42, 0, // rightLowerLeg
  0, -0.42, 0, // rightFoot
  0, -0.06, 0.13, // rightToes
]);

/**
 * End sites [B×3], metres: where each bone ends, relative to its own joint, in the rest pose.
 * Used for bones without a child in the direction they point (head top, hand tip, toe tip) and
 * by the avatar builder to size limbs. For bones with one main child it equals that child's
 * offset.
 */
export const REST_END_SITES: Float32Array = Float32Array.from([
  0, 0.1, 0, // hips → spine
  0, 0.12, 0, // spine → chest
  0, 0.12, 0, // chest → upperChest
  0, 0.12, 0, // upperChest → neck
  0, 0.1, 0, // neck → head
  0, 0.2, 0, // head → top of the head
  0.15, 0, 0, // leftShoulder → leftUpperArm
  0.28, 0, 0, // leftUpperArm → leftLowerArm
  0.25, 0, 0, // leftLowerArm → leftHand
  0.18, 0, 0, // leftHand → finger tips
  -0.15, 0, 0, // rightShoulder
  -0.28, 0, 0, // rightUpperArm
  -0.25, 0, 0, // rightLowerArm
  -0.18, 0, 0, // rightHand
  0, -0.42, 0, // leftUpperLeg → knee
  0, -0.42, 0, // leftLowerLeg → ankle
  0, -0.06, 0.13, // leftFoot → ball of the foot
  0, 0, 0.07, // leftToes → toe tip
  0, -0.42, 0, // rightUpperLeg
  0, -0.42, 0, // rightLowerLeg
  0, -0.06, 0.13, // rightFoot
  0, 0, 0.07, // rightToes
]);

/** The left/right mirror of each bone (itself for the centre line), by index. */
export const BONE_MIRROR: Int8Array = Int8Array.from(CANONICAL_BONES, (name) => {
  const mirrored = name.startsWith('left') ? 'right' + name.slice(4) : name.startsWith('right') ? 'left' + name.slice(5) : name;
  return BONE_INDEX[mirrored as CanonicalBoneName];
});
