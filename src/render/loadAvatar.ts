import { Group, LoadingManager, type Object3D, type SkinnedMesh } from 'three';
import { type GLTF, GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { type VRM, VRMLoaderPlugin, VRMUtils } from '@pixiv/three-vrm';
import { CANONICAL_BONES, type CanonicalBoneName } from '../skeleton/canonicalSkeleton';
import { AvatarError } from './avatarError';
import { type AvatarBoneMapName, detectBoneMap, REQUIRED_HUMANOID_BONES } from './avatarBoneMaps';
import { checkAvatarSize, detectAvatarContainer } from './avatarFormat';
import { avatarLabel, bodyPartsInWords, describeDownloadFailure, describeGltfReadFailure } from './avatarMessages';
import { PoseRetarget, type RetargetBones } from './retarget';
import { validateGltf } from './validateGltf';

/** Where an avatar comes from: a URL (relative URLs resolve against the page), a picked File, or bytes. */
export type AvatarSource = string | URL | Blob | ArrayBuffer;

/** What kind of rig an avatar turned out to have. */
export type AvatarKind = 'vrm0' | 'vrm1' | AvatarBoneMapName;

export interface LoadAvatarOptions {
  /** File name for format detection and messages when `source` is an ArrayBuffer or unnamed Blob. */
  fileName?: string;
  /** Cancels a URL download. */
  signal?: AbortSignal;
  /**
   * The download of `source` (a URL), already started with fetch (the page starts it before
   * the scene exists); used instead of a new fetch.
   */
  response?: Promise<Response>;
}

/** A loaded avatar, bound to the canonical skeleton. */
export interface Avatar {
  /** Add this to the scene. It faces +z, feet at y = 0 (as authored), metres. */
  readonly object: Group;
  readonly kind: AvatarKind;
  /** Hips height in the rest pose, metres above the avatar's origin. */
  readonly hipsHeight: number;
  /**
   * Poses the avatar with a canonical pose. Allocation-free.
   *
   * @param rootPosition [3] canonical hips position, metres (PoseMessage.rootPosition).
   * @param rotations [B×4] canonical local rotations x,y,z,w (PoseMessage.rotations).
   */
  applyPose(rootPosition: ArrayLike<number>, rotations: ArrayLike<number>): void;
  /** Advances time-based parts (VRM spring bones, expressions); a no-op for plain glTF. Seconds. */
  update(deltaSeconds: number): void;
  /** Removes the avatar from its parent and frees its GPU resources. */
  dispose(): void;
}

/**
 * Loads an avatar: .vrm (VRM 0.x or 1.0, through its normalized humanoid bones; VRM 0.x is
 * turned to face +z) or a .glb/.gltf humanoid named like the hoten, Mixamo or Ready Player Me
 * rigs (see avatarBoneMaps.ts).
 *
 * @throws AvatarError with code LOAD_FAILED, NOT_HUMANOID, UNSUPPORTED_FORMAT or TOO_LARGE.
 */
export async function loadAvatar(source: AvatarSource, options: LoadAvatarOptions = {}): Promise<Avatar> {
  const { bytes, fileName, resourcePath } = await readSource(source, options);
  const container = detectAvatarContainer(bytes, fileName);
  // GLTFLoader trusts the file: a node graph with a cycle, a huge declared count or a URI in a
  // picked file would make it recurse, allocate or fetch; the checks refuse those first.
  validateGltf(bytes, container, { what: describe(fileName), selfContained: resourcePath === '' });
  // GLTFLoader logs a texture it cannot load and carries on without it; the manager hears of it.
  const failedUrls: string[] = [];
  const manager = new LoadingManager();
  manager.onError = (url) => failedUrls.push(url);
  const loader = new GLTFLoader(manager);
  loader.register((parser) => new VRMLoaderPlugin(parser));
  let gltf: GLTF;
  try {
    gltf = await loader.parseAsync(container === 'glb' ? bytes : new TextDecoder().decode(bytes), resourcePath);
  } catch (error) {
    throw new AvatarError('LOAD_FAILED', describeGltfReadFailure(describe(fileName), error), { cause: error });
  }
  const vrm = gltf.userData.vrm as VRM | undefined;
  if (failedUrls.length > 0) {
    VRMUtils.deepDispose(gltf.scene);
    // Images inside the file are handed to the image loader as blob: (or data:) URLs.
    const external = failedUrls.filter((url) => !url.startsWith('blob:') && !url.startsWith('data:'));
    if (external.length === 0) throw new AvatarError('LOAD_FAILED', `Could not decode ${failedUrls.length === 1 ? 'an image' : `${failedUrls.length} images`} inside ${describe(fileName)}. Export it again with PNG or JPEG textures.`);
    const shown = external.slice(0, 3).map((url) => `"${url.slice(0, 120)}"`).join(', ');
    throw new AvatarError('LOAD_FAILED', `Could not load ${external.length === 1 ? 'a file' : `${external.length} files`} that ${describe(fileName)} refers to (${shown}). Put them next to it, or export it as .glb with textures inside.`);
  }
  try {
    const avatar = vrm === undefined ? bindGltf(gltf) : bindVrm(vrm);
    requireFiniteRestPose(avatar.object, describe(fileName));
    return avatar;
  } catch (error) {
    VRMUtils.deepDispose(gltf.scene);
    if (error instanceof AvatarError) throw error;
    throw new AvatarError('LOAD_FAILED', `Could not set up the skeleton of ${describe(fileName)}: ${errorMessage(error)}. Export it again as glTF 2.0 or VRM with a humanoid skeleton.`, { cause: error });
  }
}

/**
 * Every node's rest world matrix must be finite: transforms can be finite one by one (a
 * rotation of 1e308, a scale of 1e200 under another) and still overflow when composed, and a
 * non-finite matrix makes every pose of the avatar NaN.
 */
function requireFiniteRestPose(root: Object3D, what: string): void {
  root.updateMatrixWorld(true);
  let overflowing: Object3D | undefined;
  root.traverse((node) => {
    if (overflowing === undefined && !node.matrixWorld.elements.every(Number.isFinite)) overflowing = node;
  });
  if (overflowing !== undefined) {
    throw new AvatarError('LOAD_FAILED', `Could not place node "${overflowing.name}" of ${what}: its transforms (translation, rotation, scale) multiply to numbers beyond floating point. Fix the node's transform and export it again.`);
  }
}

async function readSource(source: AvatarSource, options: LoadAvatarOptions): Promise<{ bytes: ArrayBuffer; fileName: string; resourcePath: string }> {
  if (source instanceof ArrayBuffer) {
    checkAvatarSize(source.byteLength, describe(options.fileName ?? ''));
    return { bytes: source, fileName: options.fileName ?? '', resourcePath: '' };
  }
  if (typeof Blob !== 'undefined' && source instanceof Blob) {
    const fileName = options.fileName ?? ('name' in source && typeof source.name === 'string' ? source.name : '');
    checkAvatarSize(source.size, describe(fileName));
    return { bytes: await source.arrayBuffer(), fileName, resourcePath: '' };
  }
  let url: URL;
  try {
    url = new URL(String(source), typeof location === 'undefined' ? undefined : location.href);
  } catch (error) {
    throw new AvatarError('LOAD_FAILED', `"${String(source)}" is not a valid avatar URL: ${errorMessage(error)}. Give a full or page-relative address.`, { cause: error });
  }
  let response: Response;
  try {
    response = await (options.response ?? fetch(url, { signal: options.signal }));
  } catch (error) {
    throw new AvatarError('LOAD_FAILED', describeDownloadFailure(url, typeof location === 'undefined' ? null : location.href, error), { cause: error });
  }
  if (!response.ok) {
    throw new AvatarError('LOAD_FAILED', `Could not download the avatar from ${url.href}: HTTP ${response.status} ${response.statusText}. Check the address.`);
  }
  const declared = Number(response.headers.get('content-length') ?? '0');
  const fileName = options.fileName ?? url.pathname;
  checkAvatarSize(declared, describe(fileName));
  const bytes = await response.arrayBuffer();
  checkAvatarSize(bytes.byteLength, describe(fileName));
  // External .gltf buffers and textures resolve next to the file.
  return { bytes, fileName, resourcePath: new URL('.', url).href };
}

/** Binds a VRM through its normalized humanoid (identity rest rotations, T-pose). */
function bindVrm(vrm: VRM): Avatar {
  const isVrm0 = vrm.meta.metaVersion === '0';
  VRMUtils.removeUnnecessaryVertices(vrm.scene);
  VRMUtils.combineSkeletons(vrm.scene);
  // VRM 0.x models face −z; the canonical space faces +z.
  VRMUtils.rotateVRM0(vrm);
  const object = new Group();
  object.name = 'avatar';
  object.add(vrm.scene);
  const bones: Partial<Record<CanonicalBoneName, Object3D>> = {};
  for (const name of CANONICAL_BONES) {
    const node = vrm.humanoid.getNormalizedBoneNode(name);
    if (node !== null) bones[name] = node;
  }
  requireCoreBones(bones, 'VRM');
  // The humanoid copies each pose onto the model's own bones and places the hips through their
  // parent: a bone the extension names outside the scene has none, and every pose would throw.
  for (const [name, bone] of Object.entries(vrm.humanoid.humanBones)) {
    if (bone !== undefined && !isInside(bone.node, vrm.scene)) {
      throw new AvatarError('NOT_HUMANOID', `The VRM humanoid's ${name} bone (node "${bone.node.name}") is not part of the model's scene. Fix the humanoid bone assignment and export again.`);
    }
  }
  prepareMeshes(vrm.scene);
  const retarget = new PoseRetarget(object, bones);
  return {
    object,
    kind: isVrm0 ? 'vrm0' : 'vrm1',
    hipsHeight: retarget.hipsHeight,
    applyPose(rootPosition, rotations) {
      retarget.apply(rootPosition, rotations);
      // Copies the normalized pose onto the model's own bones.
      vrm.humanoid.update();
    },
    update(deltaSeconds) {
      vrm.update(deltaSeconds);
    },
    dispose() {
      object.removeFromParent();
      VRMUtils.deepDispose(vrm.scene);
    },
  };
}

/** Binds a plain glTF humanoid through the bone maps. */
function bindGltf(gltf: GLTF): Avatar {
  const names: string[] = [];
  gltf.scene.traverse((node) => {
    if (node.name !== '') names.push(node.name);
  });
  const binding = detectBoneMap(names);
  const object = new Group();
  object.name = 'avatar';
  object.add(gltf.scene);
  const bones: Partial<Record<CanonicalBoneName, Object3D>> = {};
  for (const name of CANONICAL_BONES) {
    const nodeName = binding.nodeNames[name];
    const node = nodeName === undefined ? undefined : gltf.scene.getObjectByName(nodeName);
    if (node !== undefined) bones[name] = node;
  }
  prepareMeshes(gltf.scene);
  const retarget = new PoseRetarget(object, bones as RetargetBones);
  return {
    object,
    kind: binding.map,
    hipsHeight: retarget.hipsHeight,
    applyPose(rootPosition, rotations) {
      retarget.apply(rootPosition, rotations);
    },
    update() {
      // Plain glTF has nothing that advances with time.
    },
    dispose() {
      object.removeFromParent();
      VRMUtils.deepDispose(gltf.scene);
    },
  };
}

function requireCoreBones(bones: Partial<Record<CanonicalBoneName, Object3D>>, what: string): void {
  const missing = REQUIRED_HUMANOID_BONES.filter((name) => bones[name] === undefined);
  if (missing.length > 0) {
    throw new AvatarError('NOT_HUMANOID', `The ${what} humanoid has no bone for ${bodyPartsInWords(missing, (bone) => `${bone} bone`)}. Fix the humanoid bone assignment (e.g. in UniVRM or the VRM Add-on for Blender) and export again.`);
  }
}

/**
 * Skinned meshes move far from their rest bounds when posed, so culling them by the rest
 * bounding sphere would make limbs vanish at the screen edge; every mesh casts a shadow.
 */
function prepareMeshes(root: Object3D): void {
  root.traverse((node) => {
    if ((node as SkinnedMesh).isSkinnedMesh) node.frustumCulled = false;
    if ((node as SkinnedMesh).isMesh) node.castShadow = true;
  });
}

function isInside(node: Object3D, root: Object3D): boolean {
  for (let current: Object3D | null = node; current !== null; current = current.parent) if (current === root) return true;
  return false;
}

function describe(fileName: string): string {
  return avatarLabel(fileName);
}

function errorMessage(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}
