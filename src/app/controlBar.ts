import type { AppState, AppStore } from '../client/appState';
import { requireElement } from './dom';

/** How long the "press H" hint stays after Hide, ms. */
const HINT_MS = 2500;

/**
 * The control bar at the bottom: overlay, stats, framing presets, mirror, privacy, avatar
 * file, hide. Buttons change the store; the store's state sets aria-pressed, so keys and
 * buttons always agree.
 */
export class ControlBar {
  private readonly overlay = requireElement('button-overlay', HTMLButtonElement);
  private readonly stats = requireElement('button-stats', HTMLButtonElement);
  private readonly framingFull = requireElement('button-framing-full', HTMLButtonElement);
  private readonly framingUpper = requireElement('button-framing-upper', HTMLButtonElement);
  private readonly mirror = requireElement('button-mirror', HTMLButtonElement);
  private readonly privacy = requireElement('button-privacy', HTMLButtonElement);
  private readonly hide = requireElement('button-hide', HTMLButtonElement);
  private readonly avatar = requireElement('button-avatar', HTMLButtonElement);
  private readonly file = requireElement('avatar-file', HTMLInputElement);
  private readonly hint = requireElement('hint', HTMLDivElement);
  private hintTimer: number | null = null;

  /** @param onAvatarFile called with a file picked with "Avatar…". */
  constructor(store: AppStore, onAvatarFile: (file: File) => void) {
    this.overlay.addEventListener('click', () => store.toggle('overlay'));
    this.stats.addEventListener('click', () => store.toggle('stats'));
    this.framingFull.addEventListener('click', () => store.update({ framing: 'full' }));
    this.framingUpper.addEventListener('click', () => store.update({ framing: 'upper' }));
    this.mirror.addEventListener('click', () => store.toggle('mirror'));
    this.privacy.addEventListener('click', () => store.toggle('privacy'));
    this.hide.addEventListener('click', () => {
      store.update({ ui: false });
      this.showHint();
    });
    this.avatar.addEventListener('click', () => this.file.click());
    this.file.addEventListener('change', () => {
      const picked = this.file.files?.[0];
      // Cleared so that picking the same file again fires 'change' again.
      this.file.value = '';
      if (picked !== undefined) onAvatarFile(picked);
    });
    this.show(store.state);
    store.subscribe((state) => this.show(state));
  }

  /** After "Hide" a mouse user may not know the way back: say it briefly (outside the hidden controls). */
  private showHint(): void {
    this.hint.hidden = false;
    if (this.hintTimer !== null) window.clearTimeout(this.hintTimer);
    this.hintTimer = window.setTimeout(() => {
      this.hint.hidden = true;
      this.hintTimer = null;
    }, HINT_MS);
  }

  private show(state: AppState): void {
    if (state.ui) this.hint.hidden = true;
    pressed(this.overlay, state.overlay);
    pressed(this.stats, state.stats);
    pressed(this.framingFull, state.framing === 'full');
    pressed(this.framingUpper, state.framing === 'upper');
    pressed(this.mirror, state.mirror);
    pressed(this.privacy, state.privacy);
  }
}

function pressed(button: HTMLButtonElement, on: boolean): void {
  button.setAttribute('aria-pressed', on ? 'true' : 'false');
}
