import type { ServerHello } from '../protocol/messages';

/**
 * What the connection to the bridge is doing, as shown in the status pill.
 *
 * - connecting:   the socket is opening, or open and waiting for the bridge's hello / first frame.
 * - live:         frames arrive (the last one less than NO_FRAMES_AFTER_MS ago).
 * - no-frames:    connected, but no sensor frame for more than NO_FRAMES_AFTER_MS
 *                 (the sensor is not tracking anyone, or the source has ended).
 * - disconnected: the socket closed; a new attempt starts at `retryAt` (performance.now() ms).
 * - failed:       the bridge refused us for a reason retrying cannot fix (bad room, protocol version).
 * - stopped:      stop() was called.
 */
export type ConnectionState =
  | { readonly kind: 'connecting'; readonly url: string; readonly attempt: number }
  | { readonly kind: 'live'; readonly url: string; readonly hello: ServerHello }
  | { readonly kind: 'no-frames'; readonly url: string; readonly hello: ServerHello; readonly lastFrameAt: number | null }
  | { readonly kind: 'disconnected'; readonly url: string; readonly retryAt: number; readonly attempt: number; readonly reason: string }
  | { readonly kind: 'failed'; readonly url: string; readonly reason: string }
  | { readonly kind: 'stopped' };

export type ConnectionStateKind = ConnectionState['kind'];

/** Connected but no frame for longer than this (ms) is shown as "no sensor frames". */
export const NO_FRAMES_AFTER_MS = 1000;

/**
 * How long without a frame counts as "no frames" for a stream announced at `fps`: at least
 * NO_FRAMES_AFTER_MS, and three of its frame intervals (a camera page without a GPU publishes
 * 1–2 frames a second; its pauses are not a stalled sensor).
 */
export function noFramesAfterMs(fps: number): number {
  return Number.isFinite(fps) && fps > 0 ? Math.max(NO_FRAMES_AFTER_MS, 3000 / fps) : NO_FRAMES_AFTER_MS;
}

/** A socket that has not opened after this long (ms) is abandoned and retried. */
export const OPEN_TIMEOUT_MS = 5000;

/**
 * One line for the status pill. `now` is performance.now() ms, for the retry countdown.
 */
export function describeConnectionState(state: ConnectionState, now: number): string {
  switch (state.kind) {
    case 'connecting':
      return state.attempt === 0 ? 'Connecting to the bridge…' : `Connecting to the bridge… (attempt ${state.attempt + 1})`;
    case 'live':
      return `Live · room ${state.hello.room}`;
    case 'no-frames':
      return state.lastFrameAt === null ? 'Connected · waiting for sensor frames' : 'Connected · no sensor frames';
    case 'disconnected': {
      const seconds = Math.max(0, Math.ceil((state.retryAt - now) / 1000));
      return `Disconnected · retrying in ${seconds} s`;
    }
    case 'failed':
      return 'Not connected';
    case 'stopped':
      return 'Stopped';
    default: {
      const unknown: never = state;
      return String(unknown);
    }
  }
}
