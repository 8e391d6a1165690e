import { describe, expect, it } from 'vitest';
import { type AppState, AppStore } from '../../src/client/appState';
import { shortcutFor } from '../../src/app/keyboardShortcuts';
import { runShortcut } from '../../src/app/runShortcut';

const key = (k: string, extra: Partial<{ ctrlKey: boolean; metaKey: boolean; altKey: boolean; repeat: boolean }> = {}) => ({ key: k, ctrlKey: false, metaKey: false, altKey: false, ...extra });

describe('keyboard shortcuts', () => {
  it('must map O, S, H and the other letters, in either case', () => {
    expect(shortcutFor(key('o'), false)).toBe('overlay');
    expect(shortcutFor(key('S'), false)).toBe('stats');
    expect(shortcutFor(key('h'), false)).toBe('ui');
    expect(shortcutFor(key('m'), false)).toBe('mirror');
    expect(shortcutFor(key('f'), false)).toBe('framing-full');
    expect(shortcutFor(key('u'), false)).toBe('framing-upper');
    expect(shortcutFor(key('p'), false)).toBe('privacy');
    expect(shortcutFor(key('x'), false)).toBeNull();
  });

  it('must leave browser shortcuts, held keys and typing alone', () => {
    expect(shortcutFor(key('s', { ctrlKey: true }), false)).toBeNull();
    expect(shortcutFor(key('o', { metaKey: true }), false)).toBeNull();
    expect(shortcutFor(key('h', { altKey: true }), false)).toBeNull();
    expect(shortcutFor(key('h', { repeat: true }), false)).toBeNull();
    expect(shortcutFor(key('h'), true)).toBeNull();
  });

  it('must make the same store changes as the buttons', () => {
    const initial: AppState = { ui: true, overlay: false, stats: false, mirror: false, framing: 'full', privacy: false, background: { kind: 'green' } };
    const store = new AppStore(initial);
    runShortcut(store, 'ui');
    runShortcut(store, 'overlay');
    runShortcut(store, 'framing-upper');
    runShortcut(store, 'privacy');
    expect(store.state).toEqual({ ...initial, ui: false, overlay: true, framing: 'upper', privacy: true });
    runShortcut(store, 'ui');
    runShortcut(store, 'framing-full');
    expect(store.state.ui).toBe(true);
    expect(store.state.framing).toBe('full');
  });
});
