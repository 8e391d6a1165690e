/**
 * How long the loop waits for its first pose before it draws the avatar in its rest pose, ms
 * (no bridge, no sensor frames, no worker). Until then the loop draws nothing but the hidden warm-up
 * (AvatarScene.renderHidden): with a software renderer every frame drawn before the first pose
 * costs a tenth of a second or more of the time that the first pose needs.
 */
export const FIRST_POSE_GRACE_MS = 3000;
