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
import { editGlbJson, humanoidGlb, nonHumanoidGlb, splitGlb } from './fixtures/humanoidGlb';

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
  /** What the server sends for /model.gltf. */
  let missingGltf = '';
  let base: string;
  beforeAll(async () => {
    server = createServer((request, response) => {
      if (request.url === '/avatar.glb') {
        response.writeHead(200, { 'content-type': 'model/gltf-binary', 'content-length': avatarFile.byteLength });
        response.end(avatarFile);
      } else if (request.url === '/model.gltf') {
        response.writeHead(200, { 'content-type': 'model/gltf+json' });
        response.end(missingGltf);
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

  it('must move a VRoid-style model (VRM 0.x facing −z, A-pose rest, rolled bones) and a Mixamo rig like the mannequin through a motion', async () => {
    const vroid = buildCodeAvatar({ restPose: aPose(), twistedFrames: true, scale: 0.9, names: (bone) => `J_Bip_${bone}` });
    const mixamoRig = buildCodeAvatar({ restPose: aPose(), twistedFrames: true, scale: 1.05, names: (bone) => `mixamorig:${MIXAMO_BONE_MAP[bone]}` });
    const models = [
      { avatar: await loadAvatar(await humanoidGlb(vroid, { vrm: 'vrm0', nodeName: (bone) => `J_Bip_${bone}` }), { fileName: 'vroid.vrm' }), node: (bone: CanonicalBoneName) => `J_Bip_${bone}`, scale: 0.9 },
      { avatar: await loadAvatar(await humanoidGlb(mixamoRig), { fileName: 'mixamo.glb' }), node: (bone: CanonicalBoneName) => `mixamorig${MIXAMO_BONE_MAP[bone]}`, scale: 1.05 },
    ];
    expect(models.map((model) => model.avatar.kind)).toEqual(['vrm0', 'mixamo']);
    // A motion: every chain bending through a range, as a sequence of canonical poses.
    for (let step = 0; step <= 10; step++) {
      const a = step / 10;
      const pose = identityPose();
      setBoneRotation(pose, 'leftUpperArm', [0, 0, 1], -70 + 140 * a);
      setBoneRotation(pose, 'leftLowerArm', [0, 1, 0], -100 * a);
      setBoneRotation(pose, 'rightUpperArm', [1, 0, 0], 60 * a - 30);
      setBoneRotation(pose, 'rightLowerArm', [0, 1, 0], 80 * a);
      setBoneRotation(pose, 'spine', [0, 1, 0], 20 * a);
      setBoneRotation(pose, 'leftUpperLeg', [1, 0, 0], -50 * a);
      setBoneRotation(pose, 'leftLowerLeg', [1, 0, 0], 70 * a);
      setBoneRotation(pose, 'hips', [0, 1, 0], 40 * a - 20);
      for (const { avatar, node, scale } of models) {
        avatar.applyPose(ROOT, pose);
        for (const bone of ['leftHand', 'rightHand', 'leftLowerArm', 'rightLowerArm', 'leftFoot', 'head'] as const) {
          // Each model moves at its own size.
          const want = canonicalJoint(pose, bone).multiplyScalar(scale);
          expect(jointInAvatar(avatar, node(bone)).distanceTo(want), `${avatar.kind} ${bone} at step ${step}`).toBeLessThan(0.001 * scale);
        }
      }
    }
    for (const { avatar } of models) avatar.dispose();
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

  type GltfJson = Record<string, any>;
  /** The default avatar with its JSON changed. */
  const editedAvatar = (edit: (json: GltfJson) => string | void): ArrayBuffer => editGlbJson(avatarBytes(), edit as (json: Record<string, unknown>) => string | void);

  it('must refuse a node graph with a cycle or a node that is its own child with LOAD_FAILED, before three.js recurses on it', async () => {
    const ownChild = await expectCode('LOAD_FAILED', editedAvatar((json) => void json.nodes[1].children.push(1)), { fileName: 'loop.glb' });
    expect(ownChild.message).toMatch(/node 1 lists itself as its own child/);
    // The hips (0) become the child of the right toes (21), at the end of the right leg.
    const cycle = await expectCode('LOAD_FAILED', editedAvatar((json) => void (json.nodes[21].children = [0])), { fileName: 'loop.glb' });
    expect(cycle.message).toMatch(/node 0 is its own ancestor \(0 → 18 → 19 → 20 → 21 → 0, parent to child\); the node hierarchy must be a tree/);
    const twoParents = await expectCode('LOAD_FAILED', editedAvatar((json) => void (json.nodes[5].children = [2])), { fileName: 'twice.glb' });
    expect(twoParents.message).toMatch(/node 2 is a child of both node 1 and node 5; each node may have one parent/);
  });

  it('must refuse a hierarchy deeper than 128 levels and more than 4096 nodes with LOAD_FAILED', async () => {
    const chain = editedAvatar((json) => {
      const first = json.nodes.length;
      for (let i = 0; i < 200; i++) json.nodes.push(i < 199 ? { children: [first + i + 1] } : {});
      json.nodes[0].children.push(first);
    });
    expect((await expectCode('LOAD_FAILED', chain, { fileName: 'deep.glb' })).message).toMatch(/levels below its root, deeper than the 128/);
    const wide = editedAvatar((json) => void json.nodes.push(...Array.from({ length: 4096 }, () => ({}))));
    expect((await expectCode('LOAD_FAILED', wide, { fileName: 'wide.glb' })).message).toMatch(/has 4119 nodes, more than the 4096/);
  });

  it('must refuse declared lengths and counts beyond the bytes that hold them with LOAD_FAILED, without allocating them', async () => {
    const before = process.memoryUsage().arrayBuffers;
    const zeroFilled = editedAvatar((json) => {
      delete json.accessors[0].bufferView;
      json.accessors[0].count = 2 ** 26; // 2^26 VEC3 floats: 768 MiB if allocated
    });
    expect((await expectCode('LOAD_FAILED', zeroFilled, { fileName: 'huge.glb' })).message).toMatch(/accessor 0 declares 67108864 elements without data/);
    const counted = editedAvatar((json) => void (json.accessors[0].count = 2 ** 28));
    expect((await expectCode('LOAD_FAILED', counted, { fileName: 'huge.glb' })).message).toMatch(/accessor 0 needs \d+ bytes for 268435456 elements, but its bufferView holds \d+/);
    const buffer = editedAvatar((json) => void (json.buffers[0].byteLength = 2 ** 40));
    expect((await expectCode('LOAD_FAILED', buffer, { fileName: 'huge.glb' })).message).toMatch(/buffer 0 declares 1099511627776 bytes, but the binary chunk holds 292400/);
    const view = editedAvatar((json) => void (json.bufferViews[0].byteOffset = 0xfffffff0));
    expect((await expectCode('LOAD_FAILED', view, { fileName: 'huge.glb' })).message).toMatch(/bufferView 0 \(bytes 4294967280–\d+\) runs past the end of its 292400-byte buffer/);
    expect(process.memoryUsage().arrayBuffers - before).toBeLessThan(32 * 1024 * 1024);
  });

  it('must refuse images and buffers that point outside a picked file with LOAD_FAILED, fetching nothing', async () => {
    const withImage = (uri: string) =>
      editedAvatar((json) => {
        json.images = [{ uri }];
        json.textures = [{ source: 0 }];
        json.materials[0].pbrMetallicRoughness = { baseColorTexture: { index: 0 } };
      });
    const missing = await expectCode('LOAD_FAILED', new File([withImage('missing.png')], 'dropped.glb'));
    expect(missing.message).toMatch(/image 0 refers to the file "missing\.png", which is not inside this file/);
    await expectCode('LOAD_FAILED', withImage(`${base}/avatar.glb`), { fileName: 'tracker.glb' });
    const buffer = editedAvatar((json) => {
      json.buffers.push({ uri: 'nothing.bin', byteLength: 16 });
      json.bufferViews[0].buffer = 1;
    });
    expect((await expectCode('LOAD_FAILED', buffer, { fileName: 'split.glb' })).message).toMatch(/buffer 1 refers to the file "nothing\.bin"/);
  });

  it('must refuse skins and scenes that name nodes the file does not have with LOAD_FAILED', async () => {
    const skin = editedAvatar((json) => void (json.skins[0].joints[3] = 999));
    expect((await expectCode('LOAD_FAILED', skin, { fileName: 'skin.glb' })).message).toMatch(/skin 0\.joints\[3\] refers to node 999, which does not exist \(the file has 23\)/);
    const scene = editedAvatar((json) => void (json.scenes[0].nodes = [0, 5]));
    expect((await expectCode('LOAD_FAILED', scene, { fileName: 'scene.glb' })).message).toMatch(/scene 0\.nodes\[1\] is node 5, a child of node \d+, not a root/);
  });

  it('must refuse transforms that are not finite, or overflow when composed, with LOAD_FAILED', async () => {
    const infinite = editedAvatar((json) => {
      json.nodes[0].translation = [0.5, 1, 0];
      return JSON.stringify(json).replace('[0.5,1,0]', '[1e400,1,0]');
    });
    expect((await expectCode('LOAD_FAILED', infinite, { fileName: 'far.glb' })).message).toMatch(/node 0\.translation is not 3 finite numbers/);
    const overflowing = editedAvatar((json) => void (json.nodes[1].rotation = [1e308, 0, 0, 0]));
    expect((await expectCode('LOAD_FAILED', overflowing, { fileName: 'far.glb' })).message).toMatch(/Could not place node "spine" of "far\.glb": its transforms .* multiply to numbers beyond floating point/);
  });

  it('must refuse a VRM whose humanoid names a bone outside its scene with NOT_HUMANOID', async () => {
    const rig = buildCodeAvatar({ names: (bone) => `vrm_${bone}` });
    const vrm = await humanoidGlb(rig, { vrm: 'vrm1', nodeName: (bone) => `vrm_${bone}` });
    // The hips' node is moved out of the tree: a new node no scene lists takes its place in the humanoid.
    const orphaned = editGlbJson(vrm, (json: GltfJson) => {
      json.nodes.push({ name: 'loose' });
      json.extensions.VRMC_vrm.humanoid.humanBones.leftEye = { node: json.nodes.length - 1 };
    });
    expect((await expectCode('NOT_HUMANOID', orphaned, { fileName: 'loose.vrm' })).message).toMatch(/leftEye bone \(node "loose"\) is not part of the model's scene/);
  });

  it('must report a .gltf next to a missing buffer with LOAD_FAILED', async () => {
    const { json } = splitGlb(avatarBytes());
    const buffers = json.buffers as Array<Record<string, unknown>>;
    buffers[0].uri = 'avatar-missing.bin';
    missingGltf = JSON.stringify(json);
    const error = await expectCode('LOAD_FAILED', `${base}/model.gltf`);
    expect(error.message).toBe('Could not load the file "avatar-missing.bin" that "model.gltf" keeps its mesh data in. Put it next to "model.gltf" (same folder, same name), or export the model as .glb, which holds everything in one file.');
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
