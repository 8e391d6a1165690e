import { DEFAULT_ROOM } from '../src/protocol/protocolLimits';
import type { Log } from './log';
import type { Peer } from './Peer';
import { Room, type RoomSourceInfo } from './Room';

/**
 * The bridge's rooms, and the one place their membership changes: a peer joins a room as a
 * viewer, may become its publisher, and leaves. A room other than the default one is forgotten
 * once nobody is left in it.
 */
export class Rooms {
  private readonly byName = new Map<string, Room>();

  /** `forcedPrivacy`: the bridge's --privacy, applied to every room. */
  constructor(
    private readonly forcedPrivacy: boolean,
    private readonly log: Log,
  ) {
    this.named(DEFAULT_ROOM);
  }

  /** The room called `name`, created when it does not exist yet. */
  named(name: string): Room {
    let room = this.byName.get(name);
    if (room === undefined) {
      room = new Room(name, this.forcedPrivacy);
      this.byName.set(name, room);
    }
    return room;
  }

  /** Adds `peer` to its room's viewers. */
  join(peer: Peer): void {
    peer.room.viewers.add(peer);
  }

  /** Makes `peer` its room's publisher (the caller has checked that the room has none). */
  promoteToPublisher(peer: Peer, info: RoomSourceInfo): void {
    const room = peer.room;
    room.viewers.delete(peer);
    room.publisher = peer;
    room.remoteSource = info;
    peer.role = 'publisher';
    this.log(`publisher joined room "${room.name}"`);
  }

  /** Removes `peer` from its room; forgets the room when it is left empty. */
  leave(peer: Peer): void {
    const room = peer.room;
    room.viewers.delete(peer);
    if (room.publisher === peer) {
      room.publisher = null;
      this.log(`publisher left room "${room.name}"`);
    }
    if (room.isEmpty && room.name !== DEFAULT_ROOM) this.byName.delete(room.name);
  }

  get size(): number {
    return this.byName.size;
  }

  /** Viewers of every room. */
  get viewerCount(): number {
    let count = 0;
    for (const room of this.byName.values()) count += room.viewers.size;
    return count;
  }

  /** Rooms that have a remote publisher now. */
  get publisherCount(): number {
    let count = 0;
    for (const room of this.byName.values()) if (room.publisher !== null) count++;
    return count;
  }
}
