import { describe, expect, it } from 'vitest';
import { AvatarError } from '../../src/render/avatarError';
import { checkAvatarSize, detectAvatarContainer, fileExtension, MAX_AVATAR_BYTES } from '../../src/render/avatarFormat';

const glbHeader = (): ArrayBuffer => {
  const bytes = new Uint8Array(20);
  bytes.set([0x67, 0x6c, 0x54, 0x46, 2, 0, 0, 0, 20, 0, 0, 0]); // 'glTF', version 2, length 20
  return bytes.buffer;
};
const text = (value: string): ArrayBuffer => new TextEncoder().encode(value).buffer as ArrayBuffer;

function codeOf(run: () => unknown): string {
  try {
    run();
  } catch (error) {
    if (error instanceof AvatarError) return error.code;
    throw error;
  }
  return 'none';
}

describe('fileExtension', () => {
  it('must read the extension of names and URLs, ignoring query and fragment', () => {
    expect(fileExtension('Model.VRM')).toBe('vrm');
    expect(fileExtension('https://example.org/a.b/avatar.glb?v=2#top')).toBe('glb');
    expect(fileExtension('/avatars/scene.gltf')).toBe('gltf');
    expect(fileExtension('blob:https://example.org/1234-5678')).toBe('');
    expect(fileExtension('.hidden')).toBe('');
    expect(fileExtension('')).toBe('');
  });
});

describe('detectAvatarContainer', () => {
  it('must parse .vrm and .glb as binary glTF and .gltf as JSON', () => {
    expect(detectAvatarContainer(glbHeader(), 'a.vrm')).toBe('glb');
    expect(detectAvatarContainer(glbHeader(), 'a.glb')).toBe('glb');
    expect(detectAvatarContainer(text(' {"asset":{"version":"2.0"}}'), 'a.gltf')).toBe('gltf');
  });

  it('must sniff unnamed bytes by their header', () => {
    expect(detectAvatarContainer(glbHeader())).toBe('glb');
    expect(detectAvatarContainer(text('{"asset":{}}'))).toBe('gltf');
    expect(codeOf(() => detectAvatarContainer(text('PK\u0003\u0004')))).toBe('UNSUPPORTED_FORMAT');
  });

  it('must call a .glb without the glTF header damaged (LOAD_FAILED), and other extensions unsupported', () => {
    expect(codeOf(() => detectAvatarContainer(text('{}'), 'a.glb'))).toBe('LOAD_FAILED');
    expect(codeOf(() => detectAvatarContainer(glbHeader(), 'a.gltf'))).toBe('LOAD_FAILED');
    expect(codeOf(() => detectAvatarContainer(glbHeader(), 'a.fbx'))).toBe('UNSUPPORTED_FORMAT');
    expect(codeOf(() => detectAvatarContainer(glbHeader(), 'a.png'))).toBe('UNSUPPORTED_FORMAT');
  });
});

describe('checkAvatarSize', () => {
  it('must accept the limit and refuse one byte more with TOO_LARGE', () => {
    expect(codeOf(() => checkAvatarSize(MAX_AVATAR_BYTES, 'x'))).toBe('none');
    expect(codeOf(() => checkAvatarSize(MAX_AVATAR_BYTES + 1, 'x'))).toBe('TOO_LARGE');
  });
});

describe('detectAvatarContainer messages', () => {
  it('must name a file from a URL path without its folders', () => {
    let message = '';
    try {
      detectAvatarContainer(text('hello'), '/docs/notes.txt');
    } catch (error) {
      message = (error as Error).message;
    }
    expect(message).toBe('"notes.txt" is a .txt file, which is not supported. Use a .vrm, .glb or .gltf (glTF 2.0) file.');
  });
});
