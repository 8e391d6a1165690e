/**
 * Builds public/avatar.glb, the default skinned mannequin: `npm run build:avatar`.
 *
 * The mesh comes from src/render/mannequinParts.ts (shapes) and mannequinMesh.ts (triangles,
 * normals, weights); this file only packs it as glTF: one node per canonical bone named as in
 * CANONICAL_BONES, parented by BONE_PARENT, translated by REST_OFFSETS (hips at
 * REST_ROOT_POSITION), all rest rotations identity (T-pose, metres, +z forward). The output is
 * deterministic: the same sources give the same bytes.
 */
import { writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { Accessor, Document, NodeIO, type Node as GltfNode } from '@gltf-transform/core';
import { BONE_COUNT, BONE_PARENT, CANONICAL_BONES, REST_OFFSETS, REST_ROOT_POSITION } from '../src/skeleton/canonicalSkeleton';
import { buildMannequinMesh } from '../src/render/mannequinMesh';
import { REST_JOINT_POSITIONS } from '../src/skeleton/restPose';

/** Where the built avatar goes, relative to the repository root. */
export const AVATAR_PATH = 'public/avatar.glb';

/** Linear-light base colours (glTF factors are linear): warm light wood and a darker wood. */
const BODY_COLOR: [number, number, number, number] = [0.62, 0.45, 0.3, 1];
const JOINT_COLOR: [number, number, number, number] = [0.2, 0.11, 0.06, 1];

/** Builds the default avatar as a GLB. Deterministic. */
export async function buildAvatarGlb(): Promise<Uint8Array> {
  const document = new Document();
  document.getRoot().getAsset().generator = 'hoten tools/build-avatar.ts';
  const buffer = document.createBuffer('avatar');

  const bones: GltfNode[] = [];
  for (let b = 0; b < BONE_COUNT; b++) {
    const parent = BONE_PARENT[b];
    const translation: [number, number, number] =
      parent < 0 ? [REST_ROOT_POSITION[0], REST_ROOT_POSITION[1], REST_ROOT_POSITION[2]] : [REST_OFFSETS[b * 3], REST_OFFSETS[b * 3 + 1], REST_OFFSETS[b * 3 + 2]];
    const node = document.createNode(CANONICAL_BONES[b]).setTranslation(translation);
    if (parent >= 0) bones[parent].addChild(node);
    bones.push(node);
  }

  // Inverse bind matrices [B×16], column-major: every rest rotation is the identity, so each is
  // a pure translation by minus the joint's rest world position.
  const inverseBind = new Float32Array(BONE_COUNT * 16);
  CANONICAL_BONES.forEach((_, b) => {
    const [x, y, z] = REST_JOINT_POSITIONS.subarray(b * 3, b * 3 + 3);
    inverseBind.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -x, -y, -z, 1], b * 16);
  });
  const skin = document
    .createSkin('mannequin')
    .setSkeleton(bones[0])
    .setInverseBindMatrices(document.createAccessor('inverseBindMatrices').setType(Accessor.Type.MAT4).setArray(inverseBind).setBuffer(buffer));
  for (const node of bones) skin.addJoint(node);

  const materials = {
    body: document.createMaterial('mannequinBody').setBaseColorFactor(BODY_COLOR).setRoughnessFactor(0.55).setMetallicFactor(0),
    joint: document.createMaterial('mannequinJoint').setBaseColorFactor(JOINT_COLOR).setRoughnessFactor(0.4).setMetallicFactor(0),
  };
  const mesh = document.createMesh('mannequin');
  for (const primitive of buildMannequinMesh()) {
    const accessor = (name: string, type: 'VEC3' | 'VEC4' | 'SCALAR', array: Float32Array | Uint8Array | Uint16Array): Accessor =>
      document.createAccessor(`${primitive.material}_${name}`).setType(type).setArray(array).setBuffer(buffer);
    mesh.addPrimitive(
      document
        .createPrimitive()
        .setMaterial(materials[primitive.material])
        .setAttribute('POSITION', accessor('position', 'VEC3', primitive.positions))
        .setAttribute('NORMAL', accessor('normal', 'VEC3', primitive.normals))
        .setAttribute('JOINTS_0', accessor('joints', 'VEC4', primitive.joints))
        .setAttribute('WEIGHTS_0', accessor('weights', 'VEC4', primitive.weights).setNormalized(true))
        .setIndices(accessor('indices', 'SCALAR', primitive.indices)),
    );
  }
  const meshNode = document.createNode('mannequin').setMesh(mesh).setSkin(skin);
  document.createScene('avatar').addChild(bones[0]).addChild(meshNode);
  return new NodeIO().writeBinary(document);
}

async function main(): Promise<void> {
  const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
  const glb = await buildAvatarGlb();
  const out = resolve(root, AVATAR_PATH);
  writeFileSync(out, glb);
  console.log(`wrote ${AVATAR_PATH}: ${glb.byteLength} bytes`);
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  main().catch((error: unknown) => {
    console.error(error);
    process.exitCode = 1;
  });
}
