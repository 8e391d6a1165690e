/**
 * Thresholds of the reliability cues (method.md §2.2). Every value was chosen by measurement on
 * simulated recordings of clips held out of the evaluation database (clean against each failure
 * scenario); docs/reliability.md gives the measurement behind each one.
 *
 * Units: metres, seconds, radians; "ratio" thresholds compare a measured value with a limit
 * (1 = at the limit). Scores are graded: 0 = nothing wrong, ≥ 1 = the cue fails the joint.
 */
export interface ReliabilityOptions {
  /** (a) Position confidence at or above which a joint is a candidate; below (NiTE's inferred 0.5) it is unreliable. */
  candidateConfidence: number;

  /** (b) Angular speed of a bone's local rotation fails above speedMargin × the database's p99.9 speed of that bone. */
  speedMargin: number;
  /** (b) Angular acceleration fails above accelerationMargin × the database's p99.9 acceleration. */
  accelerationMargin: number;
  /** (b) Noise floor of the speed test: this many σ(z)/bone length per frame (radians per frame). */
  speedNoiseSigmas: number;
  /** (b) Noise floor of the acceleration test: this many σ(z)/bone length per frame². */
  accelerationNoiseSigmas: number;
  /** (b) A joint's displacement in one frame relative to the body fails above jumpMargin × the database's p99.9 (per joint). */
  jumpMargin: number;
  /** (b) Extra displacement allowed per frame for sensor noise, metres per (σ of the depth noise at the joint's distance). */
  jumpNoiseSigmas: number;
  /** (b) Displacement that always counts as a jump, whatever the database says, metres per frame. */
  jumpAbsolute: number;
  /** (b) A jumped joint is back when it is within this fraction of the jump from where it was. */
  jumpReturnFraction: number;
  /** (b) A jumped joint that has not come back is accepted at its new place after this many frames. */
  jumpMaxFrames: number;
  /** (b) 1: a jump in progress ends as soon as every length edge of the joint passes again (jumpCue.ts releaseSettledJumps); 0: only by coming back or after jumpMaxFrames. */
  jumpReleaseWhenSettled: number;
  /** (b) Frames a joint must have been reliable for its position to be a reference a jump is measured from. */
  jumpReferenceFrames: number;

  /** (f) Swap: the two joints of a mirror pair must have been at least this far apart (m). */
  swapSeparation: number;
  /** (f) Swap: crossed match under this fraction of the straight match. */
  swapCrossedFraction: number;
  /** (f) Swap: accepted after this many frames if never undone. */
  swapMaxFrames: number;

  /** (c) Coverage cells seen in fewer than this many database frames count as not covered. */
  coverageMinCount: number;
  /** (c) Also accept directions within this many cells of a covered one (0 = the cell itself). */
  coverageDilation: number;
  /** (c) Extra coverage cells allowed per σ of the bone direction's noise (σ(z)·√2 / bone length, in cells). */
  coverageNoiseSigmas: number;
  /** (c) A limb bent the impossible way whose reach shrank by at least this much (m) has its end joint wrong too. */
  hingeShortening: number;
  /** (c) Leg chain: accept knee and foot places within this many voxels (0.12 leg length) of a place the database fills (legChainCue.ts). */
  legChainDilation: number;
  /** (c) Bone length: relative tolerance (fraction of the expected length). */
  lengthTolerance: number;
  /** (c) Bone length: extra absolute tolerance per σ of the depth noise at the joints' distance, in σ. */
  lengthNoiseSigmas: number;

  /** (d) Torso capsule radius (neck–torso–mid-hip), metres for a person of canonical size. */
  torsoRadius: number;
  /** (d) Hip capsule radius (left hip–right hip), metres for a person of canonical size. */
  hipRadius: number;
  /** (d) Hand inside the other forearm's or the thighs' capsule: radius, metres (0 turns limb–limb crossing off). */
  limbRadius: number;

  /** (f) Consecutive passing frames a joint failed by a cue needs to become reliable again. */
  returnFrames: number;
  /** (f) Consecutive passing frames a joint the tracker lost (pc 0 or inferred) needs when it is back. */
  reacquireFrames: number;
  /** (f) Score under which a frame counts as passing while the joint is unreliable (< 1: a margin against flicker). */
  returnLevel: number;
}

/** Defaults (docs/reliability.md, "How the thresholds were chosen"). */
export const DEFAULT_RELIABILITY_OPTIONS: Readonly<ReliabilityOptions> = Object.freeze({
  candidateConfidence: 0.6,
  speedMargin: 3,
  accelerationMargin: 6,
  speedNoiseSigmas: 3,
  accelerationNoiseSigmas: 5,
  jumpMargin: 1.3,
  jumpNoiseSigmas: 3,
  jumpAbsolute: 0.3,
  jumpReturnFraction: 0.5,
  jumpMaxFrames: 10,
  jumpReferenceFrames: 3,
  jumpReleaseWhenSettled: 0,
  swapSeparation: 0.08,
  swapCrossedFraction: 0.4,
  swapMaxFrames: 90,
  coverageMinCount: 1,
  coverageDilation: 1,
  coverageNoiseSigmas: 1,
  hingeShortening: 0.015,
  legChainDilation: 1,
  lengthTolerance: 0.1,
  lengthNoiseSigmas: 3,
  torsoRadius: 0.12,
  hipRadius: 0.08,
  limbRadius: 0,
  returnFrames: 2,
  reacquireFrames: 0,
  returnLevel: 0.8,
});
