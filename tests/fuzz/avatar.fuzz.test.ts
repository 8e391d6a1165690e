import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { Matrix4 } from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { MIXAMO_BONE_MAP } from '../../src/render/avatarBoneMaps';
import { AvatarError, type AvatarErrorCode } from '../../src/render/avatarError';
import { MAX_AVATAR_BYTES } from '../../src/render/avatarFormat';
import { type Avatar, loadAvatar } from '../../src/render/loadAvatar';
import { GLTF_LIMITS } from '../../src/render/validateGltf';
import type { Rng } from '../../src/math/rng';
import { REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import { aPose, buildCodeAvatar, identityPose, setBoneRotation } from '../render/fixtures/codeAvatar';
import { humanoidGlb, nonHumanoidGlb, packGlb as packGlbBuffer, splitGlb } from '../render/fixtures/humanoidGlb';
import {
  caseIndices,
  caseLabel,
  caseRng,
  createByteEditor,
  describeFindings,
  elapsed,
  externalBytes,
  EDGE_U32,
  flipBits,
  type FuzzFinding,
  whereThrown,
  MIB,
  mutateJson,
  mutateJsonText,
  nestedObjects,
  notCodedError,
  ONLY_CASE,
  ODD_VALUES,
  memoryGrowth,
  settledMemory,
  startTiming,
} from './fuzzKit';

/**
 * Fuzzes loadAvatar, what the page does with a file a user picks or drops, with the shipped
 * public/avatar.glb and humanoids built in code (hoten and Mixamo names, VRM 1.0 and 0.x, a
 * .gltf with its buffer in a data: URI): huge declared byte lengths and counts, bufferViews and
 * accessors out of range, images and buffers that point to nothing, node graphs with cycles,
 * second parents and extreme depth, skins naming missing nodes, broken VRM extensions, numbers
 * JSON cannot hold, and the GLB container cut, flipped and rechunked. Each case must load an
 * avatar that poses to finite matrices or fail with AvatarError and a documented code, within
 * a time limit and without allocating what it declares.
 */

const CASES = 10_000;
/** A case that takes longer than this is a hang. */
const CASE_TIMEOUT_MS = 3000;

const CODES: Readonly<Record<AvatarErrorCode, true>> = { LOAD_FAILED: true, NOT_HUMANOID: true, UNSUPPORTED_FORMAT: true, TOO_LARGE: true };
const CODE_LIST = Object.keys(CODES);

type Json = Record<string, unknown>;
interface Glb {
  readonly json: Json;
  readonly bin: Uint8Array;
}
interface Base {
  readonly name: string;
  readonly fileName: string;
  readonly glb: Glb;
  /** The file's JSON as text: the GLB's JSON chunk, or the whole .gltf. */
  readonly jsonText: string;
  /** The file as given to loadAvatar. */
  readonly bytes: Uint8Array;
  /** How often it is picked, relative to the others. */
  readonly weight: number;
}

function packGlb(jsonText: string, bin: Uint8Array): Uint8Array {
  return new Uint8Array(packGlbBuffer(jsonText, bin));
}

function concat(...parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((sum, part) => sum + part.length, 0));
  let at = 0;
  for (const part of parts) {
    out.set(part, at);
    at += part.length;
  }
  return out;
}

/** The binary chunk as a base64 data: URI, for the .gltf form. */
function dataUri(glb: Glb): string {
  return `data:application/octet-stream;base64,${Buffer.from(glb.bin).toString('base64')}`;
}

/** The same content as a .gltf: JSON with the binary chunk as a data: URI. */
function toGltfText(glb: Glb): string {
  const json = structuredClone(glb.json);
  (json.buffers as Json[])[0].uri = dataUri(glb);
  return JSON.stringify(json);
}

let BASES: Base[] = [];

async function makeBases(): Promise<Base[]> {
  const shipped = readFileSync(resolve(__dirname, '../../public/avatar.glb'));
  const fromGlb = (name: string, fileName: string, bytes: ArrayBuffer, weight: number): Base => {
    const glb = splitGlb(bytes);
    return { name, fileName, glb, jsonText: JSON.stringify(glb.json), bytes: new Uint8Array(bytes), weight };
  };
  // The shipped avatar is the real thing but the slowest to load (0.3 MB of vertices): picked less often.
  const hoten = fromGlb('shipped avatar.glb', 'avatar.glb', shipped.buffer.slice(shipped.byteOffset, shipped.byteOffset + shipped.byteLength) as ArrayBuffer, 0.5);
  const code = fromGlb('code humanoid', 'humanoid.glb', await humanoidGlb(buildCodeAvatar()), 3);
  const mixamo = fromGlb('mixamo rig', 'character.glb', await humanoidGlb(buildCodeAvatar({ restPose: aPose(), twistedFrames: true, names: (bone) => `mixamorig:${MIXAMO_BONE_MAP[bone]}` })), 2);
  const vrm1 = fromGlb('VRM 1.0', 'model.vrm', await humanoidGlb(buildCodeAvatar({ names: (bone) => `vrm_${bone}` }), { vrm: 'vrm1', nodeName: (bone) => `vrm_${bone}` }), 1);
  const vrm0 = fromGlb('VRM 0.x', 'old.vrm', await humanoidGlb(buildCodeAvatar({ names: (bone) => `vrm_${bone}` }), { vrm: 'vrm0', nodeName: (bone) => `vrm_${bone}` }), 1);
  const cube = fromGlb('cube', 'cube.glb', await nonHumanoidGlb(), 0.5);
  const gltfText = toGltfText(code.glb);
  const gltf: Base = { name: 'code humanoid as .gltf', fileName: 'humanoid.gltf', glb: code.glb, jsonText: gltfText, bytes: new TextEncoder().encode(gltfText), weight: 1 };
  return [hoten, code, mixamo, vrm1, vrm0, cube, gltf];
}

/** The file for a changed JSON or JSON text: a GLB with the base's binary chunk, or .gltf text. */
function fileFor(base: Base, json: Json | string): Uint8Array {
  const isGltf = base.fileName.endsWith('.gltf');
  const text = typeof json === 'string' ? json : JSON.stringify(json);
  return isGltf ? new TextEncoder().encode(text) : packGlb(text, base.glb.bin);
}

const list = (json: Json, name: string): Json[] => {
  if (!Array.isArray(json[name])) json[name] = [];
  return json[name] as Json[];
};

/** One structural attack on a copy of the base's JSON. */
function attackJson(json: Json, rng: Rng): string {
  const nodes = list(json, 'nodes');
  const accessors = list(json, 'accessors');
  const bufferViews = list(json, 'bufferViews');
  const node = (): Json => rng.pick(nodes);
  switch (rng.int(0, 15)) {
    case 0: {
      const buffer = list(json, 'buffers')[0] ?? {};
      buffer.byteLength = rng.pick([...EDGE_U32, 2 ** 40, 2 ** 53, 1e308, -1, 1.5, '10', null]);
      return `buffer 0 byteLength = ${JSON.stringify(buffer.byteLength)}`;
    }
    case 1: {
      const view = rng.pick(bufferViews);
      const field = rng.pick(['byteOffset', 'byteLength', 'byteStride', 'buffer']);
      view[field] = rng.pick([...EDGE_U32, 2 ** 40, -4, 3, 6, 256, 'x']);
      return `a bufferView's ${field} = ${JSON.stringify(view[field])}`;
    }
    case 2: {
      const accessor = rng.pick(accessors);
      const change = rng.int(0, 4);
      if (change === 0) accessor.count = rng.pick([...EDGE_U32, 2 ** 27, 2 ** 31, 2 ** 40, 1e308]);
      if (change === 1) {
        delete accessor.bufferView;
        accessor.count = rng.pick([1, 1000, 2 ** 20, 2 ** 24, 2 ** 26, 2 ** 28, 2 ** 31]);
      }
      if (change === 2) accessor.byteOffset = rng.pick([...EDGE_U32, 2, 3]);
      if (change === 3) accessor[rng.pick(['componentType', 'type'])] = rng.pick([5124, 5130, 'VEC5', 'MAT4', 'SCALAR', 0, null]);
      if (change === 4) accessor.sparse = { count: rng.pick([1, 2 ** 31, 0]), indices: { bufferView: rng.int(0, bufferViews.length), componentType: rng.pick([5121, 5123, 5125, 5126]) }, values: { bufferView: rng.int(0, bufferViews.length), byteOffset: rng.pick([0, 2 ** 31]) } };
      return `accessor change ${change}: ${JSON.stringify(accessor).slice(0, 120)}`;
    }
    case 3: {
      // An image that points to nothing (or to a bufferView that does not exist), used by the first material.
      const images = list(json, 'images');
      const image = rng.pick<Json>([{ uri: 'missing.png' }, { uri: 'https://example.invalid/skin.png' }, { uri: '../../secret.png' }, { uri: 'data:image/png;base64,AAAA' }, { uri: '' }, { bufferView: 999, mimeType: 'image/png' }, {}]);
      images.push(image);
      list(json, 'textures').push({ source: images.length - 1 });
      const materials = list(json, 'materials');
      if (materials.length === 0) materials.push({});
      materials[0].pbrMetallicRoughness = { baseColorTexture: { index: (json.textures as Json[]).length - 1 } };
      for (const mesh of list(json, 'meshes')) for (const primitive of (mesh.primitives as Json[] | undefined) ?? []) primitive.material = 0;
      return `image ${JSON.stringify(image)}`;
    }
    case 4: {
      const buffers = list(json, 'buffers');
      buffers.push({ uri: rng.pick(['nothing.bin', 'https://example.invalid/a.bin', 'data:application/octet-stream;base64,', 'data:,x']), byteLength: rng.pick([1, 16, 2 ** 31]) });
      rng.pick(bufferViews).buffer = buffers.length - 1;
      return `a bufferView reads buffer ${JSON.stringify(buffers[buffers.length - 1]).slice(0, 80)}`;
    }
    case 5: {
      // A cycle through k nodes (k = 1: a node its own child).
      const k = rng.int(1, Math.min(5, nodes.length));
      const members = Array.from({ length: k }, () => rng.int(0, nodes.length - 1));
      members.forEach((member, i) => {
        const next = members[(i + 1) % k];
        const children = Array.isArray(nodes[member].children) ? (nodes[member].children as number[]) : (nodes[member].children = []);
        (children as number[]).push(next);
      });
      return `cycle through nodes ${members.join(' → ')}`;
    }
    case 6: {
      const child = rng.int(0, nodes.length - 1);
      const variant = rng.int(0, 2);
      if (variant === 0) (node().children = [...((node().children as number[] | undefined) ?? []), child]);
      else if (variant === 1) list(json, 'scenes')[0].nodes = [...((list(json, 'scenes')[0]?.nodes as number[] | undefined) ?? []), child];
      else {
        const scenes = list(json, 'scenes');
        if (scenes.length > 0) scenes[0].nodes = [...((scenes[0].nodes as number[] | undefined) ?? []), ...((scenes[0].nodes as number[] | undefined) ?? [])];
      }
      return `node ${child} given a second parent or listed again in a scene (variant ${variant})`;
    }
    case 7: {
      // A chain of nodes hanging under one of them: deep, or just over the limit.
      const length = rng.pick([10, GLTF_LIMITS.nodeDepth - 20, GLTF_LIMITS.nodeDepth + 1, 400]);
      const first = nodes.length;
      for (let i = 0; i < length; i++) nodes.push({ name: `chain${i}`, ...(i + 1 < length ? { children: [first + i + 1] } : {}) });
      const anchor = node();
      anchor.children = [...((anchor.children as number[] | undefined) ?? []), first];
      return `a chain of ${length} nodes`;
    }
    case 8: {
      // Right at the limit is accepted and slow to load (a few hundred milliseconds): rarely.
      const count = rng.pick([30, GLTF_LIMITS.nodes - nodes.length, GLTF_LIMITS.nodes + 1 - nodes.length, 2 * GLTF_LIMITS.nodes], [10, 1, 10, 5]);
      const first = nodes.length;
      for (let i = 0; i < count; i++) nodes.push({});
      const scenes = list(json, 'scenes');
      if (scenes.length > 0) scenes[0].nodes = [...((scenes[0].nodes as number[] | undefined) ?? []), ...Array.from({ length: Math.min(count, 30) }, (_, i) => first + i)];
      return `${count} more nodes`;
    }
    case 9: {
      const skins = list(json, 'skins');
      if (skins.length === 0) skins.push({ joints: [0] });
      const skin = skins[0];
      const change = rng.int(0, 3);
      if (change === 0 && Array.isArray(skin.joints)) (skin.joints as unknown[])[rng.int(0, (skin.joints as unknown[]).length - 1)] = rng.pick([999, -1, 1.5, null, nodes.length]);
      if (change === 1) skin.skeleton = rng.pick([999, -1, 'hips']);
      if (change === 2) skin.inverseBindMatrices = rng.pick([0, 999, accessors.length - 1]);
      if (change === 3) skin.joints = rng.pick([[], [0, 0, 0], new Array(GLTF_LIMITS.arrayItems + 1).fill(0)]);
      return `skin change ${change}`;
    }
    case 10: {
      // A transform or weight JSON cannot hold (1e400 reads as Infinity).
      const target = node();
      const key = rng.pick(['translation', 'rotation', 'scale', 'matrix']);
      const size = { translation: 3, rotation: 4, scale: 3, matrix: 16 }[key]!;
      target[key] = rng.next() < 0.3 ? new Array(size - 1).fill(0) : new Array(size).fill(0).map((_, i) => (i === 0 ? 12345.678 : key === 'scale' ? 1 : 0));
      return JSON.stringify(json).replace('12345.678', rng.pick(['1e400', '-1e400', '1e308', '"1"', 'null']));
    }
    case 11: {
      const extensions = (json.extensions ?? {}) as Json;
      const vrm = (extensions.VRMC_vrm ?? extensions.VRM) as Json | undefined;
      if (vrm !== undefined && typeof vrm.humanoid === 'object' && vrm.humanoid !== null) {
        const bones = (vrm.humanoid as Json).humanBones as Json | Json[];
        const entries = Array.isArray(bones) ? bones : Object.values(bones);
        const entry = rng.pick(entries as Json[]);
        entry.node = rng.pick([999, -1, 1.5, 'hips', null, nodes.length]);
        return `VRM human bone node = ${JSON.stringify(entry.node)}`;
      }
      json.extensions = { ...extensions, [rng.pick(['VRMC_vrm', 'VRM'])]: structuredClone(rng.pick(ODD_VALUES)) };
      json.extensionsUsed = Object.keys(json.extensions as Json);
      return 'VRM extension replaced by an odd value';
    }
    case 12: {
      const meshes = list(json, 'meshes');
      const mesh = rng.pick(meshes.length > 0 ? meshes : [{ primitives: [{ attributes: {} }] }]);
      const primitive = rng.pick((mesh.primitives as Json[] | undefined) ?? [{}]);
      const change = rng.int(0, 3);
      if (change === 0) primitive.attributes = { ...((primitive.attributes as Json | undefined) ?? {}), [rng.pick(['POSITION', 'JOINTS_0', 'WEIGHTS_0', 'NORMAL', 'TEXCOORD_0'])]: rng.pick([999, -1, rng.int(0, accessors.length - 1)]) };
      if (change === 1) primitive.indices = rng.pick([999, rng.int(0, accessors.length - 1)]);
      if (change === 2) primitive.mode = rng.pick([99, -1, 0, 3, 6]);
      if (change === 3) primitive.targets = new Array(rng.pick([1, 100, GLTF_LIMITS.arrayItems + 1])).fill({ POSITION: 0 });
      return `primitive change ${change}`;
    }
    case 13: {
      const variant = rng.int(0, 2);
      if (variant === 0) return JSON.stringify({ ...json, extras: 'EXTRAS' }).replace('"EXTRAS"', nestedObjects(rng.pick([10, GLTF_LIMITS.jsonDepth - 2, GLTF_LIMITS.jsonDepth, 1000])));
      if (variant === 1) json.extensionsRequired = [rng.pick(['KHR_draco_mesh_compression', 'EXT_meshopt_compression', 'KHR_mesh_quantization', 'MADE_UP'])];
      else json.asset = rng.pick([{ version: '1.0' }, { version: 2 }, { version: '3.0' }, null, {}]);
      return `top-level change ${variant}`;
    }
    case 14: {
      list(json, 'animations').push({
        samplers: [{ input: rng.pick([0, 999]), output: rng.pick([0, 1, 999]), interpolation: rng.pick(['LINEAR', 'STEP', 'CUBICSPLINE', 'X']) }],
        channels: [{ sampler: rng.pick([0, 1]), target: { node: rng.pick([0, 999, undefined]), path: rng.pick(['rotation', 'translation', 'weights', 'scale', 'x']) } }],
      });
      return 'an animation';
    }
    default: {
      const times = rng.int(1, 3);
      for (let k = 0; k < times; k++) mutateJson(json, rng);
      return `${times} random JSON changes`;
    }
  }
}

/** One attack on the file: its JSON (most cases) or the GLB container and its bytes. */
function attack(base: Base, rng: Rng): { what: string; bytes: Uint8Array } {
  const isGlb = !base.fileName.endsWith('.gltf');
  const roll = rng.next();
  if (roll < 0.6) {
    const json = structuredClone(base.glb.json);
    // A .gltf carries its buffer as a data: URI, also through the attacks that end in text.
    if (!isGlb) (json.buffers as Json[])[0].uri = dataUri(base.glb);
    const changed = attackJson(json, rng);
    const isText = changed.startsWith('{');
    return { what: isText ? 'a number JSON cannot hold or deep extras' : changed, bytes: fileFor(base, isText ? changed : json) };
  }
  if (roll < 0.75) {
    let text = base.jsonText;
    const times = rng.int(1, 2);
    for (let k = 0; k < times; k++) text = mutateJsonText(text, rng);
    return { what: `${times} changes to the JSON text`, bytes: fileFor(base, text) };
  }
  const bytes = base.bytes.slice();
  const editor = createByteEditor(bytes);
  const jsonLength = isGlb ? new DataView(bytes.buffer).getUint32(12, true) : 0;
  const marks = isGlb ? [0, 4, 8, 12, 16, 20, 20 + jsonLength, 28 + jsonLength, bytes.length] : [0, bytes.length];
  // A .gltf is text: its container attacks are cuts, flips and random bytes.
  // Flipped binary data always loads (and loads slowly): half as often as the others.
  switch (isGlb ? rng.pick([0, 1, 2, 3, 4, 5], [2, 2, 1, 2, 2, 2]) : rng.pick([0, 1, 5])) {
    case 0: {
      const cut = rng.next() < 0.7 ? Math.max(0, rng.pick(marks) + rng.int(-1, 1)) : rng.int(0, bytes.length);
      return { what: `cut to ${cut} bytes`, bytes: bytes.slice(0, cut) };
    }
    case 1: {
      const bits = rng.int(1, 6);
      flipBits(editor, rng, bits, 0, isGlb ? 28 + jsonLength : bytes.length);
      return { what: `${bits} bits flipped in the header or JSON`, bytes };
    }
    case 2: {
      // Data corrupted: the structure stays valid, the numbers (positions, matrices, indices) do not.
      const bits = rng.int(1, 64);
      flipBits(editor, rng, bits, isGlb ? 28 + jsonLength : 0, bytes.length);
      return { what: `${bits} bits flipped in the binary data`, bytes };
    }
    case 3: {
      const field = rng.pick([4, 8, 12, 20 + jsonLength]);
      const value = rng.pick(EDGE_U32);
      editor.setU32(field, value);
      return { what: `GLB u32 at ${field} = ${value}`, bytes };
    }
    case 4: {
      // Rechunked: a second JSON or BIN chunk, the BIN chunk first, or an unknown chunk.
      const variant = rng.int(0, 3);
      const glb = packGlb(base.jsonText, base.glb.bin);
      const extra = variant === 0 ? packGlb(JSON.stringify({ asset: { version: '2.0' } }), new Uint8Array(0)).subarray(12) : variant === 1 ? glb.subarray(20 + jsonLength) : new Uint8Array([8, 0, 0, 0, 0x58, 0x58, 0x58, 0x58, 0, 0, 0, 0, 0, 0, 0, 0]);
      const out = variant === 3 ? concat(glb.subarray(0, 12), glb.subarray(20 + jsonLength), glb.subarray(12, 20 + jsonLength)) : concat(glb, extra);
      new DataView(out.buffer).setUint32(8, out.length, true);
      return { what: ['a second JSON chunk', 'a second BIN chunk', 'an unknown chunk', 'BIN before JSON'][variant], bytes: out };
    }
    default: {
      const run = rng.int(1, 32);
      const at = rng.int(0, bytes.length - 1);
      editor.write(at, Array.from({ length: run }, () => rng.int(0, 255)));
      return { what: `${run} random bytes at ${at}`, bytes };
    }
  }
}

/** What is wrong with a loaded avatar, or null: a known kind, a positive hips height, poses that give finite matrices. */
function avatarProblem(avatar: Avatar): string | null {

  if (!['vrm0', 'vrm1', 'hoten', 'mixamo', 'readyPlayerMe'].includes(avatar.kind)) return `unknown kind ${avatar.kind}`;
  if (!Number.isFinite(avatar.hipsHeight)) return `hips height ${avatar.hipsHeight}`;
  const pose = setBoneRotation(setBoneRotation(identityPose(), 'leftLowerArm', [0, 1, 0], -90), 'spine', [0, 1, 0], 10);
  avatar.applyPose(REST_ROOT_POSITION, pose);
  avatar.update(1 / 60);
  avatar.object.updateMatrixWorld(true);
  let bad: string | null = null;
  const scratch = new Matrix4();
  avatar.object.traverse((node) => {
    if (bad === null && !scratch.copy(node.matrixWorld).elements.every(Number.isFinite)) bad = `node "${node.name}" has a world matrix that is not finite after posing`;
  });
  return bad;
}

// Node has no ProgressEvent; three.js's FileLoader makes one per chunk of a fetched data: URI
// (a .gltf's buffer) and would otherwise reject inside its stream and never finish. Browsers have it.
if (typeof globalThis.ProgressEvent === 'undefined') {
  class NodeProgressEvent extends Event {
    readonly lengthComputable: boolean;
    readonly loaded: number;
    readonly total: number;
    constructor(type: string, init: { lengthComputable?: boolean; loaded?: number; total?: number } = {}) {
      super(type);
      this.lengthComputable = init.lengthComputable ?? false;
      this.loaded = init.loaded ?? 0;
      this.total = init.total ?? 0;
    }
  }
  (globalThis as { ProgressEvent?: unknown }).ProgressEvent = NodeProgressEvent;
}

const quiet = { warn: 0, error: 0, log: 0 };
const original = { warn: console.warn, error: console.error, log: console.log };

describe('loadAvatar under fuzzing', () => {
  beforeAll(async () => {
    BASES = await makeBases();
  });
  afterAll(() => {
    Object.assign(console, original);
  });

  it(`must load or refuse with a documented code each of ${CASES.toLocaleString('en')} damaged and hostile avatar files, in time and without allocating what they declare`, { timeout: 120_000 }, async () => {
    const findings: FuzzFinding[] = [];
    const outcomes = new Map<string, number>();
    let slowest = { ms: 0, label: '' };
    let largestAllocation = { bytes: 0, label: '' };
    // three.js and the VRM plugin log what they skip (textures Node cannot decode, unknown extensions): counted, not printed.
    console.warn = () => void quiet.warn++;
    console.error = () => void quiet.error++;
    const totalWeight = BASES.reduce((sum, base) => sum + base.weight, 0);
    // Warm up the loader once per base so the memory baseline includes three.js's own caches.
    for (const base of BASES) (await loadAvatar(base.bytes.slice().buffer, { fileName: base.fileName }).catch(() => null))?.dispose();
    const before = await settledMemory();
    const started = startTiming();

    const indices = caseIndices(CASES);
    for (const index of indices) {
      const rng = caseRng('avatar', index);
      const base = rng.pick(BASES, BASES.map((b) => b.weight / totalWeight));
      const { what, bytes } = attack(base, rng);
      const asFile = rng.next() < 0.1;
      const fileName = rng.next() < 0.05 ? rng.pick(['', 'avatar', 'x.fbx', 'x.GLB', 'x.gltf', 'x.vrm']) : base.fileName;
      const label = caseLabel('avatar', index, `${base.name}${fileName === base.fileName ? '' : ` named "${fileName}"`}: ${what}`);
      const input = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
      const buffersBefore = externalBytes();
      const caseStarted = performance.now();
      let timer: NodeJS.Timeout | undefined;
      const timeout = new Promise<'hang'>((done) => (timer = setTimeout(() => done('hang'), CASE_TIMEOUT_MS)));
      const load = (asFile ? loadAvatar(new File([input], fileName)) : loadAvatar(input, { fileName })).then(
        (avatar) => ({ avatar }),
        (error: unknown) => ({ error }),
      );
      const result = await Promise.race([load, timeout]);
      clearTimeout(timer);
      const ms = performance.now() - caseStarted;
      const allocated = externalBytes() - buffersBefore;
      if (ms > slowest.ms) slowest = { ms, label };
      if (allocated > largestAllocation.bytes) largestAllocation = { bytes: allocated, label };
      if (result === 'hang') {
        findings.push({ label, problem: `neither loaded nor failed within ${CASE_TIMEOUT_MS} ms` });
        continue;
      }
      if ('avatar' in result) {
        let problem: string | null;
        try {
          problem = avatarProblem(result.avatar);
          result.avatar.dispose();
        } catch (error) {
          problem = `posing or disposing it threw ${String(error).slice(0, 200)}${whereThrown(error)}`;
        }
        if (problem !== null) findings.push({ label, problem: `loaded, but ${problem}` });
        else outcomes.set(`loaded ${result.avatar.kind}`, (outcomes.get(`loaded ${result.avatar.kind}`) ?? 0) + 1);
      } else {
        const problem = notCodedError(result.error, AvatarError, CODE_LIST);
        if (problem !== null) findings.push({ label, problem });
        else outcomes.set((result.error as AvatarError).code, (outcomes.get((result.error as AvatarError).code) ?? 0) + 1);
      }
    }

    const time = elapsed(started);
    const after = await settledMemory();
    Object.assign(console, original);
    console.log(
      `avatar fuzz: ${indices.length} cases in ${time}; outcomes ${JSON.stringify(Object.fromEntries(outcomes))}; three.js warnings ${quiet.warn}, errors ${quiet.error}; ` +
        `slowest case ${slowest.ms.toFixed(1)} ms (${slowest.label}); largest allocation in one case ${(largestAllocation.bytes / MIB).toFixed(2)} MiB (${largestAllocation.label}); ` +
        memoryGrowth(before, after),
    );
    expect(findings.length, describeFindings(findings)).toBe(0);
    if (ONLY_CASE === undefined) for (const outcome of ['loaded hoten', 'loaded mixamo', 'loaded vrm1', 'loaded vrm0', ...CODE_LIST.filter((code) => code !== 'TOO_LARGE')]) expect(outcomes.get(outcome) ?? 0, `no case ended in ${outcome}`).toBeGreaterThan(0);
    // Declared sizes go up to 32 GiB; what a case may allocate is a copy of the file and its
    // buffers, plus the zero-filled accessors validateGltf lets through (at most MAX_AVATAR_BYTES).
    expect(largestAllocation.bytes, `largest: ${largestAllocation.label}`).toBeLessThan(MAX_AVATAR_BYTES + 16 * MIB);
    expect(after.heapUsed - before.heapUsed).toBeLessThan(32 * MIB);
    expect(after.arrayBuffers - before.arrayBuffers).toBeLessThan(32 * MIB);
    expect(after.peakRss - before.peakRss).toBeLessThan(512 * MIB);
  });
});
