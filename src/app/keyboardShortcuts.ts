/**
 * Keys of the page: O overlay, S stats, H hide/show every control, M mirror, F full body,
 * U upper body, P privacy. Letters without modifiers only, and never while typing in a field.
 */
export type ShortcutAction = 'overlay' | 'stats' | 'ui' | 'mirror' | 'framing-full' | 'framing-upper' | 'privacy';

export const SHORTCUT_KEYS: Readonly<Record<string, ShortcutAction>> = Object.freeze({
  o: 'overlay',
  s: 'stats',
  h: 'ui',
  m: 'mirror',
  f: 'framing-full',
  u: 'framing-upper',
  p: 'privacy',
});

/** What a keydown means, or null. Pure: takes the fields of a KeyboardEvent it needs. */
export function shortcutFor(event: { key: string; ctrlKey: boolean; metaKey: boolean; altKey: boolean; repeat?: boolean }, targetIsEditable: boolean): ShortcutAction | null {
  if (event.ctrlKey || event.metaKey || event.altKey || event.repeat === true || targetIsEditable) return null;
  return SHORTCUT_KEYS[event.key.toLowerCase()] ?? null;
}

/** Listens for the shortcuts on `target` (the window); returns the removal. */
export function installShortcuts(target: Window, onAction: (action: ShortcutAction) => void): () => void {
  const listener = (event: KeyboardEvent): void => {
    const element = event.target as HTMLElement | null;
    const editable = element !== null && (element.isContentEditable || element.tagName === 'INPUT' || element.tagName === 'TEXTAREA' || element.tagName === 'SELECT');
    const action = shortcutFor(event, editable);
    if (action === null) return;
    event.preventDefault();
    onAction(action);
  };
  target.addEventListener('keydown', listener);
  return () => target.removeEventListener('keydown', listener);
}
