import { Group, Object3D, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { PoseRetarget } from '../../src/render/retarget';
import { BONE_COUNT, BONE_INDEX, CANONICAL_BONES, type CanonicalBoneName, REST_OFFSETS, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics } from '../../src/skeleton/forwardKinematics';
import { aPose, buildCodeAvatar, type CodeAvatar, identityPose, setBoneRotation } from './fixtures/codeAvatar';

/** A pose that bends the left elbow 90° forward, plus enough elsewhere to exercise every chain. */
function elbowPose(): Float32Array {
  const pose = identityPose();
  setBoneRotation(pose, 'leftLowerArm', [0, 1, 0], -90); // forearm from +x to +z (forward)
  setBoneRotation(pose, 'leftUpperArm', [0, 0, 1], 20);
  setBoneRotation(pose, 'rightUpperArm', [1, 0, 0], 35);
  setBoneRotation(pose, 'spine', [0, 1, 0], 15);
  setBoneRotation(pose, 'chest', [1, 0, 0], 10);
  setBoneRotation(pose, 'leftUpperLeg', [1, 0, 0], -40);
  setBoneRotation(pose, 'leftLowerLeg', [1, 0, 0], 60);
  setBoneRotation(pose, 'hips', [0, 1, 0], 25);
  return pose;
}

const ROOT = Float32Array.from([0.1, 0.95, -0.2]);

/** Canonical FK world positions [B×3] of a pose, metres. */
function canonicalPositions(pose: Float32Array, root: ArrayLike<number>): Float64Array {
  const positions = new Float64Array(BONE_COUNT * 3);
  forwardKinematics(pose, root, REST_OFFSETS, positions, new Float64Array(BONE_COUNT * 4));
  return positions;
}

/** A bone's world position relative to the avatar root. */
function positionInRoot(avatar: CodeAvatar, bone: CanonicalBoneName): Vector3 {
  avatar.root.updateMatrixWorld(true);
  const node = avatar.bones[bone]!;
  return node.getWorldPosition(new Vector3()).applyMatrix4(avatar.root.matrixWorld.clone().invert());
}

function expectJointsAt(avatar: CodeAvatar, expected: Float64Array, scale: number, bones: readonly CanonicalBoneName[] = CANONICAL_BONES): void {
  for (const bone of bones) {
    const b = BONE_INDEX[bone];
    const actual = positionInRoot(avatar, bone);
    const want = new Vector3(expected[b * 3], expected[b * 3 + 1], expected[b * 3 + 2]).multiplyScalar(scale);
    // within 1 mm · scale
    expect(actual.distanceTo(want), bone).toBeLessThan(0.001 * scale);
  }
}

describe('PoseRetarget', () => {
  it('must leave a T-pose avatar at rest for the identity canonical pose', () => {
    const avatar = buildCodeAvatar({ twistedFrames: true, scale: 0.9 });
    const rest = CANONICAL_BONES.map((bone) => avatar.bones[bone]!.quaternion.clone());
    const hipsRest = avatar.bones.hips!.position.clone();
    const retarget = new PoseRetarget(avatar.root, avatar.bones);
    retarget.apply(REST_ROOT_POSITION, identityPose());
    CANONICAL_BONES.forEach((bone, b) => {
      expect(Math.abs(avatar.bones[bone]!.quaternion.dot(rest[b])), bone).toBeCloseTo(1, 6);
    });
    expect(avatar.bones.hips!.position.distanceTo(hipsRest)).toBeLessThan(1e-6);
  });

  it('must put every joint where canonical FK puts it for a T-pose avatar with twisted bone frames', () => {
    const avatar = buildCodeAvatar({ twistedFrames: true, scale: 1.1 });
    const pose = elbowPose();
    new PoseRetarget(avatar.root, avatar.bones).apply(ROOT, pose);
    expectJointsAt(avatar, canonicalPositions(pose, ROOT), 1.1);
  });

  it('must put the left hand where canonical FK puts it when the elbow bends 90°, for a T-pose avatar', () => {
    const avatar = buildCodeAvatar();
    const pose = elbowPose();
    new PoseRetarget(avatar.root, avatar.bones).apply(ROOT, pose);
    const expected = canonicalPositions(pose, ROOT);
    expectJointsAt(avatar, expected, 1, ['leftHand']);
    // The forearm keeps its length: the hand is 25 cm from the elbow.
    const hand = positionInRoot(avatar, 'leftHand');
    const elbow = positionInRoot(avatar, 'leftLowerArm');
    expect(hand.distanceTo(elbow)).toBeCloseTo(0.25, 5);
  });

  it('must put the left hand where canonical FK puts it for an avatar whose rest arms hang in a 45° A-pose', () => {
    const avatar = buildCodeAvatar({ restPose: aPose(), twistedFrames: true, scale: 0.85 });
    const pose = elbowPose();
    new PoseRetarget(avatar.root, avatar.bones).apply(ROOT, pose);
    expectJointsAt(avatar, canonicalPositions(pose, ROOT), 0.85);
  });

  it('must bring A-pose arms up into the T-pose for the identity canonical pose', () => {
    const avatar = buildCodeAvatar({ restPose: aPose() });
    new PoseRetarget(avatar.root, avatar.bones).apply(REST_ROOT_POSITION, identityPose());
    expectJointsAt(avatar, canonicalPositions(identityPose(), REST_ROOT_POSITION), 1);
  });

  it('must scale the hips position by avatar hips height over canonical hips height', () => {
    const avatar = buildCodeAvatar({ scale: 0.8 });
    const retarget = new PoseRetarget(avatar.root, avatar.bones);
    expect(retarget.hipsHeight).toBeCloseTo(0.8, 6);
    expect(retarget.scale).toBeCloseTo(0.8 / REST_ROOT_POSITION[1], 6);
    retarget.apply([0.2, 0.9, -0.1], identityPose());
    const hips = positionInRoot(avatar, 'hips');
    expect(hips.x).toBeCloseTo(0.16, 6);
    expect(hips.y).toBeCloseTo(0.72, 6);
    expect(hips.z).toBeCloseTo(-0.08, 6);
  });

  it('must place the hips in root space through an armature with its own scale and rotation', () => {
    // FBX-style: the bones hang under an "Armature" node rotated −90° about x and scaled to cm.
    const avatar = buildCodeAvatar();
    const armature = new Object3D();
    armature.name = 'Armature';
    armature.quaternion.setFromAxisAngle(new Vector3(1, 0, 0), -Math.PI / 2);
    armature.scale.setScalar(0.01);
    const hips = avatar.bones.hips!;
    avatar.root.remove(hips);
    armature.add(hips);
    avatar.root.add(armature);
    // Re-express the hips rest transform inside the armature, so the rest pose is unchanged.
    hips.position.set(0, 1, 0).applyQuaternion(armature.quaternion.clone().invert()).divideScalar(0.01);
    hips.quaternion.copy(armature.quaternion.clone().invert());
    hips.traverse((node) => {
      if (node !== hips) node.position.divideScalar(0.01); // the whole rig is in centimetres
    });
    avatar.root.position.set(3, 0, -2); // the root's own placement must not matter
    const pose = elbowPose();
    new PoseRetarget(avatar.root, avatar.bones).apply(ROOT, pose);
    expectJointsAt(avatar, canonicalPositions(pose, ROOT), 1);
  });

  it('must leave bones without a canonical counterpart in their rest pose', () => {
    const avatar = buildCodeAvatar({ restPose: aPose() });
    const finger = new Object3D();
    finger.name = 'LeftHandIndex1';
    finger.position.set(0.1, 0, 0);
    finger.quaternion.setFromAxisAngle(new Vector3(0, 0, 1), -0.3); // relaxed curl
    avatar.bones.leftHand!.add(finger);
    const curl = finger.quaternion.clone();
    new PoseRetarget(avatar.root, avatar.bones).apply(ROOT, elbowPose());
    expect(finger.quaternion.equals(curl)).toBe(true);
  });

  it('must give bones below a missing optional bone the canonical world rotation', () => {
    const avatar = buildCodeAvatar({ without: ['upperChest', 'leftShoulder'], twistedFrames: true });
    const restWorld = (bone: CanonicalBoneName): Quaternion => avatar.bones[bone]!.getWorldQuaternion(new Quaternion());
    const neckRest = restWorld('neck');
    const pose = elbowPose();
    setBoneRotation(pose, 'upperChest', [0, 0, 1], 12);
    new PoseRetarget(avatar.root, avatar.bones).apply(ROOT, pose);
    const world = new Float64Array(BONE_COUNT * 4);
    forwardKinematics(pose, ROOT, REST_OFFSETS, new Float64Array(BONE_COUNT * 3), world);
    const expected = new Quaternion().fromArray(world, BONE_INDEX.neck * 4).multiply(neckRest);
    avatar.root.updateMatrixWorld(true);
    expect(Math.abs(restWorld('neck').dot(expected))).toBeCloseTo(1, 6);
  });

  it('must not modify its inputs', () => {
    const avatar = buildCodeAvatar({ restPose: aPose() });
    const pose = elbowPose();
    const poseCopy = pose.slice();
    const root = ROOT.slice();
    new PoseRetarget(avatar.root, avatar.bones).apply(root, pose);
    expect(pose).toEqual(poseCopy);
    expect(root).toEqual(ROOT);
  });

  it('must restore the rest pose', () => {
    const avatar = buildCodeAvatar({ restPose: aPose(), twistedFrames: true });
    const rest = CANONICAL_BONES.map((bone) => avatar.bones[bone]!.quaternion.clone());
    const retarget = new PoseRetarget(avatar.root, avatar.bones);
    retarget.apply(ROOT, elbowPose());
    retarget.restore();
    CANONICAL_BONES.forEach((bone, b) => expect(avatar.bones[bone]!.quaternion.equals(rest[b]), bone).toBe(true));
  });

  it('must refuse bones outside the avatar root', () => {
    const avatar = buildCodeAvatar();
    expect(() => new PoseRetarget(new Group(), avatar.bones)).toThrow(/not a descendant/);
  });
});
