import { describe, expect, it } from 'vitest';
import { AvatarError } from '../../src/render/avatarError';
import { detectBoneMap, HOTEN_BONE_MAP, MIXAMO_BONE_MAP, READY_PLAYER_ME_BONE_MAP } from '../../src/render/avatarBoneMaps';
import { CANONICAL_BONES } from '../../src/skeleton/canonicalSkeleton';

const mixamoNames = (prefix: string): string[] => ['Armature', ...CANONICAL_BONES.map((bone) => prefix + MIXAMO_BONE_MAP[bone]), `${prefix}LeftHandIndex1`];

function detectError(names: string[]): AvatarError {
  try {
    detectBoneMap(names);
  } catch (error) {
    if (error instanceof AvatarError) return error;
    throw error;
  }
  throw new Error('detectBoneMap accepted a non-humanoid');
}

describe('detectBoneMap', () => {
  it('must recognise the project avatar by its canonical names', () => {
    const binding = detectBoneMap(['mannequin', ...CANONICAL_BONES]);
    expect(binding.map).toBe('hoten');
    expect(binding.nodeNames).toEqual(HOTEN_BONE_MAP);
  });

  it.each(['mixamorig:', 'mixamorig_', 'mixamorig1:', 'mixamorig'])('must recognise Mixamo names with the prefix "%s"', (prefix) => {
    const binding = detectBoneMap(mixamoNames(prefix));
    expect(binding.map).toBe('mixamo');
    expect(binding.nodeNames.hips).toBe(`${prefix}Hips`);
    expect(binding.nodeNames.leftUpperArm).toBe(`${prefix}LeftArm`);
    expect(binding.nodeNames.leftLowerArm).toBe(`${prefix}LeftForeArm`);
    expect(binding.nodeNames.rightUpperLeg).toBe(`${prefix}RightUpLeg`);
    expect(binding.nodeNames.leftToes).toBe(`${prefix}LeftToeBase`);
    expect(binding.nodeNames.upperChest).toBe(`${prefix}Spine2`);
    expect(Object.keys(binding.nodeNames)).toHaveLength(CANONICAL_BONES.length);
  });

  it('must recognise Ready Player Me names (Mixamo names without a prefix)', () => {
    const names = ['Armature', ...CANONICAL_BONES.map((bone) => READY_PLAYER_ME_BONE_MAP[bone]), 'Wolf3D_Body'];
    const binding = detectBoneMap(names);
    expect(binding.map).toBe('readyPlayerMe');
    expect(binding.nodeNames.chest).toBe('Spine1');
  });

  it('must accept a humanoid without the optional bones', () => {
    const optional = new Set(['chest', 'upperChest', 'neck', 'leftShoulder', 'rightShoulder', 'leftToes', 'rightToes', 'leftHand', 'rightHand', 'leftFoot', 'rightFoot']);
    const binding = detectBoneMap(CANONICAL_BONES.filter((bone) => !optional.has(bone)).map((bone) => `mixamorig:${MIXAMO_BONE_MAP[bone]}`));
    expect(binding.map).toBe('mixamo');
    expect(binding.nodeNames.upperChest).toBeUndefined();
  });

  it('must reject a model without a skeleton with NOT_HUMANOID naming the missing bones', () => {
    const error = detectError(['Cube', 'Light', 'Camera']);
    expect(error.code).toBe('NOT_HUMANOID');
    expect(error.message).toMatch(/no node is named like/);
    expect(error.message).toMatch(/VRM/);
  });

  it('must reject a partial Mixamo rig and say which of its bones are missing', () => {
    const names = mixamoNames('mixamorig:').filter((name) => name !== 'mixamorig:LeftForeArm' && name !== 'mixamorig:RightUpLeg');
    const error = detectError(names);
    expect(error.code).toBe('NOT_HUMANOID');
    expect(error.message).toContain('has no bone for the left forearm ("LeftForeArm") and the right thigh ("RightUpLeg")');
    expect(error.message).not.toContain('upper arm');
    // Body parts in words, not the canonical camelCase names.
    expect(error.message).not.toMatch(/leftLowerArm|rightUpperLeg/);
  });

  it('must take the first node when a name repeats', () => {
    const binding = detectBoneMap([...CANONICAL_BONES, 'hips']);
    expect(binding.nodeNames.hips).toBe('hips');
  });

  it('must not modify the name list it is given', () => {
    const names = mixamoNames('mixamorig:');
    const copy = [...names];
    detectBoneMap(names);
    expect(names).toEqual(copy);
  });
});
