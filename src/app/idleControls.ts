/** Pointer stillness after which the control bar fades out, ms. */
export const IDLE_FADE_MS = 3000;

/**
 * Fades the control bar out while the pointer rests (as video players do), so it does not sit
 * over the avatar's feet in a shared tab; any pointer movement, touch or key brings it back.
 * It stays while the pointer is over it or a control has keyboard focus. Sets the class
 * "idle" on `root` (#ui); styles.css does the fading.
 */
export function installIdleFade(target: Window, root: HTMLElement, controls: HTMLElement, idleMs = IDLE_FADE_MS): () => void {
  let timer: number | null = null;
  const arm = (): void => {
    root.classList.remove('idle');
    if (timer !== null) target.clearTimeout(timer);
    timer = target.setTimeout(() => {
      timer = null;
      if (controls.matches(':hover') || controls.contains(document.activeElement)) return arm();
      root.classList.add('idle');
    }, idleMs);
  };
  const events = ['pointermove', 'pointerdown', 'keydown', 'wheel'] as const;
  for (const name of events) target.addEventListener(name, arm, { passive: true });
  arm();
  return () => {
    for (const name of events) target.removeEventListener(name, arm);
    if (timer !== null) target.clearTimeout(timer);
    root.classList.remove('idle');
  };
}
