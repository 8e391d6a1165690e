/**
 * Segmentation of stored motion into short segments (method.md, equations 2 and 3).
 *
 * Input: body-centred joint positions [frames × J × 3] (metres) of one clip.
 * Output: half-open frame ranges [start, stop) covering the clip without gaps, in order.
 *
 * Equation 2: from the segment start t_s, the pose distance Δg_h = Σ_j |g^j(t_s) − g^j(h)| is
 * accumulated frame by frame; the first frame h where it exceeds g_threshold closes the segment
 * [t_s, h) and starts the next one at h. (The paper writes the segment as (t_s, h]; with t_s
 * reset to h the same frames belong to one segment each, and the clip's first frame is kept.)
 * The last, unfinished segment of a clip is kept as it is, unless it is shorter than
 * minimumSplitPart(T): then it joins the segment before it (a tail of a frame or two carries no
 * motion; equation 3 below still splits the joined segment if it is too long).
 * Equation 3: a segment of T_threshold frames or more is split at the frame of largest
 * whole-body speed t_d = argmax_t Σ_j |g^j(t) − g^j(t − 1)|, repeatedly, until every part is
 * shorter than T_threshold. The split frame is searched in the interior, leaving at least
 * minimumSplitPart(T) = max(2, ⌊T/4⌋) frames on each side: taken literally, the rule often cuts
 * one frame off the end of a slow segment (the fastest frame is where it speeds up), which gives
 * segments of one frame that carry no motion (measured: median length 1 frame at g = 2 m).
 */
export interface SegmentationThresholds {
  /** g_threshold: summed joint distance (metres, over all joints) that closes a segment. */
  gThreshold: number;
  /** T_threshold: segments of this many frames or more are split. */
  tThreshold: number;
}

/** Defaults chosen by measurement on the shipped database; see docs/segments-format.md. */
export const DEFAULT_THRESHOLDS: Readonly<SegmentationThresholds> = Object.freeze({ gThreshold: 2, tThreshold: 30 });

/** Σ_j |g^j(a) − g^j(b)| for frames a and b of a [frames × J × 3] array (equation 2). */
export function poseDistance(positions: ArrayLike<number>, joints: number, a: number, b: number): number {
  let sum = 0;
  const oa = a * joints * 3;
  const ob = b * joints * 3;
  for (let j = 0; j < joints * 3; j += 3) {
    sum += Math.hypot(positions[oa + j] - positions[ob + j], positions[oa + j + 1] - positions[ob + j + 1], positions[oa + j + 2] - positions[ob + j + 2]);
  }
  return sum;
}

/** Cut points by equation 2: returns [start0, stop0, start1, stop1, ...] half-open ranges. */
export function segmentByPoseDistance(positions: ArrayLike<number>, frames: number, joints: number, gThreshold: number): number[] {
  const ranges: number[] = [];
  let start = 0;
  for (let h = 1; h < frames; h++) {
    if (poseDistance(positions, joints, start, h) > gThreshold) {
      ranges.push(start, h);
      start = h;
    }
  }
  if (start < frames) ranges.push(start, frames);
  return ranges;
}

/** Shortest part a split by equation 3 may leave, in frames. */
export function minimumSplitPart(tThreshold: number): number {
  return Math.max(2, Math.floor(tThreshold / 4));
}

/**
 * Frame of largest whole-body speed inside [start, stop) (equation 3), searched over
 * start + margin .. stop − margin so that both parts of a split have at least `margin` frames.
 */
export function fastestFrame(positions: ArrayLike<number>, joints: number, start: number, stop: number, margin = 1): number {
  const first = Math.min(start + margin, stop - 1);
  const last = Math.max(first, stop - margin);
  let best = first;
  let bestSpeed = -1;
  for (let t = first; t <= last; t++) {
    const speed = poseDistance(positions, joints, t, t - 1);
    if (speed > bestSpeed) {
      bestSpeed = speed;
      best = t;
    }
  }
  return best;
}

/** Splits [start, stop) by equation 3 until every part is shorter than tThreshold; appends to out. */
export function splitLongSegment(positions: ArrayLike<number>, joints: number, start: number, stop: number, tThreshold: number, out: number[]): void {
  if (stop - start < tThreshold || stop - start < 2) {
    out.push(start, stop);
    return;
  }
  const cut = fastestFrame(positions, joints, start, stop, Math.min(minimumSplitPart(tThreshold), Math.floor((stop - start) / 2)));
  splitLongSegment(positions, joints, start, cut, tThreshold, out);
  splitLongSegment(positions, joints, cut, stop, tThreshold, out);
}

/** Equations 2 then 3 over one clip: half-open ranges [start, stop) relative to the clip. */
export function segmentClip(positions: ArrayLike<number>, frames: number, joints: number, thresholds: SegmentationThresholds): number[] {
  if (!(thresholds.gThreshold > 0) || !(thresholds.tThreshold >= 2)) {
    throw new RangeError(`segment thresholds must be g > 0 and T ≥ 2 (got g = ${thresholds.gThreshold}, T = ${thresholds.tThreshold})`);
  }
  const coarse = segmentByPoseDistance(positions, frames, joints, thresholds.gThreshold);
  const last = coarse.length - 2;
  if (last >= 2 && coarse[last + 1] - coarse[last] < minimumSplitPart(thresholds.tThreshold)) coarse.splice(last - 1, 2);
  const ranges: number[] = [];
  for (let i = 0; i < coarse.length; i += 2) splitLongSegment(positions, joints, coarse[i], coarse[i + 1], thresholds.tThreshold, ranges);
  return ranges;
}
