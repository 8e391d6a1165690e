import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { createBackdrop, ROOM_WALL, ROOM_WALL_GLOW } from '../../src/render/backgrounds';
import { CHROMA_GREEN, DEFAULT_BACKGROUND, parseBackground } from '../../src/render/backgroundSpec';
import { flatSurfaceColor } from '../../src/render/flatSurfaceColor';
import { SCENE_LIGHTING } from '../../src/render/sceneLighting';

describe('parseBackground', () => {
  it('must default to the room without a warning when bg is absent or empty', () => {
    expect(parseBackground('')).toEqual({ background: DEFAULT_BACKGROUND, warning: null });
    expect(parseBackground('?room=3')).toEqual({ background: { kind: 'room' }, warning: null });
    expect(parseBackground('?bg=')).toEqual({ background: { kind: 'room' }, warning: null });
  });

  it.each(['transparent', 'green', 'room'] as const)('must accept bg=%s', (kind) => {
    expect(parseBackground(`?bg=${kind}`)).toEqual({ background: { kind }, warning: null });
    expect(parseBackground(`bg=${kind.toUpperCase()}`).background).toEqual({ kind });
  });

  it('must accept a colour written %23rrggbb, #rrggbb in URLSearchParams, or rrggbb', () => {
    expect(parseBackground('?bg=%23336699')).toEqual({ background: { kind: 'color', color: '#336699' }, warning: null });
    expect(parseBackground(new URLSearchParams({ bg: '#AABBCC' })).background).toEqual({ kind: 'color', color: '#aabbcc' });
    expect(parseBackground('?bg=00ff00').background).toEqual({ kind: 'color', color: '#00ff00' });
  });

  it.each(['blue', '#12345', '#1234567', 'rgb(1,2,3)', '#ggghhh'])('must fall back to the room with a warning for bg=%s', (value) => {
    const parsed = parseBackground(new URLSearchParams({ bg: value }));
    expect(parsed.background).toEqual({ kind: 'room' });
    expect(parsed.warning).toContain(value);
    expect(parsed.warning).toMatch(/transparent, green, room/);
  });
});

describe('createBackdrop', () => {
  it('must clear transparent to alpha 0 with nothing behind the avatar', () => {
    const backdrop = createBackdrop({ kind: 'transparent' });
    expect(backdrop.clearAlpha).toBe(0);
    expect(backdrop.objects.children).toHaveLength(0);
    expect(backdrop.shadows).toBe(false);
  });

  it('must clear green to the chroma key colour with no floor and no shadow', () => {
    const backdrop = createBackdrop({ kind: 'green' });
    expect(`#${backdrop.clearColor.getHexString()}`).toBe(CHROMA_GREEN);
    expect(backdrop.clearAlpha).toBe(1);
    expect(backdrop.objects.children).toHaveLength(0);
    expect(backdrop.shadows).toBe(false);
  });

  it('must give a solid colour a shadow catcher, and the room a floor and its lit wall colour as the clear colour', () => {
    const color = createBackdrop({ kind: 'color', color: '#336699' });
    expect(`#${color.clearColor.getHexString()}`).toBe('#336699');
    expect(color.objects.children).toHaveLength(1);
    expect(color.shadows).toBe(true);
    const room = createBackdrop({ kind: 'room' });
    expect(room.objects.children).toHaveLength(1);
    expect(room.shadows).toBe(true);
    expect(room.clearColor.equals(flatSurfaceColor(ROOM_WALL, new Vector3(0, 0, 1), SCENE_LIGHTING, ROOM_WALL, ROOM_WALL_GLOW))).toBe(true);
    // Lit, the wall is darker than its albedo but stays light.
    expect(room.clearColor.getStyle()).toMatch(/^rgb\(2[0-2]\d,2[0-2]\d,2[0-2]\d\)$/);
    room.dispose();
    expect(room.objects.parent).toBeNull();
  });
});
