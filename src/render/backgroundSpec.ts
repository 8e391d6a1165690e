/**
 * Backgrounds behind the avatar, chosen with `?bg=` in the page URL:
 *
 * - transparent: clear alpha 0 and no floor, for compositing (OBS browser source).
 * - green: solid chroma-key green #00b140, no floor and no shadow, for keying.
 * - #rrggbb: a solid colour with a soft shadow on an invisible floor.
 * - room: a simple room (floor and back wall in soft colours) with the shadow on the floor.
 *   The back wall is the clear colour: its lit, tone-mapped colour computed once
 *   (flatSurfaceColor), since a flat wall under these lights is one colour and the avatar's
 *   shadow never reaches it. Drawing it would cost a full-screen pass every frame.
 *
 * In a URL '#' starts the fragment, so a colour is written `?bg=%23336699`; `?bg=336699`
 * (without '#') is accepted too.
 *
 * This module is the choice as data, without three.js (the page reads it before the renderer
 * is loaded); backgrounds.ts draws it.
 */
export type BackgroundSpec = { readonly kind: 'transparent' } | { readonly kind: 'green' } | { readonly kind: 'room' } | { readonly kind: 'color'; readonly color: string };

export const DEFAULT_BACKGROUND: BackgroundSpec = Object.freeze({ kind: 'room' });

/** Chroma-key green (the broadcast "chroma green"), sRGB. */
export const CHROMA_GREEN = '#00b140';

export interface ParsedBackground {
  readonly background: BackgroundSpec;
  /** Why the value was not used, for the UI; null when it was fine or absent. */
  readonly warning: string | null;
}

/**
 * Reads `bg` from a query string (`location.search`, with or without '?') or URLSearchParams.
 * Pure. A missing or empty value gives the default quietly; a bad one gives the default and a
 * warning that says what is accepted.
 */
export function parseBackground(query: string | URLSearchParams): ParsedBackground {
  const params = typeof query === 'string' ? new URLSearchParams(query) : query;
  const raw = params.get('bg');
  if (raw === null || raw.trim() === '') return { background: DEFAULT_BACKGROUND, warning: null };
  const value = raw.trim().toLowerCase();
  if (value === 'transparent' || value === 'green' || value === 'room') return { background: { kind: value }, warning: null };
  const hex = /^#?([0-9a-f]{6})$/.exec(value);
  if (hex !== null) return { background: { kind: 'color', color: `#${hex[1]}` }, warning: null };
  return {
    background: DEFAULT_BACKGROUND,
    warning: `Unknown background "${raw}": use bg=transparent, green, room or a colour #rrggbb (written %23rrggbb in a URL). Showing the room.`,
  };
}
