import type { PlacedClip } from './placement';

/**
 * `--cross`: the first two people exchange places. Each one's hips glide sideways from where it
 * stands to where the other stood, eased in and out (smoothstep) over the middle of the take,
 * so the recording begins and ends with both standing still at their places; the clip's own
 * motion goes on on top. Because neighbours stand at different depths, the nearer one passes
 * in front of the other on the way.
 */
export const CROSSING_SPAN = Object.freeze({
  /** Share of the take at which the sideways glide begins. */
  begin: 0.2,
  /** Share of the take at which it ends. */
  end: 0.8,
});

/** How far along the glide frame `frame` of `frames` is: 0 before it, 1 after it, smoothstep between. */
export function crossingProgress(frame: number, frames: number): number {
  const share = frames > 1 ? frame / (frames - 1) : 0;
  const s = Math.min(1, Math.max(0, (share - CROSSING_SPAN.begin) / (CROSSING_SPAN.end - CROSSING_SPAN.begin)));
  return s * s * (3 - 2 * s);
}

/**
 * Moves a placed clip's hips along x (canonical x = sensor x) from `fromMetres` to `toMetres`
 * over the glide: the hips are shifted by (to − from)·progress. Modifies `placed.rootPositions`.
 */
export function applyCrossingPath(placed: PlacedClip, fromMetres: number, toMetres: number): void {
  for (let f = 0; f < placed.frames; f++) placed.rootPositions[f * 3] += (toMetres - fromMetres) * crossingProgress(f, placed.frames);
}
