import { CodedError } from '../errors/CodedError';

/**
 * Why an avatar could not be used. Codes are stable: the UI and tests branch on them, the
 * message (what went wrong and what to do) is for people.
 *
 * - LOAD_FAILED: the file could not be fetched, read or parsed as glTF/VRM.
 * - NOT_HUMANOID: it parsed, but the skeleton lacks the core humanoid bones.
 * - UNSUPPORTED_FORMAT: not a .vrm, .glb or .gltf file.
 * - TOO_LARGE: bigger than MAX_AVATAR_BYTES.
 */
export type AvatarErrorCode = 'LOAD_FAILED' | 'NOT_HUMANOID' | 'UNSUPPORTED_FORMAT' | 'TOO_LARGE';

/** An avatar loading or binding failure with a stable `code`. */
export class AvatarError extends CodedError<AvatarErrorCode> {
  constructor(code: AvatarErrorCode, message: string, options?: { cause?: unknown }) {
    super('AvatarError', code, message, options);
  }
}
