import { AvatarError } from '../render/avatarError';
import { type Avatar, type AvatarSource, loadAvatar } from '../render/loadAvatar';
import type { AvatarScene } from '../render/scene';
import type { UserMessage } from './messageArea';
import { DEFAULT_AVATAR_URL } from './urlOptions';

/** What the slot shows, for the debug hook. */
export interface AvatarSlotInfo {
  readonly status: 'loading' | 'ready' | 'failed';
  /** URL or file name of the avatar on screen (or being loaded first). */
  readonly source: string;
  readonly kind: Avatar['kind'] | null;
  /** Code of the last failed load (AvatarError code, or LOAD_FAILED), or null. */
  readonly lastError: string | null;
}

/**
 * The one avatar on screen. Loading a new one never loses the current one: the new avatar
 * replaces it only once it has loaded and bound as a humanoid; a failure shows a message
 * (what failed and what to do) and the current avatar stays. When two loads overlap the later
 * request wins and the earlier result is disposed.
 */
export class AvatarSlot {
  private avatar: Avatar | null = null;
  /** Where the avatar on screen came from (copies for other people load from it too). */
  private avatarSource: AvatarSource | null = null;
  private generation = 0;
  private info: AvatarSlotInfo = { status: 'loading', source: DEFAULT_AVATAR_URL, kind: null, lastError: null };
  private readonly scene: AvatarScene;
  private readonly report: (message: UserMessage) => void;
  private readonly onChange: (avatar: Avatar) => void;

  /** @param onChange called when a new avatar is on screen (the loop resets its placement). */
  constructor(scene: AvatarScene, report: (message: UserMessage) => void, onChange: (avatar: Avatar) => void) {
    this.scene = scene;
    this.report = report;
    this.onChange = onChange;
  }

  get current(): Avatar | null {
    return this.avatar;
  }

  get status(): AvatarSlotInfo {
    return this.info;
  }

  /** Where the avatar on screen came from (URL or file), and its label; null before one loaded. */
  get source(): { readonly source: AvatarSource; readonly label: string } | null {
    return this.avatarSource === null ? null : { source: this.avatarSource, label: this.info.source };
  }

  /**
   * The first avatar: `url` (from ?avatar=) if given, else the default; when `url` fails, the
   * message says so and the default avatar is loaded instead.
   *
   * @param download the download of the first URL tried, when already started (startAvatarDownload in avatarDownload.ts).
   */
  async loadInitial(url: string | null, download?: Promise<Response>): Promise<void> {
    if (url !== null && (await this.load(url, url, download))) return;
    await this.load(DEFAULT_AVATAR_URL, DEFAULT_AVATAR_URL, url === null ? download : undefined);
  }

  /**
   * Loads an avatar and shows it if it works.
   *
   * @param label URL or file name for messages.
   * @param response the download of `source` (a URL), when already started.
   * @returns true when the new avatar is on screen.
   */
  async load(source: AvatarSource, label: string, response?: Promise<Response>): Promise<boolean> {
    const generation = ++this.generation;
    this.info = { ...this.info, status: 'loading', source: this.avatar === null ? label : this.info.source };
    let avatar: Avatar;
    try {
      avatar = await loadAvatar(source, { fileName: typeof source === 'string' ? undefined : label, response });
    } catch (error) {
      if (generation !== this.generation) return false;
      const code = error instanceof AvatarError ? error.code : 'LOAD_FAILED';
      const keeps = this.avatar !== null ? ' The current avatar stays.' : label === DEFAULT_AVATAR_URL ? '' : ' Showing the default avatar instead.';
      const detail = error instanceof AvatarError ? error.message : `Unexpected error: ${error instanceof Error ? error.message : String(error)}. Try another file; if this one works elsewhere, report it.`;
      this.info = { ...this.info, status: this.avatar === null ? 'failed' : 'ready', lastError: code };
      this.report({ kind: 'error', key: 'avatar', title: `Could not use the avatar ${shortName(label)}`, detail: `${detail}${keeps}` });
      return false;
    }
    if (generation !== this.generation) {
      avatar.dispose();
      return false;
    }
    const previous = this.avatar;
    this.scene.setAvatar(avatar);
    previous?.dispose();
    this.avatar = avatar;
    this.avatarSource = source;
    this.info = { status: 'ready', source: label, kind: avatar.kind, lastError: this.info.lastError };
    this.onChange(avatar);
    return true;
  }

  dispose(): void {
    this.generation++;
    this.scene.setAvatar(null);
    this.avatar?.dispose();
    this.avatar = null;
  }
}

function shortName(label: string): string {
  const path = label.split(/[?#]/, 1)[0];
  const base = path.slice(path.lastIndexOf('/') + 1);
  return `"${base === '' ? label : base}"`;
}
