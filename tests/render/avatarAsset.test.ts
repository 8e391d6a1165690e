import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { Box3, Matrix4, type Object3D, type SkinnedMesh, Vector3 } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadAvatar } from '../../src/render/loadAvatar';
import { restJoint } from '../../src/render/mannequinParts';
import { BONE_PARENT, CANONICAL_BONES, REST_OFFSETS, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import { AVATAR_PATH, buildAvatarGlb } from '../../tools/build-avatar';
import { identityPose, setBoneRotation } from './fixtures/codeAvatar';

const file = readFileSync(resolve(__dirname, '../..', AVATAR_PATH));
const bytes = (): ArrayBuffer => file.buffer.slice(file.byteOffset, file.byteOffset + file.byteLength) as ArrayBuffer;

let scene: Object3D;
let meshes: SkinnedMesh[];

beforeAll(async () => {
  const gltf = await new GLTFLoader().parseAsync(bytes(), '');
  scene = gltf.scene;
  meshes = [];
  scene.traverse((node) => {
    if ((node as SkinnedMesh).isSkinnedMesh) meshes.push(node as SkinnedMesh);
  });
});

/** Skinned (posed) bounds of every mesh under `root`. */
function skinnedBounds(root: Object3D): Box3 {
  root.updateMatrixWorld(true);
  const box = new Box3();
  const vertex = new Vector3();
  root.traverse((node) => {
    const mesh = node as SkinnedMesh;
    if (!mesh.isSkinnedMesh) return;
    mesh.skeleton.update();
    const count = mesh.geometry.getAttribute('position').count;
    for (let i = 0; i < count; i++) box.expandByPoint(mesh.getVertexPosition(i, vertex).applyMatrix4(mesh.matrixWorld));
  });
  return box;
}

describe('public/avatar.glb', () => {
  it('must be what tools/build-avatar.ts builds, byte for byte (deterministic and up to date)', async () => {
    const rebuilt = await buildAvatarGlb();
    expect(Buffer.from(rebuilt).equals(file)).toBe(true);
  });

  it('must stay under 300 KB', () => {
    expect(file.byteLength).toBeLessThan(300 * 1024);
  });

  it('must name one node per canonical bone, parented as BONE_PARENT, at REST_OFFSETS with identity rotations', () => {
    CANONICAL_BONES.forEach((name, b) => {
      const node = scene.getObjectByName(name);
      expect(node, name).toBeDefined();
      const parent = BONE_PARENT[b];
      if (parent < 0) {
        expect(node!.position.toArray()).toEqual([...REST_ROOT_POSITION]);
      } else {
        expect(node!.parent?.name, name).toBe(CANONICAL_BONES[parent]);
        const expected = [REST_OFFSETS[b * 3], REST_OFFSETS[b * 3 + 1], REST_OFFSETS[b * 3 + 2]];
        node!.position.toArray().forEach((value, axis) => expect(value).toBeCloseTo(expected[axis], 6));
      }
      expect(node!.quaternion.toArray()).toEqual([0, 0, 0, 1]);
    });
  });

  it('must skin every mesh to the canonical bones with inverse bind matrices of the rest pose', () => {
    expect(meshes.length).toBeGreaterThanOrEqual(1);
    expect(meshes.length).toBeLessThanOrEqual(2); // body and joints: one per material
    for (const mesh of meshes) {
      expect(mesh.skeleton.bones.map((bone) => bone.name)).toEqual([...CANONICAL_BONES]);
      mesh.skeleton.boneInverses.forEach((inverse, b) => {
        const [x, y, z] = restJoint(CANONICAL_BONES[b]);
        const expected = new Matrix4().makeTranslation(-x, -y, -z);
        inverse.elements.forEach((value, i) => expect(value).toBeCloseTo(expected.elements[i], 6));
      });
    }
  });

  it('must bind every vertex to at most four bones with weights summing to one', () => {
    let vertices = 0;
    for (const mesh of meshes) {
      const weights = mesh.geometry.getAttribute('skinWeight');
      vertices += weights.count;
      for (let i = 0; i < weights.count; i++) {
        const sum = weights.getX(i) + weights.getY(i) + weights.getZ(i) + weights.getW(i);
        expect(Math.abs(sum - 1)).toBeLessThan(1e-6);
      }
    }
    // Enough for smooth limbs, few enough for the size budget.
    expect(vertices).toBeGreaterThan(4000);
    expect(vertices).toBeLessThan(8000);
  });

  it('must stand about 1.75 m tall with the feet on the floor, facing +z', () => {
    const box = skinnedBounds(scene);
    expect(box.max.y - box.min.y).toBeGreaterThan(1.74);
    expect(box.max.y - box.min.y).toBeLessThan(1.78);
    expect(Math.abs(box.min.y)).toBeLessThan(0.002);
    // Toes forward: the mesh reaches further towards +z than towards −z.
    expect(box.max.z).toBeGreaterThan(0.19);
    expect(box.min.z).toBeGreaterThan(-0.13);
    // T-pose arm span: finger tip to finger tip.
    expect(box.max.x).toBeCloseTo(0.89, 2);
    expect(box.min.x).toBeCloseTo(-0.89, 2);
  });

  it('must follow its skeleton: with the arms lowered no vertex stays out at T-pose width', async () => {
    const avatar = await loadAvatar(bytes(), { fileName: 'avatar.glb' });
    const pose = identityPose();
    setBoneRotation(pose, 'leftUpperArm', [0, 0, 1], -80);
    setBoneRotation(pose, 'rightUpperArm', [0, 0, 1], 80);
    avatar.applyPose(REST_ROOT_POSITION, pose);
    const box = skinnedBounds(avatar.object);
    expect(box.max.x).toBeLessThan(0.33);
    expect(box.min.x).toBeGreaterThan(-0.33);
    expect(Math.abs(box.min.y)).toBeLessThan(0.002); // the legs did not move
    avatar.dispose();
  });
});
