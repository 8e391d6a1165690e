import { AvatarError } from '../render/avatarError';
import { setAvatarOpacity, tintAvatar } from '../render/avatarLook';
import { type Avatar, loadAvatar } from '../render/loadAvatar';
import { CANONICAL_HIPS_HEIGHT } from '../render/retarget';
import type { AvatarScene } from '../render/scene';
import { MAX_PEOPLE } from '../synthesis/PeopleSynthesis';
import type { AvatarSlot } from './avatarSlot';
import type { UserMessage } from './messageArea';
import type { PeopleStage } from './renderLoop';
import type { SkeletonOverlay } from './skeletonOverlay';
import { DEFAULT_AVATAR_URL } from './urlOptions';

/**
 * Tints of the default mannequin per slot (linear RGB multipliers of its own colours): the
 * first person as authored, then warm, blue, violet, green and rose, far enough apart to tell
 * people apart at a glance and each still a light, neutral figure.
 */
export const PERSON_TINTS: readonly (readonly [number, number, number])[] = [
  [1, 1, 1],
  [1, 0.72, 0.5],
  [0.55, 0.78, 1],
  [0.78, 0.62, 1],
  [0.62, 1, 0.68],
  [1, 0.6, 0.75],
];

/**
 * The avatars and overlays of the people after the first (RenderLoop's PeopleStage). Each
 * slot gets its own copy of the page's avatar, loaded from the same URL or file when a second
 * person first needs it (the default mannequin is tinted per slot; an avatar the person chose is
 * shared as it is), and its own skeleton overlay. A new avatar on the page replaces the copies.
 */
export class PeopleAvatars implements PeopleStage {
  private readonly scene: AvatarScene;
  private readonly slot: AvatarSlot;
  private readonly createOverlay: () => SkeletonOverlay;
  private readonly report: (message: UserMessage) => void;
  private readonly copies: (Avatar | null)[] = new Array<Avatar | null>(MAX_PEOPLE).fill(null);
  private readonly loading = new Set<number>();
  private readonly overlays: (SkeletonOverlay | null)[] = new Array<SkeletonOverlay | null>(MAX_PEOPLE).fill(null);
  private readonly resolution = { width: 1, height: 1 };
  /** Bumped when the page's avatar changes: copies of the old one that finish loading are dropped. */
  private generation = 0;
  private failedGeneration = -1;

  constructor(scene: AvatarScene, slot: AvatarSlot, createOverlay: () => SkeletonOverlay, report: (message: UserMessage) => void) {
    this.scene = scene;
    this.slot = slot;
    this.createOverlay = createOverlay;
    this.report = report;
  }

  avatarFor(slot: number): Avatar | null {
    const copy = this.copies[slot];
    if (copy !== null || this.loading.has(slot)) return copy;
    void this.loadCopy(slot);
    return null;
  }

  overlayFor(slot: number): SkeletonOverlay {
    let overlay = this.overlays[slot];
    if (overlay === null) {
      overlay = this.createOverlay();
      overlay.setResolution(this.resolution.width, this.resolution.height);
      this.scene.scene.add(overlay.object);
      this.overlays[slot] = overlay;
    }
    return overlay;
  }

  setAvatarOpacity(avatar: Avatar, opacity: number): void {
    setAvatarOpacity(avatar.object, opacity);
  }

  setSpread(metres: number): void {
    const hipsHeight = this.slot.current?.hipsHeight ?? CANONICAL_HIPS_HEIGHT;
    this.scene.setSpread(metres * (hipsHeight / CANONICAL_HIPS_HEIGHT));
  }

  /** The overlays' line widths follow the window (SkeletonOverlay.setResolution). */
  setResolution(width: number, height: number): void {
    this.resolution.width = width;
    this.resolution.height = height;
    for (const overlay of this.overlays) overlay?.setResolution(width, height);
  }

  /** The page's avatar changed: the copies are of the old one, and go. */
  avatarChanged(): void {
    this.generation++;
    this.loading.clear();
    for (let s = 0; s < this.copies.length; s++) {
      this.copies[s]?.dispose();
      this.copies[s] = null;
    }
  }

  private async loadCopy(slot: number): Promise<void> {
    const from = this.slot.source;
    if (from === null || slot <= 0 || this.failedGeneration === this.generation) return;
    const generation = this.generation;
    this.loading.add(slot);
    let copy: Avatar;
    try {
      copy = await loadAvatar(from.source, { fileName: typeof from.source === 'string' ? undefined : from.label });
    } catch (error) {
      if (generation !== this.generation) return;
      this.loading.delete(slot);
      // Once per avatar: the people after the first are then shown by their overlay only.
      this.failedGeneration = generation;
      const detail = error instanceof AvatarError ? error.message : error instanceof Error ? error.message : String(error);
      this.report({ kind: 'error', key: 'people-avatar', title: 'Could not give the other people an avatar', detail: `Loading another copy of the avatar failed: ${detail} The first person keeps theirs.` });
      return;
    }
    if (generation !== this.generation) {
      copy.dispose();
      return;
    }
    this.loading.delete(slot);
    if (from.label === DEFAULT_AVATAR_URL) tintAvatar(copy.object, PERSON_TINTS[slot % PERSON_TINTS.length]);
    setAvatarOpacity(copy.object, 0);
    this.scene.addFigure(copy.object);
    this.copies[slot] = copy;
  }
}
