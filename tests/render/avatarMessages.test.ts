import { describe, expect, it } from 'vitest';
import { avatarLabel, bodyPartsInWords, describeDownloadFailure, describeGltfReadFailure } from '../../src/render/avatarMessages';

const PAGE = 'http://127.0.0.1:8080/?avatar=x';

describe('avatarMessages', () => {
  it('must name a file by its last path part, decoded, without the folders', () => {
    expect(avatarLabel('/notes.txt')).toBe('"notes.txt"');
    expect(avatarLabel('/avatars/my%20avatar.vrm')).toBe('"my avatar.vrm"');
    expect(avatarLabel('100%.glb')).toBe('"100%.glb"');
    expect(avatarLabel('')).toBe('the avatar file');
  });

  it('must name CORS for a failed download from another server', () => {
    const text = describeDownloadFailure(new URL('https://example.org/me.vrm'), PAGE, new TypeError('Failed to fetch'));
    expect(text).toBe(
      'Could not download the avatar from https://example.org/me.vrm (Failed to fetch). Either that server cannot be reached, or it does not allow this page to load the file: ' +
        'a file on another server must be sent with CORS headers (Access-Control-Allow-Origin) for the page to read it. Check the address, ask for CORS on that server, or download the file and drop it on the page.',
    );
  });

  it('must not blame CORS for a failed download from the page’s own server', () => {
    const text = describeDownloadFailure(new URL('http://127.0.0.1:8080/me.vrm'), PAGE, new TypeError('Failed to fetch'));
    expect(text).toBe('Could not download the avatar from http://127.0.0.1:8080/me.vrm (Failed to fetch). Check the address and your connection.');
    expect(describeDownloadFailure(new URL('http://127.0.0.1:8080/me.vrm'), null, new Error('boom.'))).toMatch(/\(boom\)\. Check/);
  });

  it('must name a port the browser refuses instead of the server', () => {
    const text = describeDownloadFailure(new URL('http://127.0.0.1:1/me.vrm'), PAGE, new TypeError('Failed to fetch'));
    expect(text).toBe(
      'Could not download the avatar from http://127.0.0.1:1/me.vrm: the browser refuses to connect to port 1, whatever runs there: it is on the browsers\' list of unsafe ports (Chrome says ERR_UNSAFE_PORT). ' +
        'Put the file on a server on another port, or download it and drop it on the page.',
    );
  });

  it('must say which buffer file a .gltf lacks, with one full stop', () => {
    const text = describeGltfReadFailure('"model.gltf"', new Error('THREE.GLTFLoader: Failed to load buffer "model.bin".'));
    expect(text).toBe('Could not load the file "model.bin" that "model.gltf" keeps its mesh data in. Put it next to "model.gltf" (same folder, same name), or export the model as .glb, which holds everything in one file.');
    expect(text).not.toMatch(/\.\./);
    expect(describeGltfReadFailure('"a.glb"', new Error('THREE.GLTFLoader: Unsupported glTF-Binary header.'))).toBe('Could not read "a.glb" as glTF: Unsupported glTF-Binary header. Export it again as glTF 2.0 (.glb keeps textures inside the file).');
  });

  it('must list body parts in words', () => {
    expect(bodyPartsInWords(['hips'])).toBe('the hips');
    expect(bodyPartsInWords(['leftLowerArm', 'rightUpperLeg', 'head'])).toBe('the left forearm, the right thigh and the head');
    expect(bodyPartsInWords(['leftUpperLeg'], (bone) => `"${bone}"`)).toBe('the left thigh ("leftUpperLeg")');
  });
});
