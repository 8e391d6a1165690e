import { describe, expect, it } from 'vitest';
import { type AppState, AppStore } from '../../src/client/appState';

const INITIAL: AppState = { ui: true, overlay: false, stats: false, mirror: false, framing: 'full', privacy: false, background: { kind: 'room' } };

describe('AppStore', () => {
  it('must merge patches and tell listeners the new and previous state', () => {
    const store = new AppStore(INITIAL);
    const seen: [AppState, AppState][] = [];
    store.subscribe((state, previous) => seen.push([state, previous]));
    store.update({ framing: 'upper' });
    expect(store.state.framing).toBe('upper');
    expect(seen).toHaveLength(1);
    expect(seen[0][1]).toBe(INITIAL);
    expect(INITIAL.framing).toBe('full');
  });

  it('must stay quiet when nothing changes', () => {
    const store = new AppStore(INITIAL);
    let calls = 0;
    store.subscribe(() => calls++);
    store.update({ framing: 'full', ui: true });
    expect(calls).toBe(0);
  });

  it('must toggle booleans and stop telling a removed listener', () => {
    const store = new AppStore(INITIAL);
    let calls = 0;
    const remove = store.subscribe(() => calls++);
    store.toggle('overlay');
    store.toggle('overlay');
    expect(store.state.overlay).toBe(false);
    expect(calls).toBe(2);
    remove();
    store.toggle('mirror');
    expect(calls).toBe(2);
    expect(store.state.mirror).toBe(true);
  });
});
