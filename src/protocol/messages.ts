import type { RecordedFrame } from '../recording/recordingTypes';
import type { ProtocolErrorCode } from './protocolErrors';

/**
 * Wire messages between the bridge and its clients, protocol version 1 (docs/protocol.md).
 * Every message is one JSON text message with a `type`. Frames are skeleton-recording v1
 * frames (sensor space, mm) and never carry `truth`.
 */

export type Role = 'viewer' | 'publisher';

// ---- server → client ------------------------------------------------------------------

/** Sent on connect (role 'viewer') and again after a publisher's hello is accepted. */
export interface ServerHello {
  type: 'hello';
  protocol: 1;
  role: Role;
  room: string;
  /** Privacy mode in effect for this room: hidden joints are null in every frame. */
  privacy: boolean;
  /** Nominal frame rate of the room's source, frames per second. */
  fps: number;
  /** Free text describing the room's source (recording header `source`). */
  source: string;
  /**
   * Whether this connection may send `config` (change the room's privacy): the room's
   * publisher, or a page on the bridge's own machine watching the bridge's own source.
   * Absent from bridges older than this field; a client then learns it from the first config.
   */
  mayConfigure?: boolean;
}

export interface ServerFrame {
  type: 'frame';
  room: string;
  /** Per-room sequence number, +1 per broadcast frame; a gap means frames were dropped for this viewer. */
  seq: number;
  /** Bridge wall clock when the frame was serialised, Date.now() ms. */
  sentAt: number;
  /** Sensor frame without `truth`; hidden joints are null when privacy is on. */
  frame: RecordedFrame;
}

/** The room's privacy flag changed (also the reply to a publisher's config). */
export interface ServerConfig {
  type: 'config';
  room: string;
  privacy: boolean;
}

export interface ServerError {
  type: 'error';
  code: ProtocolErrorCode;
  message: string;
}

export type ServerMessage = ServerHello | ServerFrame | ServerConfig | ServerError;

// ---- client → server ------------------------------------------------------------------

/** Optional for viewers; a publisher sends it first, with the bridge's publish token. */
export interface ClientHello {
  type: 'hello';
  protocol: 1;
  role: Role;
  token?: string;
  /** Publisher only: nominal fps of what it will send (default 30). */
  fps?: number;
  /** Publisher only: free text about its source. */
  source?: string;
}

/** Publisher only: one frame to relay to the room's viewers. */
export interface ClientFrame {
  type: 'frame';
  frame: RecordedFrame;
}

/** Publisher only: turn the room's privacy flag on or off. */
export interface ClientConfig {
  type: 'config';
  privacy: boolean;
}

export type ClientMessage = ClientHello | ClientFrame | ClientConfig;
