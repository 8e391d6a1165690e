import { CANONICAL_BONES, type CanonicalBoneName } from '../skeleton/canonicalSkeleton';
import { AvatarError } from './avatarError';
import { bodyPartsInWords } from './avatarMessages';

/**
 * Bone naming schemes of the humanoid glTF files we accept, as canonical bone → node name.
 *
 * - hoten: the project's own avatar (public/avatar.glb): the canonical (VRM humanoid) names.
 * - mixamo: Adobe Mixamo rigs. Node names carry a "mixamorig:" prefix, which exporters also
 *   write as "mixamorig_", "mixamorig1:" (second character in a scene) or, after three.js
 *   strips the reserved ':' from node names, "mixamorigHips".
 * - readyPlayerMe: Ready Player Me avatars: the Mixamo names without any prefix.
 *
 * VRM files need no map: their humanoid extension names the bones (see loadAvatar.ts).
 */
export type AvatarBoneMapName = 'hoten' | 'mixamo' | 'readyPlayerMe';

/** Canonical bone → node name, for every canonical bone. */
export type AvatarBoneMap = Readonly<Record<CanonicalBoneName, string>>;

/** The project's own avatar: identity. */
export const HOTEN_BONE_MAP: AvatarBoneMap = Object.freeze(
  Object.fromEntries(CANONICAL_BONES.map((name) => [name, name])) as Record<CanonicalBoneName, string>,
);

/** Mixamo bone names without their prefix (see MIXAMO_PREFIX). */
export const MIXAMO_BONE_MAP: AvatarBoneMap = Object.freeze({
  hips: 'Hips',
  spine: 'Spine',
  chest: 'Spine1',
  upperChest: 'Spine2',
  neck: 'Neck',
  head: 'Head',
  leftShoulder: 'LeftShoulder',
  leftUpperArm: 'LeftArm',
  leftLowerArm: 'LeftForeArm',
  leftHand: 'LeftHand',
  rightShoulder: 'RightShoulder',
  rightUpperArm: 'RightArm',
  rightLowerArm: 'RightForeArm',
  rightHand: 'RightHand',
  leftUpperLeg: 'LeftUpLeg',
  leftLowerLeg: 'LeftLeg',
  leftFoot: 'LeftFoot',
  leftToes: 'LeftToeBase',
  rightUpperLeg: 'RightUpLeg',
  rightLowerLeg: 'RightLeg',
  rightFoot: 'RightFoot',
  rightToes: 'RightToeBase',
});

/** Ready Player Me uses the Mixamo names, unprefixed. */
export const READY_PLAYER_ME_BONE_MAP: AvatarBoneMap = MIXAMO_BONE_MAP;

/** "mixamorig:", "mixamorig_", "mixamorig1:" and three's sanitized "mixamorig" (':' removed). */
export const MIXAMO_PREFIX = /^mixamorig\d*[:_]?/;

/** Bones an avatar must have to be driven at all; the others are optional. */
export const REQUIRED_HUMANOID_BONES: readonly CanonicalBoneName[] = Object.freeze([
  'hips',
  'spine',
  'head',
  'leftUpperArm',
  'leftLowerArm',
  'rightUpperArm',
  'rightLowerArm',
  'leftUpperLeg',
  'leftLowerLeg',
  'rightUpperLeg',
  'rightLowerLeg',
] as const);

/** Which scheme a file uses and the actual node name of each canonical bone it has. */
export interface AvatarBoneBinding {
  readonly map: AvatarBoneMapName;
  /** Canonical bone → the node's name as found (prefix included); absent bones are left out. */
  readonly nodeNames: Readonly<Partial<Record<CanonicalBoneName, string>>>;
}

const CANDIDATES: ReadonlyArray<{ readonly name: AvatarBoneMapName | 'mixamoFamily'; readonly map: AvatarBoneMap }> = [
  { name: 'hoten', map: HOTEN_BONE_MAP },
  // Mixamo and Ready Player Me share names; the prefix decides between them below.
  { name: 'mixamoFamily', map: MIXAMO_BONE_MAP },
];

const DISPLAY_NAME: Readonly<Record<AvatarBoneMapName, string>> = { hoten: 'hoten/VRM names', mixamo: 'Mixamo', readyPlayerMe: 'Ready Player Me' };

/**
 * Picks the bone map that fits a model's node names best.
 *
 * @param nodeNames every node name in the file, in traversal order (the first match wins).
 * @throws AvatarError NOT_HUMANOID naming the missing core bones when no map covers
 *   REQUIRED_HUMANOID_BONES.
 */
export function detectBoneMap(nodeNames: Iterable<string>): AvatarBoneBinding {
  const names = [...nodeNames];
  let best: { binding: AvatarBoneBinding; found: number; missing: CanonicalBoneName[] } | null = null;
  for (const candidate of CANDIDATES) {
    const wanted = new Map<string, CanonicalBoneName>();
    for (const bone of CANONICAL_BONES) wanted.set(candidate.map[bone], bone);
    const found: Partial<Record<CanonicalBoneName, string>> = {};
    let prefixed = 0;
    for (const name of names) {
      const stripped = candidate.name === 'mixamoFamily' ? name.replace(MIXAMO_PREFIX, '') : name;
      const bone = wanted.get(stripped);
      if (bone === undefined || found[bone] !== undefined) continue;
      found[bone] = name;
      if (stripped !== name) prefixed++;
    }
    const map: AvatarBoneMapName = candidate.name === 'mixamoFamily' ? (prefixed > 0 ? 'mixamo' : 'readyPlayerMe') : candidate.name;
    const count = Object.keys(found).length;
    const missing = REQUIRED_HUMANOID_BONES.filter((bone) => found[bone] === undefined);
    if (best === null || missing.length < best.missing.length || (missing.length === best.missing.length && count > best.found)) {
      best = { binding: { map, nodeNames: found }, found: count, missing };
    }
  }
  if (best === null || best.missing.length > 0) {
    const nothingMatched = best === null || best.found === 0;
    const missing = best === null ? REQUIRED_HUMANOID_BONES : best.missing;
    const scheme = best === null || nothingMatched ? 'hoten' : best.binding.map;
    const what = nothingMatched
      ? 'no node is named like a hoten/VRM, Mixamo or Ready Player Me bone, so no body part it needs was found (hips, spine, head, arms and legs)'
      : `it looks like ${DISPLAY_NAME[scheme]} but has no bone for ${bodyPartsInWords(missing, scheme === 'hoten' ? (bone) => `node "${bone}"` : (bone) => `"${MIXAMO_BONE_MAP[bone]}"`)}`;
    throw new AvatarError(
      'NOT_HUMANOID',
      `The model has no humanoid skeleton that can be driven: ${what}. ` +
        'Use a VRM file, or a glTF/GLB rigged with Mixamo or Ready Player Me bone names (Hips, Spine, Head, LeftArm, LeftForeArm, LeftUpLeg, LeftLeg, …).',
    );
  }
  return best.binding;
}
