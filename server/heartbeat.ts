import type { Peer } from './Peer';

/**
 * Heartbeat: every `intervalMs` each peer is pinged; a peer that has not answered the
 * previous ping with a pong is terminated (a dead TCP peer would otherwise hold its socket
 * and buffers until the kernel gives up, which can take many minutes).
 */
export function startHeartbeat(peers: Iterable<Peer>, intervalMs: number, onTerminate: (peer: Peer) => void): () => void {
  const timer = setInterval(() => {
    for (const peer of peers) {
      if (!peer.alive) {
        onTerminate(peer);
        peer.ws.terminate();
        continue;
      }
      peer.alive = false;
      peer.ws.ping();
    }
  }, intervalMs);
  return () => clearInterval(timer);
}
