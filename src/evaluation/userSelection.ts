import type { RecordedUser } from '../recording/recordingTypes';
import { EvaluationError } from './EvaluationError';

/**
 * Which user of each frame an evaluation scores (`--user`): 'first', the first user of each
 * frame (the shared contract's default, for single-person recordings); a user id, the user with
 * that id in each frame; 'all', every id on its own (and the first user, for the contract's
 * fields).
 */
export type UserSelection = 'first' | 'all' | number;

/** Parses the value of `--user`: a positive whole number or `all`. Throws EvaluationError (BAD_ARGUMENT). */
export function parseUserSelection(text: string | undefined): UserSelection {
  if (text === 'all') return 'all';
  if (text !== undefined && /^\d+$/.test(text) && Number(text) >= 1 && Number.isSafeInteger(Number(text))) return Number(text);
  throw new EvaluationError('BAD_ARGUMENT', `--user ${text ?? ''}: expected a user id (a positive whole number, e.g. --user 2) or all`);
}

/** Index in `users` of the user `selection` scores in this frame, or −1 (none: the frame has no such user). 'all' scores the first one here. */
export function selectedUserIndex(users: readonly RecordedUser[], selection: UserSelection): number {
  if (typeof selection === 'number') return users.findIndex((user) => user.id === selection);
  return users.length > 0 ? 0 : -1;
}
