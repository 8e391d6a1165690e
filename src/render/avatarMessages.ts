import type { CanonicalBoneName } from '../skeleton/canonicalSkeleton';
import { blockedPort, describeBlockedPort } from './blockedPort';

/**
 * Wording of avatar loading failures that depends on more than one fact (the address, the
 * page, the loader's own text). Pure: no DOM, no three.js. Every message says what went wrong
 * and what to do, and ends with one full stop.
 */

/** `"me.vrm"` for a file name or URL path (its last part, %-escapes decoded), or "the avatar file" without one. */
export function avatarLabel(fileName: string): string {
  const base = fileName.slice(fileName.lastIndexOf('/') + 1);
  if (base === '') return 'the avatar file';
  let decoded = base;
  try {
    decoded = decodeURIComponent(base);
  } catch {
    // A stray '%' that escapes nothing: the name as written.
  }
  return `"${decoded}"`;
}

/**
 * Why a download failed before any answer (fetch rejected: "Failed to fetch"). A browser
 * gives the page the same error for an unreachable server and for a server on another
 * origin that does not allow the page to read the file (CORS), so for another origin both
 * are named; a port the browser refuses is named as such.
 *
 * @param url the avatar's address.
 * @param pageUrl the page's location.href, or null outside a page.
 */
export function describeDownloadFailure(url: URL, pageUrl: string | null, error: unknown): string {
  const start = `Could not download the avatar from ${url.href}`;
  const port = blockedPort(url);
  if (port !== null) return `${start}: ${lowerFirst(describeBlockedPort(port))} Put the file on a server on another port, or download it and drop it on the page.`;
  const said = withoutFullStop(error instanceof Error ? error.message : String(error));
  const crossOrigin = pageUrl !== null && URL.canParse(pageUrl) && new URL(pageUrl).origin !== url.origin;
  if (!crossOrigin) return `${start} (${said}). Check the address and your connection.`;
  return (
    `${start} (${said}). Either that server cannot be reached, or it does not allow this page to load the file: ` +
    `a file on another server must be sent with CORS headers (Access-Control-Allow-Origin) for the page to read it. ` +
    'Check the address, ask for CORS on that server, or download the file and drop it on the page.'
  );
}

/** Why GLTFLoader could not parse `what`, without the loader's prefix and doubled full stops. */
export function describeGltfReadFailure(what: string, error: unknown): string {
  const said = withoutFullStop((error instanceof Error ? error.message : String(error)).replace(/^THREE\.GLTFLoader:\s*/, ''));
  const buffer = /^Failed to load buffer "(.*)"$/.exec(said);
  if (buffer !== null) {
    return `Could not load the file "${buffer[1].slice(0, 120)}" that ${what} keeps its mesh data in. Put it next to ${what} (same folder, same name), or export the model as .glb, which holds everything in one file.`;
  }
  return `Could not read ${what} as glTF: ${said}. Export it again as glTF 2.0 (.glb keeps textures inside the file).`;
}

/** Body parts in words, for messages about missing humanoid bones. */
const BONE_WORDS: Readonly<Record<CanonicalBoneName, string>> = Object.freeze({
  hips: 'hips',
  spine: 'spine',
  chest: 'chest',
  upperChest: 'upper chest',
  neck: 'neck',
  head: 'head',
  leftShoulder: 'left shoulder',
  leftUpperArm: 'left upper arm',
  leftLowerArm: 'left forearm',
  leftHand: 'left hand',
  rightShoulder: 'right shoulder',
  rightUpperArm: 'right upper arm',
  rightLowerArm: 'right forearm',
  rightHand: 'right hand',
  leftUpperLeg: 'left thigh',
  leftLowerLeg: 'left shin',
  leftFoot: 'left foot',
  leftToes: 'left toes',
  rightUpperLeg: 'right thigh',
  rightLowerLeg: 'right shin',
  rightFoot: 'right foot',
  rightToes: 'right toes',
});

/** "the hips, the left forearm and the right thigh"; each part followed by `name(bone)` in brackets when given. */
export function bodyPartsInWords(bones: readonly CanonicalBoneName[], name?: (bone: CanonicalBoneName) => string): string {
  const parts = bones.map((bone) => `the ${BONE_WORDS[bone]}${name === undefined ? '' : ` (${name(bone)})`}`);
  return parts.length <= 1 ? (parts[0] ?? '') : `${parts.slice(0, -1).join(', ')} and ${parts[parts.length - 1]}`;
}

function withoutFullStop(text: string): string {
  return text.trim().replace(/\.+$/, '');
}

function lowerFirst(text: string): string {
  return text.charAt(0).toLowerCase() + text.slice(1);
}
