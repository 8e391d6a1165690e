import type { AppStore } from '../client/appState';
import type { ShortcutAction } from './keyboardShortcuts';

/** Carries out a keyboard shortcut on the store (the same changes the buttons make). */
export function runShortcut(store: AppStore, action: ShortcutAction): void {
  switch (action) {
    case 'overlay':
    case 'stats':
    case 'ui':
    case 'mirror':
    case 'privacy':
      store.toggle(action);
      return;
    case 'framing-full':
      store.update({ framing: 'full' });
      return;
    case 'framing-upper':
      store.update({ framing: 'upper' });
      return;
    default: {
      const unknown: never = action;
      throw new Error(`unknown shortcut ${String(unknown)}`);
    }
  }
}
