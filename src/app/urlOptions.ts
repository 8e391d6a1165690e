import { type BackgroundSpec, parseBackground } from '../render/backgroundSpec';
import type { Framing } from '../render/cameraFraming';
import { parseQuality, type QualityRequest } from '../render/renderQuality';
import { DEFAULT_ROOM, isValidRoomName } from '../protocol/protocolLimits';
import { DEFAULT_HORIZONTAL_FOV_DEGREES } from '../camera/landmarkMapping';

/**
 * The page's URL options (`location.search`), parsed once at start. Pure: no DOM.
 *
 *   server=ws://host:port/ws   bridge WebSocket (default: this page's origin, path /ws)
 *   room=NAME                  room to watch (default "default")
 *   bg=transparent|green|room|#rrggbb   background (see src/render/backgrounds.ts)
 *   ui=0                       hide every control (clean capture; key H toggles)
 *   mirror=1                   show the avatar mirrored, like a webcam preview
 *   framing=full|upper         camera framing preset
 *   privacy=1                  start in privacy mode
 *   avatar=URL                 avatar file (.vrm, .glb, .gltf); default avatar.glb
 *   overlay=1, stats=1         start with the skeleton overlay / stats panel shown
 *   quality=auto|high|low      render quality tier (src/render/renderQuality.ts)
 *   user=ID|nearest            show one person only: the sensor's user ID, or whoever is
 *                              nearest the sensor (default: everyone, up to six)
 *   source=bridge|camera|video the skeleton's source: the bridge (default), this computer's
 *                              camera, or a video file (url=) through pose estimation in the page
 *   url=URL                    the video of source=video
 *   fov=DEGREES                the camera's horizontal field of view (source=camera|video), 30–120
 *   model=0|1                  the pose estimator's model: 0 lite (default, fastest), 1 full
 *   publish=1                  (source=camera|video) also send the frames to the bridge room,
 *                              for its other viewers; token=TOKEN when not on the bridge's machine
 *
 * A bad value never stops the page: the default is used and a warning says what is accepted.
 */
export interface AppOptions {
  /** Explicit bridge URL (ws: or wss:), or null for the page's own origin. */
  readonly server: string | null;
  readonly room: string;
  readonly background: BackgroundSpec;
  readonly ui: boolean;
  readonly mirror: boolean;
  readonly framing: Framing;
  readonly privacy: boolean;
  /** Avatar URL as given (resolved against the page by the loader), or null for the default. */
  readonly avatar: string | null;
  readonly overlay: boolean;
  readonly stats: boolean;
  readonly quality: QualityRequest;
  /** Whom to show: every person, one user id, or the person nearest the sensor. */
  readonly user: UserFilter;
  /** Where the skeleton comes from. */
  readonly source: SkeletonSourceOption;
  /** Horizontal field of view of the camera or video, degrees. */
  readonly fov: number;
  /** The pose estimator's model complexity. */
  readonly model: 0 | 1;
  /** A source in the page also publishes its frames to the bridge room. */
  readonly publish: boolean;
  /** The bridge's publish token (?token=), or null. */
  readonly token: string | null;
  /** One sentence per ignored value, for the message area. */
  readonly warnings: readonly string[];
}

/** `?user=`: everyone (the default), one sensor user id, or the nearest person. */
export type UserFilter = { readonly kind: 'all' } | { readonly kind: 'id'; readonly id: number } | { readonly kind: 'nearest' };

/** `?source=`: the bridge (default), the camera, or a video file. */
export type SkeletonSourceOption = { readonly kind: 'bridge' } | { readonly kind: 'camera' } | { readonly kind: 'video'; readonly url: string };

/** The avatar shipped in public/, resolved against the page's base URL. */
export const DEFAULT_AVATAR_URL = 'avatar.glb';

const TRUE_WORDS = new Set(['1', 'true', 'yes', 'on']);
const FALSE_WORDS = new Set(['0', 'false', 'no', 'off']);

/** Reads a boolean flag; `?flag` alone means true. Unknown words keep the default with a warning. */
function readFlag(params: URLSearchParams, name: string, fallback: boolean, warnings: string[]): boolean {
  const raw = params.get(name);
  if (raw === null) return fallback;
  const value = raw.trim().toLowerCase();
  if (value === '' || TRUE_WORDS.has(value)) return true;
  if (FALSE_WORDS.has(value)) return false;
  warnings.push(`Ignored ${name}=${raw}: use ${name}=1 or ${name}=0.`);
  return fallback;
}

/** Parses `?server=`: ws:// or wss:// URLs only (http(s) is turned into ws(s) for convenience). */
function readServer(params: URLSearchParams, warnings: string[]): string | null {
  const raw = params.get('server');
  if (raw === null || raw.trim() === '') return null;
  let url: URL;
  try {
    url = new URL(raw.trim());
  } catch {
    // Not a URL at all: reported to the user, the page's own origin is used instead.
    warnings.push(`Ignored server=${raw}: not a URL. Use e.g. server=ws://127.0.0.1:8080/ws.`);
    return null;
  }
  if (url.protocol === 'http:' || url.protocol === 'https:') url.protocol = url.protocol === 'http:' ? 'ws:' : 'wss:';
  if (url.protocol !== 'ws:' && url.protocol !== 'wss:') {
    warnings.push(`Ignored server=${raw}: the bridge address must start with ws:// or wss://.`);
    return null;
  }
  return url.href;
}

function readRoom(params: URLSearchParams, warnings: string[]): string {
  const raw = params.get('room');
  if (raw === null || raw === '') return DEFAULT_ROOM;
  if (isValidRoomName(raw)) return raw;
  warnings.push(`Ignored room=${raw}: room names are 1–64 letters, digits, "_" or "-". Watching room "${DEFAULT_ROOM}".`);
  return DEFAULT_ROOM;
}

function readFraming(params: URLSearchParams, warnings: string[]): Framing {
  const raw = params.get('framing');
  if (raw === null || raw.trim() === '') return 'full';
  const value = raw.trim().toLowerCase();
  if (value === 'full' || value === 'upper') return value;
  warnings.push(`Ignored framing=${raw}: use framing=full or framing=upper.`);
  return 'full';
}

function readUser(params: URLSearchParams, warnings: string[]): UserFilter {
  const raw = params.get('user');
  if (raw === null || raw.trim() === '') return { kind: 'all' };
  const value = raw.trim().toLowerCase();
  if (value === 'nearest') return { kind: 'nearest' };
  if (value === 'all') return { kind: 'all' };
  if (/^\d{1,9}$/.test(value) && Number(value) > 0) return { kind: 'id', id: Number(value) };
  warnings.push(`Ignored user=${raw}: use user=nearest, user=all or a sensor user id such as user=1. Showing everyone.`);
  return { kind: 'all' };
}

function readSource(params: URLSearchParams, warnings: string[]): SkeletonSourceOption {
  const raw = params.get('source');
  if (raw === null || raw.trim() === '') return { kind: 'bridge' };
  const value = raw.trim().toLowerCase();
  if (value === 'bridge') return { kind: 'bridge' };
  if (value === 'camera') return { kind: 'camera' };
  if (value === 'video') {
    const url = params.get('url')?.trim() ?? '';
    if (url !== '') return { kind: 'video', url };
    warnings.push('Ignored source=video: give the video as url=, e.g. source=video&url=clip.mp4. Showing the bridge.');
    return { kind: 'bridge' };
  }
  warnings.push(`Ignored source=${raw}: use source=bridge, source=camera or source=video&url=FILE.mp4.`);
  return { kind: 'bridge' };
}

function readNumber(params: URLSearchParams, name: string, fallback: number, min: number, max: number, warnings: string[]): number {
  const raw = params.get(name);
  if (raw === null || raw.trim() === '') return fallback;
  const value = Number(raw);
  if (Number.isFinite(value) && value >= min && value <= max) return value;
  warnings.push(`Ignored ${name}=${raw}: use a number from ${min} to ${max}.`);
  return fallback;
}

function readAvatar(params: URLSearchParams): string | null {
  const raw = params.get('avatar');
  return raw === null || raw.trim() === '' ? null : raw.trim();
}

/** Parses the page's query string (with or without '?'). Never throws. */
export function parseAppOptions(search: string): AppOptions {
  const params = new URLSearchParams(search);
  const warnings: string[] = [];
  const background = parseBackground(params);
  if (background.warning !== null) warnings.push(background.warning);
  const quality = parseQuality(params);
  if (quality.warning !== null) warnings.push(quality.warning);
  return {
    server: readServer(params, warnings),
    room: readRoom(params, warnings),
    background: background.background,
    ui: readFlag(params, 'ui', true, warnings),
    mirror: readFlag(params, 'mirror', false, warnings),
    framing: readFraming(params, warnings),
    privacy: readFlag(params, 'privacy', false, warnings),
    avatar: readAvatar(params),
    overlay: readFlag(params, 'overlay', false, warnings),
    stats: readFlag(params, 'stats', false, warnings),
    quality: quality.quality,
    user: readUser(params, warnings),
    source: readSource(params, warnings),
    fov: readNumber(params, 'fov', DEFAULT_HORIZONTAL_FOV_DEGREES, 30, 120, warnings),
    model: readNumber(params, 'model', 0, 0, 1, warnings) >= 0.5 ? 1 : 0,
    publish: readFlag(params, 'publish', false, warnings),
    token: params.get('token')?.trim() || null,
    warnings,
  };
}
