import type { ConnectionEnvironment } from './connection';

/** The real browser behind BridgeConnection: WebSocket, performance.now(), timers, visibility. */
export function browserConnectionEnvironment(): ConnectionEnvironment {
  return {
    createSocket: (url) => new WebSocket(url),
    now: () => performance.now(),
    setTimer: (callback, ms) => window.setTimeout(callback, ms),
    clearTimer: (handle) => window.clearTimeout(handle as number),
    random: () => Math.random(),
    onVisible(callback) {
      const listener = (): void => {
        if (document.visibilityState === 'visible') callback();
      };
      document.addEventListener('visibilitychange', listener);
      return () => document.removeEventListener('visibilitychange', listener);
    },
  };
}
