import { AvatarError } from './avatarError';
import { avatarLabel } from './avatarMessages';

/**
 * Which avatar files we accept and how we tell them apart. Pure: no DOM, no three.js.
 *
 * VRM (0.x and 1.0) is binary glTF with a humanoid extension, so a .vrm file is parsed as GLB;
 * whether it really is VRM is decided after parsing (the VRM plugin finds the extension).
 */

/** Largest avatar file accepted, bytes (50 MiB): a browser tab should not parse more. */
export const MAX_AVATAR_BYTES = 50 * 1024 * 1024;

/** How the bytes are parsed: binary glTF (.glb, .vrm) or glTF JSON (.gltf). */
export type AvatarContainer = 'glb' | 'gltf';

const GLB_MAGIC = 0x46546c67; // 'glTF' little-endian
const ACCEPTED = 'Use a .vrm, .glb or .gltf (glTF 2.0) file.';

/** Lower-case extension of a file name or URL path without query or hash, e.g. 'glb'; '' if none. */
export function fileExtension(name: string): string {
  const path = name.split(/[?#]/, 1)[0];
  const base = path.slice(path.lastIndexOf('/') + 1);
  const dot = base.lastIndexOf('.');
  return dot <= 0 ? '' : base.slice(dot + 1).toLowerCase();
}

/** Rejects files above MAX_AVATAR_BYTES with TOO_LARGE. */
export function checkAvatarSize(byteLength: number, what: string): void {
  if (byteLength > MAX_AVATAR_BYTES) {
    throw new AvatarError(
      'TOO_LARGE',
      `${what} is ${(byteLength / 1048576).toFixed(1)} MB; avatars may be at most ${MAX_AVATAR_BYTES / 1048576} MB. ` +
        'Reduce texture sizes or polygon count (e.g. with gltf-transform resize/simplify) and try again.',
    );
  }
}

/**
 * Decides how to parse an avatar file from its name (if any) and its first bytes.
 *
 * @throws AvatarError UNSUPPORTED_FORMAT for other formats (FBX, OBJ, …) and
 *   LOAD_FAILED when the extension promises binary glTF but the bytes are not.
 */
export function detectAvatarContainer(bytes: ArrayBuffer, fileName = ''): AvatarContainer {
  const extension = fileExtension(fileName);
  const view = new DataView(bytes);
  const isGlb = bytes.byteLength >= 12 && view.getUint32(0, true) === GLB_MAGIC;
  const head = new TextDecoder().decode(new Uint8Array(bytes, 0, Math.min(bytes.byteLength, 64)));
  const looksLikeJson = head.trimStart().startsWith('{');
  // The name without its folders: a URL's path (/avatars/me.txt) is not what the person calls the file.
  const label = fileName === '' ? 'The avatar file' : avatarLabel(fileName);

  if (extension === 'vrm' || extension === 'glb') {
    if (!isGlb) throw new AvatarError('LOAD_FAILED', `${label} is not binary glTF (no "glTF" header): the file is damaged or renamed. Export it again as .glb or .vrm.`);
    return 'glb';
  }
  if (extension === 'gltf') {
    if (!looksLikeJson) throw new AvatarError('LOAD_FAILED', `${label} is not glTF JSON: the file is damaged or renamed. Export it again as .gltf or .glb.`);
    return 'gltf';
  }
  if (extension !== '') {
    const hint = extension === 'fbx' ? ' FBX files can be converted in Blender (File › Import › FBX, then File › Export › glTF 2.0 as .glb).' : '';
    throw new AvatarError('UNSUPPORTED_FORMAT', `${label} is a .${extension} file, which is not supported. ${ACCEPTED}${hint}`);
  }
  if (isGlb) return 'glb';
  if (looksLikeJson) return 'gltf';
  const fbx = head.startsWith('Kaydara FBX Binary') ? ' It looks like FBX; convert it to .glb (e.g. in Blender).' : '';
  throw new AvatarError('UNSUPPORTED_FORMAT', `${label} is neither binary glTF nor glTF JSON.${fbx} ${ACCEPTED}`);
}
