import type { BackgroundSpec } from '../render/backgroundSpec';
import type { Framing } from '../render/cameraFraming';

/**
 * What the person chose on the page: the view settings that buttons, keys and URL options
 * change. The connection's own state lives in BridgeConnection; the avatar in AvatarSlot.
 */
export interface AppState {
  /** Controls and panels shown (false for a clean capture: ?ui=0, key H). */
  readonly ui: boolean;
  readonly overlay: boolean;
  readonly stats: boolean;
  readonly mirror: boolean;
  readonly framing: Framing;
  /** Privacy mode asked for on this page (what the bridge streams is in the connection's hello). */
  readonly privacy: boolean;
  readonly background: BackgroundSpec;
}

export type AppStateListener = (state: AppState, previous: AppState) => void;

/**
 * A tiny observable store: update() merges a patch and tells every listener when something
 * changed. Pure (no DOM), so the wiring can be tested in Node.
 */
export class AppStore {
  private current: AppState;
  private readonly listeners = new Set<AppStateListener>();

  constructor(initial: AppState) {
    this.current = initial;
  }

  get state(): AppState {
    return this.current;
  }

  /** Merges `patch`; listeners run only if a value changed. */
  update(patch: Partial<AppState>): void {
    const previous = this.current;
    const next = { ...previous, ...patch };
    const changed = (Object.keys(patch) as (keyof AppState)[]).some((key) => next[key] !== previous[key]);
    if (!changed) return;
    this.current = next;
    for (const listener of this.listeners) listener(next, previous);
  }

  /** Flips a boolean setting. */
  toggle(key: 'ui' | 'overlay' | 'stats' | 'mirror' | 'privacy'): void {
    this.update({ [key]: !this.current[key] });
  }

  /** Adds a listener; returns its removal. */
  subscribe(listener: AppStateListener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }
}
