/**
 * Enumerations of NiTE2's C API (NiteCEnums.h), as the live source needs them.
 * Values are the C values; names are NiTE's own so messages match its documentation.
 */

/** NiteStatus: the return value of most NiTE calls. */
export const NITE_STATUS = Object.freeze({
  OK: 0,
  ERROR: 1,
  BAD_USER_ID: 2,
  OUT_OF_FLOW: 3,
} as const);

/** NiteSkeletonState. CALIBRATION_ERROR_* (3..7) all count as "not tracking". */
export const NITE_SKELETON_STATE = Object.freeze({
  NONE: 0,
  CALIBRATING: 1,
  TRACKED: 2,
} as const);

/** NiteUserState bit flags of NiteUserData.state. */
export const NITE_USER_FLAG = Object.freeze({
  VISIBLE: 1,
  NEW: 2,
  LOST: 4,
} as const);

/** Joints per NiTE skeleton, in SENSOR_JOINTS order (NiteJointType 0..14). */
export const NITE_JOINT_COUNT = 15;

const STATUS_NAMES: Readonly<Record<number, string>> = Object.freeze({
  0: 'NITE_STATUS_OK',
  1: 'NITE_STATUS_ERROR',
  2: 'NITE_STATUS_BAD_USER_ID',
  3: 'NITE_STATUS_OUT_OF_FLOW',
});

/** Name of a NiteStatus for messages, e.g. `NITE_STATUS_ERROR (1)`; unknown values keep their number. */
export function niteStatusName(status: number): string {
  return `${STATUS_NAMES[status] ?? 'unknown NiteStatus'} (${status})`;
}
