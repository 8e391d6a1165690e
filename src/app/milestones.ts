/**
 * Start-up milestones as performance marks ("hoten:avatar-ready", …), so the page benchmark
 * and the browser's performance panel can show where the time to the first posed frame goes.
 * Each name is marked once per page.
 */
export type Milestone = 'scene-ready' | 'avatar-ready' | 'worker-ready' | 'socket-hello' | 'first-frame' | 'first-pose' | 'first-posed-frame';

const marked = new Set<Milestone>();
const waiting = new Map<Milestone, (() => void)[]>();

/** Marks `milestone` the first time it is reached. */
export function markMilestone(milestone: Milestone): void {
  if (marked.has(milestone)) return;
  marked.add(milestone);
  performance.mark(`hoten:${milestone}`);
  for (const resolve of waiting.get(milestone) ?? []) resolve();
  waiting.delete(milestone);
}

/** Resolves when `milestone` is reached (at once when it already was). */
export function whenMilestone(milestone: Milestone): Promise<void> {
  if (marked.has(milestone)) return Promise.resolve();
  return new Promise((resolve) => waiting.set(milestone, [...(waiting.get(milestone) ?? []), resolve]));
}
