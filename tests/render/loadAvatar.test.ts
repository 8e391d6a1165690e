import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { resolve } from 'node:path';
import { Group, Matrix4, Vector3 } from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { AvatarError, type AvatarErrorCode } from '../../src/render/avatarError';
import { MIXAMO_BONE_MAP } from '../../src/render/avatarBoneMaps';
import { MAX_AVATAR_BYTES } from '../../src/render/avatarFormat';
import { type Avatar, loadAvatar } from '../../src/render/loadAvatar';
import { BONE_COUNT, BONE_INDEX, type CanonicalBoneName, REST_OFFSETS, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics } from '../../src/skeleton/forwardKinematics';
import { aPose, buildCodeAvatar, identityPose, setBoneRotation } from './fixtures/codeAvatar';
import { humanoidGlb, nonHumanoidGlb } from './fixtures/humanoidGlb';

const avatarFile = readFileSync(resolve(__dirname, '../../public/avatar.glb'));
const avatarBytes = (): ArrayBuffer => avatarFile.buffer.slice(avatarFile.byteOffset, avatarFile.byteOffset + avatarFile.byteLength) as ArrayBuffer;

function elbowPose(): Float32Array {
  const pose = identityPose();
  setBoneRotation(pose, 'leftLowerArm', [0, 1, 0], -90);
  setBoneRotation(pose, 'leftUpperArm', [0, 0, 1], 25);
  setBoneRotation(pose, 'rightLowerLeg', [1, 0, 0], 70);
  setBoneRotation(pose, 'spine', [0, 1, 0], 10);
  return pose;
}
const ROOT = [0.05, 0.97, 0.1];

/** Canonical FK position of a joint, metres. */
function canonicalJoint(pose: Float32Array, bone: CanonicalBoneName): Vector3 {
  const positions = new Float64Array(BONE_COUNT * 3);
  forwardKinematics(pose, ROOT, REST_OFFSETS, positions, new Float64Array(BONE_COUNT * 4));
  return new Vector3().fromArray(positions, BONE_INDEX[bone] * 3);
}

/** A node's position relative to the avatar object, after posing. */
function jointInAvatar(avatar: Avatar, nodeName: string): Vector3 {
  avatar.object.updateMatrixWorld(true);
  const node = avatar.object.getObjectByName(nodeName);
  if (node === undefined) throw new Error(`no node ${nodeName}`);
  return node.getWorldPosition(new Vector3()).applyMatrix4(new Matrix4().copy(avatar.object.matrixWorld).invert());
}

async function loadError(...args: Parameters<typeof loadAvatar>): Promise<AvatarError> {
  try {
    await loadAvatar(...args);
  } catch (error) {
    if (error instanceof AvatarError) return error;
    throw error;
  }
  throw new Error('loadAvatar succeeded');
}

async function expectCode(code: AvatarErrorCode, ...args: Parameters<typeof loadAvatar>): Promise<AvatarError> {
  const error = await loadError(...args);
  expect(error.code).toBe(code);
  expect(error.message.length).toBeGreaterThan(20);
  return error;
}

describe('loadAvatar', () => {
  let server: Server;
  let base: string;
  beforeAll(async () => {
    server = createServer((request, response) => {
      if (request.url === '/avatar.glb') {
        response.writeHead(200, { 'content-type': 'model/gltf-binary', 'content-length': avatarFile.byteLength });
        response.end(avatarFile);
      } else {
        response.writeHead(404).end();
      }
    });
    await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
    base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
  });
  afterAll(async () => {
    await new Promise((done) => server.close(done));
  });

  it('must load the default avatar and pose it like canonical FK', async () => {
    const avatar = await loadAvatar(avatarBytes(), { fileName: 'avatar.glb' });
    expect(avatar.kind).toBe('hoten');
    expect(avatar.hipsHeight).toBeCloseTo(REST_ROOT_POSITION[1], 6);
    const pose = elbowPose();
    avatar.applyPose(ROOT, pose);
    for (const bone of ['leftHand', 'rightFoot', 'head'] as const) {
      expect(jointInAvatar(avatar, bone).distanceTo(canonicalJoint(pose, bone)), bone).toBeLessThan(0.001);
    }
    avatar.dispose();
  });

  it('must load from a URL and from a File', async () => {
    const fromUrl = await loadAvatar(`${base}/avatar.glb`);
    expect(fromUrl.kind).toBe('hoten');
    fromUrl.dispose();
    const fromFile = await loadAvatar(new File([avatarFile], 'mine.glb'));
    expect(fromFile.kind).toBe('hoten');
    fromFile.dispose();
  });

  it('must drive a Mixamo A-pose rig with twisted bone frames through its bone map', async () => {
    const rig = buildCodeAvatar({ restPose: aPose(), twistedFrames: true, scale: 0.95, names: (bone) => `mixamorig:${MIXAMO_BONE_MAP[bone]}` });
    const avatar = await loadAvatar(await humanoidGlb(rig), { fileName: 'character.glb' });
    expect(avatar.kind).toBe('mixamo');
    expect(avatar.hipsHeight).toBeCloseTo(0.95, 5);
    const pose = elbowPose();
    avatar.applyPose(ROOT, pose);
    // three strips ':' from node names.
    const hand = jointInAvatar(avatar, 'mixamorigLeftHand');
    expect(hand.distanceTo(canonicalJoint(pose, 'leftHand').multiplyScalar(0.95))).toBeLessThan(0.001 * 0.95);
    avatar.dispose();
  });

  it('must drive a VRM 1.0 model through its normalized humanoid bones', async () => {
    const rig = buildCodeAvatar({ twistedFrames: true, names: (bone) => `vrm_${bone}` });
    const avatar = await loadAvatar(await humanoidGlb(rig, { vrm: 'vrm1', nodeName: (bone) => `vrm_${bone}` }), { fileName: 'model.vrm' });
    expect(avatar.kind).toBe('vrm1');
    const pose = elbowPose();
    avatar.applyPose(ROOT, pose);
    expect(jointInAvatar(avatar, 'vrm_leftHand').distanceTo(canonicalJoint(pose, 'leftHand'))).toBeLessThan(0.001);
    expect(jointInAvatar(avatar, 'vrm_rightFoot').distanceTo(canonicalJoint(pose, 'rightFoot'))).toBeLessThan(0.001);
    avatar.update(1 / 60);
    avatar.dispose();
  });

  it('must turn a VRM 0.x model (facing −z) to face +z', async () => {
    const rig = buildCodeAvatar({ names: (bone) => `vrm_${bone}` });
    const avatar = await loadAvatar(await humanoidGlb(rig, { vrm: 'vrm0', nodeName: (bone) => `vrm_${bone}` }), { fileName: 'old.vrm' });
    expect(avatar.kind).toBe('vrm0');
    avatar.applyPose(REST_ROOT_POSITION, identityPose());
    // Facing +z, the model's left hand is on +x and its toes point to +z.
    expect(jointInAvatar(avatar, 'vrm_leftHand').x).toBeGreaterThan(0.6);
    expect(jointInAvatar(avatar, 'vrm_leftToes').z).toBeGreaterThan(0.1);
    const pose = elbowPose();
    avatar.applyPose(ROOT, pose);
    expect(jointInAvatar(avatar, 'vrm_leftHand').distanceTo(canonicalJoint(pose, 'leftHand'))).toBeLessThan(0.001);
    avatar.dispose();
  });

  it('must reject a glTF without a humanoid skeleton with NOT_HUMANOID', async () => {
    const error = await expectCode('NOT_HUMANOID', await nonHumanoidGlb(), { fileName: 'cube.glb' });
    expect(error.message).toMatch(/hips/);
  });

  it('must reject other formats with UNSUPPORTED_FORMAT and say what to use', async () => {
    const fbx = new TextEncoder().encode('Kaydara FBX Binary  \0\x1a\0').buffer as ArrayBuffer;
    const unnamed = await expectCode('UNSUPPORTED_FORMAT', fbx);
    expect(unnamed.message).toMatch(/FBX/);
    const named = await expectCode('UNSUPPORTED_FORMAT', fbx, { fileName: 'walk.fbx' });
    expect(named.message).toMatch(/\.vrm, \.glb or \.gltf/);
    await expectCode('UNSUPPORTED_FORMAT', new TextEncoder().encode('v 0 0 0').buffer as ArrayBuffer, { fileName: 'mesh.obj' });
  });

  it('must report damaged files and failed downloads with LOAD_FAILED', async () => {
    await expectCode('LOAD_FAILED', new TextEncoder().encode('not a model at all').buffer as ArrayBuffer, { fileName: 'renamed.glb' });
    const truncated = avatarBytes().slice(0, 4000);
    await expectCode('LOAD_FAILED', truncated, { fileName: 'cut.glb' });
    const missing = await expectCode('LOAD_FAILED', `${base}/missing.vrm`);
    expect(missing.message).toMatch(/404/);
    await expectCode('LOAD_FAILED', 'no-page-to-resolve-against.glb'); // Node has no location.href
  });

  it('must refuse files over the size limit with TOO_LARGE before parsing them', async () => {
    const error = await expectCode('TOO_LARGE', new ArrayBuffer(MAX_AVATAR_BYTES + 1), { fileName: 'huge.vrm' });
    expect(error.message).toMatch(/50 MB/);
  });

  it('must remove itself from the scene on dispose', async () => {
    const avatar = await loadAvatar(avatarBytes(), { fileName: 'avatar.glb' });
    const parent = new Group();
    parent.add(avatar.object);
    avatar.dispose();
    expect(avatar.object.parent).toBeNull();
  });
});
