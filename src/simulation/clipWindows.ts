import type { CanonicalClip } from '../motion/bvhImport';
import { SimulationError } from './SimulationError';

/**
 * Which frames of which clip each simulated person plays. Person p takes clip p mod C (C clips);
 * a clip that more people take than it has copies starts `REUSE_OFFSET_SECONDS` later for each
 * further person, so people with the same clip do not move in lockstep.
 */
export interface ClipWindows {
  /** Frames of the recording (every person's window is this long). */
  readonly frames: number;
  /** Per person: index into the clips. */
  readonly clips: readonly number[];
  /** Per person: first frame of the window in its clip. */
  readonly startFrames: readonly number[];
}

/** How much later each reuse of a clip starts, seconds. */
export const REUSE_OFFSET_SECONDS = 1.5;

/**
 * The windows for `people` people from `clips` (all of one frame rate, checked by the caller),
 * starting at `startSeconds` and `durationSeconds` long (default: as long as every window fits in
 * its clip). Throws SimulationError (BAD_WINDOW) with a message that says what to give instead.
 */
export function selectClipWindows(clips: readonly CanonicalClip[], people: number, startSeconds: number, durationSeconds: number | undefined): ClipWindows {
  const first = selectWindow(clips[0], startSeconds, durationSeconds);
  const clipOf: number[] = [];
  const startFrames: number[] = [];
  for (let person = 0; person < people; person++) {
    const clip = person % clips.length;
    const reuse = Math.floor(person / clips.length);
    const { startFrame } = reuse === 0 && clip === 0 ? first : selectWindow(clips[clip], startSeconds, durationSeconds);
    clipOf.push(clip);
    startFrames.push(startFrame + reuse * Math.round(REUSE_OFFSET_SECONDS * clips[clip].fps));
  }
  let frames = first.frames;
  if (durationSeconds === undefined) {
    for (let person = 0; person < people; person++) frames = Math.min(frames, clips[clipOf[person]].frames - startFrames[person]);
  }
  for (let person = 0; person < people; person++) {
    const clip = clips[clipOf[person]];
    const copies = Math.floor((people - 1 - clipOf[person]) / clips.length) + 1;
    if (startFrames[person] + Math.max(frames, 2) > clip.frames) throw reuseError(clip, people, copies, startSeconds, durationSeconds);
  }
  return { frames, clips: clipOf, startFrames };
}

/** A clip played by more people than its window leaves room for: what to change. */
function reuseError(clip: CanonicalClip, people: number, copies: number, startSeconds: number, durationSeconds: number | undefined): SimulationError {
  const lastOffset = (copies - 1) * REUSE_OFFSET_SECONDS;
  const clipSeconds = clip.frames / clip.fps;
  const longest = clipSeconds - startSeconds - lastOffset;
  const what = durationSeconds === undefined ? 'leaves less than two frames' : `and duration ${durationSeconds} s run past the end of it (${clipSeconds.toFixed(2)} s)`;
  const fixes = [...(longest >= 2 / clip.fps ? [`a duration of at most ${longest.toFixed(2)} s`] : []), ...(startSeconds > 0 ? ['an earlier start'] : []), 'more --bvh clips'];
  return new SimulationError(
    'BAD_WINDOW',
    `--people ${people}: clip "${clip.name}" is played ${copies} times, each ${REUSE_OFFSET_SECONDS} s later than the one before; start ${startSeconds} s + ${lastOffset} s ${what}; give ${fixes.join(', or ')}`,
  );
}

/** Frames [startFrame, startFrame + frames) of the clip for a window in seconds. */
function selectWindow(clip: CanonicalClip, startSeconds: number, durationSeconds: number | undefined): { startFrame: number; frames: number } {
  const clipSeconds = (clip.frames / clip.fps).toFixed(2);
  if (!Number.isFinite(startSeconds) || startSeconds < 0) throw new SimulationError('BAD_WINDOW', `start ${startSeconds} s is not a time in the clip; give 0 to ${clipSeconds} s`);
  const startFrame = Math.round(startSeconds * clip.fps);
  if (startFrame >= clip.frames - 1) throw new SimulationError('BAD_WINDOW', `start ${startSeconds} s is at or past the end of the clip "${clip.name}" (${clipSeconds} s); give an earlier start`);
  if (durationSeconds === undefined) return { startFrame, frames: clip.frames - startFrame };
  if (!Number.isFinite(durationSeconds) || durationSeconds <= 0) throw new SimulationError('BAD_WINDOW', `duration ${durationSeconds} s is not a positive number of seconds`);
  const frames = Math.round(durationSeconds * clip.fps);
  if (frames < 2) throw new SimulationError('BAD_WINDOW', `duration ${durationSeconds} s is shorter than two frames; give at least ${(2 / clip.fps).toFixed(3)} s`);
  if (startFrame + frames > clip.frames) {
    const available = ((clip.frames - startFrame) / clip.fps).toFixed(2);
    throw new SimulationError('BAD_WINDOW', `start ${startSeconds} s + duration ${durationSeconds} s runs past the end of the clip "${clip.name}" (${clipSeconds} s); give a duration of at most ${available} s`);
  }
  return { startFrame, frames };
}
