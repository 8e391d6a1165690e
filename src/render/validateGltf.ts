import { AvatarError } from './avatarError';
import { type AvatarContainer, MAX_AVATAR_BYTES } from './avatarFormat';

/**
 * Structural checks of a glTF 2.0 file before three.js's GLTFLoader sees it. Pure: no DOM, no
 * three.js. GLTFLoader trusts the JSON: a node that is its own descendant makes it recurse
 * until the stack overflows, an accessor without a bufferView makes it allocate count × size
 * zeroed bytes whatever count says, a buffer or image URI in a dropped file makes the page
 * fetch it from wherever it points, and a GLB with two JSON chunks is read by its last one. So
 * the GLB chunks are checked, every index against its array, every byte range against the
 * bytes that hold it, the node hierarchy against cycles and second parents, node transforms
 * for finite numbers, and the sizes against GLTF_LIMITS; the first problem throws AvatarError
 * LOAD_FAILED naming the object (`node 12`, `accessor 3`) and what is wrong.
 *
 * What three.js handles well by itself is left to it (materials, cameras, extensions it does not
 * know: it reports or ignores them).
 */

/** How a file was obtained, for the checks that depend on it. */
export interface ValidateGltfOptions {
  /** Names the file in messages: '"avatar.glb"' or 'the avatar file'. */
  what: string;
  /**
   * The file came without a place to fetch other files from (a picked or dropped file, bytes):
   * every buffer and image must be inside it (the GLB binary chunk, a bufferView or a data: URI).
   */
  selfContained: boolean;
}

const GLB_HEADER_BYTES = 12;
const GLB_CHUNK_HEADER_BYTES = 8;
const CHUNK_JSON = 0x4e4f534a; // 'JSON' little-endian
const CHUNK_BIN = 0x004e4942; // 'BIN\0' little-endian
const COMPONENT_BYTES: Readonly<Record<number, number>> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_COMPONENTS: Readonly<Record<string, number>> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };
const SPARSE_INDEX_TYPES: ReadonlySet<number> = new Set([5121, 5123, 5125]);
/** Material properties that refer to textures are nested this deep at most (material › extension › texture info). */
const MATERIAL_DEPTH = 4;

/**
 * Limits far above any avatar (a VRoid VRM has a few hundred nodes, under a hundred
 * primitives, a hierarchy about 20 deep) and far below what stalls the page: GLTFLoader and
 * three.js make an object per node and per drawn primitive, clone a subtree for each extra
 * place a scene lists it, and walk the hierarchy recursively every frame.
 */
export const GLTF_LIMITS = {
  /** Nesting of arrays and objects anywhere in the JSON (extras included: three.js copies them recursively). */
  jsonDepth: 64,
  /** Entries of any one JSON array. */
  arrayItems: 16_384,
  nodes: 4096,
  /** Levels from a root node down to its deepest descendant. */
  nodeDepth: 128,
  scenes: 16,
  /** Primitives drawn: each node's mesh counts once per node that uses it. */
  drawnPrimitives: 4096,
  /** Morph targets over all primitives, and animation channels over all animations. */
  morphTargets: 16_384,
  animationChannels: 16_384,
} as const;

type Json = Record<string, unknown>;

/**
 * Checks a glTF file (binary or JSON container). Parses its JSON (GLTFLoader parses it again:
 * an avatar's JSON is small next to its buffers).
 *
 * @throws AvatarError LOAD_FAILED naming the first problem found.
 */
export function validateGltf(bytes: ArrayBuffer, container: AvatarContainer, options: ValidateGltfOptions): void {
  const fail = (where: string, problem: string): never => {
    throw new AvatarError('LOAD_FAILED', `Could not read ${options.what} as glTF: ${where === '' ? 'the file' : where} ${problem}. Export it again as glTF 2.0 (.glb keeps textures inside the file).`);
  };
  const { text, binaryChunkBytes } = container === 'glb' ? readGlbChunks(bytes, fail) : { text: new TextDecoder().decode(bytes), binaryChunkBytes: undefined };
  let parsed: unknown;
  try {
    parsed = JSON.parse(text);
  } catch (error) {
    return fail('its JSON', `is not valid (${error instanceof Error ? error.message : String(error)})`);
  }
  if (!isObject(parsed)) return fail('its JSON', 'is not an object');
  const json = parsed;
  checkJsonShape(json, fail);
  const asset = json.asset;
  if (!isObject(asset) || typeof asset.version !== 'string' || !/^2\.\d+$/.test(asset.version)) fail('asset.version', 'is not "2.x" (only glTF 2.0 is read)');

  const collection = (name: string): Json[] => {
    const value = json[name];
    if (value === undefined) return [];
    if (!Array.isArray(value)) return fail(name, 'is not an array');
    value.forEach((item, i) => isObject(item) || fail(`${singular(name)} ${i}`, 'is not an object'));
    return value as Json[];
  };
  const buffers = collection('buffers');
  const bufferViews = collection('bufferViews');
  const accessors = collection('accessors');
  const images = collection('images');
  const textures = collection('textures');
  const samplers = collection('samplers');
  const materials = collection('materials');
  const meshes = collection('meshes');
  const nodes = collection('nodes');
  const skins = collection('skins');
  const scenes = collection('scenes');
  const animations = collection('animations');
  const cameras = collection('cameras');
  if (nodes.length > GLTF_LIMITS.nodes) fail('', `has ${nodes.length} nodes, more than the ${GLTF_LIMITS.nodes} an avatar may have`);
  if (scenes.length > GLTF_LIMITS.scenes) fail('', `has ${scenes.length} scenes, more than the ${GLTF_LIMITS.scenes} an avatar may have`);

  /** Checks that `value` is an index into `items` and returns it. */
  const reference = (value: unknown, items: readonly unknown[], what: string, where: string): number => {
    if (!Number.isInteger(value) || (value as number) < 0 || (value as number) >= items.length) {
      fail(where, `refers to ${what} ${JSON.stringify(value) ?? 'undefined'}, which does not exist (the file has ${items.length})`);
    }
    return value as number;
  };
  const optionalReference = (value: unknown, items: readonly unknown[], what: string, where: string): void => {
    if (value !== undefined) reference(value, items, what, where);
  };
  const wholeNumber = (value: unknown, fallback: number, minimum: number, where: string): number => {
    if (value === undefined) return fallback;
    if (!Number.isSafeInteger(value) || (value as number) < minimum) fail(where, `is ${JSON.stringify(value)}, not an integer ≥ ${minimum}`);
    return value as number;
  };
  const checkUri = (uri: unknown, where: string): number | undefined => {
    if (typeof uri !== 'string') return fail(`${where}.uri`, 'is not a string');
    if (uri.startsWith('data:')) {
      const comma = uri.indexOf(',');
      if (comma < 0) fail(`${where}.uri`, 'is a data: URI without data');
      const data = uri.slice(comma + 1);
      // Base64 payloads decode to 3 bytes per 4 characters; anything else is percent-encoded text, one byte per character at most.
      return uri.slice(0, comma).endsWith(';base64') ? Math.floor((data.replace(/=+$/, '').length * 3) / 4) : data.length;
    }
    if (options.selfContained) fail(where, `refers to the file "${uri.slice(0, 80)}", which is not inside this file (a picked file cannot bring others with it)`);
    return undefined;
  };

  buffers.forEach((buffer, i) => {
    const where = `buffer ${i}`;
    const byteLength = wholeNumber(buffer.byteLength, -1, 1, `${where}.byteLength`);
    if (byteLength < 0) fail(`${where}.byteLength`, 'is missing');
    if (buffer.uri === undefined) {
      if (i !== 0 || binaryChunkBytes === undefined) fail(where, 'has no uri and is not the binary chunk of a .glb');
      else if (byteLength > binaryChunkBytes) fail(where, `declares ${byteLength} bytes, but the binary chunk holds ${binaryChunkBytes}`);
    } else {
      const available = checkUri(buffer.uri, where);
      if (available !== undefined && byteLength > available) fail(where, `declares ${byteLength} bytes, but its data: URI holds at most ${available}`);
    }
  });
  bufferViews.forEach((view, i) => {
    const where = `bufferView ${i}`;
    const buffer = buffers[reference(view.buffer, buffers, 'buffer', `${where}.buffer`)];
    const byteOffset = wholeNumber(view.byteOffset, 0, 0, `${where}.byteOffset`);
    const byteLength = wholeNumber(view.byteLength, -1, 1, `${where}.byteLength`);
    if (byteLength < 0) fail(`${where}.byteLength`, 'is missing');
    if (byteOffset + byteLength > (buffer.byteLength as number)) fail(where, `(bytes ${byteOffset}–${byteOffset + byteLength}) runs past the end of its ${buffer.byteLength as number}-byte buffer`);
    const stride = wholeNumber(view.byteStride, 4, 4, `${where}.byteStride`);
    if (stride > 252 || stride % 4 !== 0) fail(`${where}.byteStride`, `is ${stride}, not a multiple of 4 in 4–252`);
  });
  // Accessors without a bufferView are allocated zero-filled: together they may not exceed what a file may hold.
  let zeroFilledBytes = 0;
  accessors.forEach((accessor, i) => {
    const where = `accessor ${i}`;
    const componentBytes = COMPONENT_BYTES[accessor.componentType as number];
    if (componentBytes === undefined) fail(`${where}.componentType`, `is ${JSON.stringify(accessor.componentType)}, not a glTF component type`);
    const components = typeof accessor.type === 'string' && Object.hasOwn(TYPE_COMPONENTS, accessor.type) ? TYPE_COMPONENTS[accessor.type] : fail(`${where}.type`, `is ${JSON.stringify(accessor.type)}, not SCALAR, VEC2–4 or MAT2–4`);
    const count = wholeNumber(accessor.count, 0, 1, `${where}.count`);
    if (count < 1) fail(`${where}.count`, 'is missing');
    const elementBytes = componentBytes * components;
    for (const bound of ['min', 'max'] as const) {
      const values = accessor[bound];
      if (values !== undefined && (!Array.isArray(values) || values.length !== components || !values.every(Number.isFinite))) fail(`${where}.${bound}`, `is not ${components} finite numbers`);
    }
    if (accessor.bufferView === undefined) {
      zeroFilledBytes += count * elementBytes;
      if (zeroFilledBytes > MAX_AVATAR_BYTES) fail(where, `declares ${count} elements without data: more than a ${MAX_AVATAR_BYTES}-byte file can describe`);
    } else {
      const view = bufferViews[reference(accessor.bufferView, bufferViews, 'bufferView', `${where}.bufferView`)];
      const byteOffset = wholeNumber(accessor.byteOffset, 0, 0, `${where}.byteOffset`);
      if (byteOffset % componentBytes !== 0) fail(`${where}.byteOffset`, `is ${byteOffset}, not a multiple of its ${componentBytes}-byte components`);
      const stride = (view.byteStride as number | undefined) ?? elementBytes;
      if (stride < elementBytes) fail(where, `has ${elementBytes}-byte elements, longer than the ${stride}-byte stride of its bufferView`);
      const needed = byteOffset + (count - 1) * stride + elementBytes;
      if (needed > (view.byteLength as number)) fail(where, `needs ${needed} bytes for ${count} elements, but its bufferView holds ${view.byteLength as number}`);
    }
    if (accessor.sparse !== undefined) {
      const sparse = isObject(accessor.sparse) ? accessor.sparse : fail(`${where}.sparse`, 'is not an object');
      const sparseCount = wholeNumber(sparse.count, 0, 1, `${where}.sparse.count`);
      if (sparseCount < 1 || sparseCount > count) fail(`${where}.sparse.count`, `is ${JSON.stringify(sparse.count)}, not 1–${count}`);
      const indices = isObject(sparse.indices) ? sparse.indices : fail(`${where}.sparse.indices`, 'is not an object');
      const values = isObject(sparse.values) ? sparse.values : fail(`${where}.sparse.values`, 'is not an object');
      if (!SPARSE_INDEX_TYPES.has(indices.componentType as number)) fail(`${where}.sparse.indices.componentType`, 'is not an unsigned integer type');
      const ranges: Array<[Json, number, string]> = [[indices, sparseCount * COMPONENT_BYTES[indices.componentType as number], 'indices'], [values, sparseCount * elementBytes, 'values']];
      for (const [part, bytesNeeded, name] of ranges) {
        const view = bufferViews[reference(part.bufferView, bufferViews, 'bufferView', `${where}.sparse.${name}.bufferView`)];
        const needed = wholeNumber(part.byteOffset, 0, 0, `${where}.sparse.${name}.byteOffset`) + bytesNeeded;
        if (needed > (view.byteLength as number)) fail(`${where}.sparse.${name}`, `needs ${needed} bytes, but its bufferView holds ${view.byteLength as number}`);
      }
    }
  });
  images.forEach((image, i) => {
    const where = `image ${i}`;
    if (image.bufferView !== undefined) reference(image.bufferView, bufferViews, 'bufferView', `${where}.bufferView`);
    else if (image.uri !== undefined) checkUri(image.uri, where);
    else fail(where, 'has neither a uri nor a bufferView');
  });
  textures.forEach((texture, i) => {
    optionalReference(texture.source, images, 'image', `texture ${i}.source`);
    optionalReference(texture.sampler, samplers, 'sampler', `texture ${i}.sampler`);
    if (isObject(texture.extensions)) {
      for (const [name, extension] of Object.entries(texture.extensions)) {
        if (isObject(extension)) optionalReference(extension.source, images, 'image', `texture ${i}.extensions.${name}.source`);
      }
    }
  });
  materials.forEach((material, i) => checkTextureReferences(material, MATERIAL_DEPTH, `material ${i}`, (value, where) => reference(value, textures, 'texture', where)));
  let morphTargets = 0;
  meshes.forEach((mesh, i) => {
    const where = `mesh ${i}`;
    if (!Array.isArray(mesh.primitives) || mesh.primitives.length === 0) fail(`${where}.primitives`, 'is not a non-empty array');
    (mesh.primitives as unknown[]).forEach((primitive, p) => {
      const at = `${where}.primitives[${p}]`;
      if (!isObject(primitive) || !isObject(primitive.attributes)) return fail(at, 'has no attributes object');
      const attributeSets = [primitive.attributes, ...(Array.isArray(primitive.targets) ? primitive.targets : primitive.targets === undefined ? [] : fail(`${at}.targets`, 'is not an array'))];
      morphTargets += attributeSets.length - 1;
      if (morphTargets > GLTF_LIMITS.morphTargets) fail(at, `brings the morph targets to more than ${GLTF_LIMITS.morphTargets}`);
      attributeSets.forEach((attributes, set) => {
        if (!isObject(attributes)) fail(`${at}.targets[${set - 1}]`, 'is not an object');
        for (const [name, value] of Object.entries(attributes as Json)) reference(value, accessors, 'accessor', `${at}${set === 0 ? '' : `.targets[${set - 1}]`}.${name}`);
      });
      optionalReference(primitive.indices, accessors, 'accessor', `${at}.indices`);
      optionalReference(primitive.material, materials, 'material', `${at}.material`);
    });
  });
  const parent = checkNodes(nodes, { meshes, skins, cameras }, reference, fail);
  let drawnPrimitives = 0;
  nodes.forEach((node, i) => {
    if (node.mesh === undefined) return;
    drawnPrimitives += (meshes[node.mesh as number].primitives as unknown[]).length;
    if (drawnPrimitives > GLTF_LIMITS.drawnPrimitives) fail(`node ${i}`, `brings the primitives drawn to more than ${GLTF_LIMITS.drawnPrimitives}`);
  });
  skins.forEach((skin, i) => {
    const where = `skin ${i}`;
    if (!Array.isArray(skin.joints) || skin.joints.length === 0) fail(`${where}.joints`, 'is not a non-empty array');
    (skin.joints as unknown[]).forEach((joint, j) => reference(joint, nodes, 'node', `${where}.joints[${j}]`));
    optionalReference(skin.skeleton, nodes, 'node', `${where}.skeleton`);
    if (skin.inverseBindMatrices !== undefined) {
      const matrices = accessors[reference(skin.inverseBindMatrices, accessors, 'accessor', `${where}.inverseBindMatrices`)];
      if (matrices.type !== 'MAT4' || (matrices.count as number) < (skin.joints as unknown[]).length) fail(`${where}.inverseBindMatrices`, `is not one MAT4 per joint (${(skin.joints as unknown[]).length})`);
    }
  });
  scenes.forEach((scene, i) => {
    if (scene.nodes === undefined) return;
    if (!Array.isArray(scene.nodes)) return fail(`scene ${i}.nodes`, 'is not an array');
    // Roots, each once: GLTFLoader clones a whole subtree for every other place it is listed.
    const listed = new Set<number>();
    scene.nodes.forEach((value, n) => {
      const node = reference(value, nodes, 'node', `scene ${i}.nodes[${n}]`);
      if (parent[node] !== -1) fail(`scene ${i}.nodes[${n}]`, `is node ${node}, a child of node ${parent[node]}, not a root`);
      if (listed.has(node)) fail(`scene ${i}.nodes[${n}]`, `lists node ${node} a second time`);
      listed.add(node);
    });
  });
  if (scenes.length === 0) fail('', 'has no scene');
  optionalReference(json.scene, scenes, 'scene', 'scene');
  let animationChannels = 0;
  animations.forEach((animation, i) => {
    const where = `animation ${i}`;
    const animationSamplers = Array.isArray(animation.samplers) ? animation.samplers : fail(`${where}.samplers`, 'is not an array');
    const channels = Array.isArray(animation.channels) ? animation.channels : fail(`${where}.channels`, 'is not an array');
    animationChannels += channels.length;
    if (animationChannels > GLTF_LIMITS.animationChannels) fail(where, `brings the animation channels to more than ${GLTF_LIMITS.animationChannels}`);
    animationSamplers.forEach((sampler, s) => {
      if (!isObject(sampler)) return fail(`${where}.samplers[${s}]`, 'is not an object');
      reference(sampler.input, accessors, 'accessor', `${where}.samplers[${s}].input`);
      reference(sampler.output, accessors, 'accessor', `${where}.samplers[${s}].output`);
    });
    channels.forEach((channel, c) => {
      if (!isObject(channel) || !isObject(channel.target)) return fail(`${where}.channels[${c}]`, 'has no target object');
      reference(channel.sampler, animationSamplers, 'sampler', `${where}.channels[${c}].sampler`);
      optionalReference(channel.target.node, nodes, 'node', `${where}.channels[${c}].target.node`);
    });
  });
}

/** Splits a GLB into its JSON text and the length of its binary chunk, as GLTFLoader reads them. */
function readGlbChunks(bytes: ArrayBuffer, fail: (where: string, problem: string) => never): { text: string; binaryChunkBytes: number | undefined } {
  if (bytes.byteLength < GLB_HEADER_BYTES + GLB_CHUNK_HEADER_BYTES) fail('', `is ${bytes.byteLength} bytes, too short for a .glb header and its JSON chunk`);
  const view = new DataView(bytes);
  const version = view.getUint32(4, true);
  if (version !== 2) fail('', `is binary glTF version ${version}; only version 2 is read`);
  const length = view.getUint32(8, true);
  if (length > bytes.byteLength || length < GLB_HEADER_BYTES + GLB_CHUNK_HEADER_BYTES) fail('its header', `gives a length of ${length} bytes, but the file has ${bytes.byteLength}`);
  let text: string | undefined;
  let binaryChunkBytes: number | undefined;
  // GLTFLoader takes the last JSON and the last BIN chunk it meets: exactly one of each (BIN optional) leaves no doubt which is read.
  for (let at = GLB_HEADER_BYTES, chunk = 0; at < length; chunk++) {
    if (at + GLB_CHUNK_HEADER_BYTES > length) fail(`chunk ${chunk}`, `starts at byte ${at}, too close to the end (${length}) for a chunk header`);
    const chunkBytes = view.getUint32(at, true);
    const type = view.getUint32(at + 4, true);
    const start = at + GLB_CHUNK_HEADER_BYTES;
    if (start + chunkBytes > length) fail(`chunk ${chunk}`, `(bytes ${start}–${start + chunkBytes}) runs past the end of the ${length}-byte file`);
    if (chunk === 0 && type !== CHUNK_JSON) fail('chunk 0', 'is not the JSON chunk');
    if (type === CHUNK_JSON) {
      if (text !== undefined) fail(`chunk ${chunk}`, 'is a second JSON chunk');
      text = new TextDecoder().decode(new Uint8Array(bytes, start, chunkBytes));
    } else if (type === CHUNK_BIN) {
      if (binaryChunkBytes !== undefined) fail(`chunk ${chunk}`, 'is a second binary chunk');
      binaryChunkBytes = chunkBytes;
    }
    at = start + chunkBytes;
  }
  return { text: text as string, binaryChunkBytes };
}

type Reference = (value: unknown, items: readonly unknown[], what: string, where: string) => number;

/**
 * Nodes: references, finite transforms, and a forest no deeper than GLTF_LIMITS.nodeDepth: no
 * node is its own child, none has two parents, no chain of children comes back to where it
 * started. Returns each node's parent (−1 for a root).
 */
function checkNodes(nodes: readonly Json[], refs: { meshes: readonly Json[]; skins: readonly Json[]; cameras: readonly Json[] }, reference: Reference, fail: (where: string, problem: string) => never): Int32Array {
  const parent = new Int32Array(nodes.length).fill(-1);
  const transforms = [['translation', 3], ['rotation', 4], ['scale', 3], ['matrix', 16]] as const;
  nodes.forEach((node, i) => {
    const where = `node ${i}`;
    if (node.mesh !== undefined) reference(node.mesh, refs.meshes, 'mesh', `${where}.mesh`);
    if (node.skin !== undefined) reference(node.skin, refs.skins, 'skin', `${where}.skin`);
    if (node.camera !== undefined) reference(node.camera, refs.cameras, 'camera', `${where}.camera`);
    for (const [key, size] of transforms) {
      const value = node[key];
      if (value !== undefined && (!Array.isArray(value) || value.length !== size || !value.every(Number.isFinite))) fail(`${where}.${key}`, `is not ${size} finite numbers`);
    }
    if (node.weights !== undefined && (!Array.isArray(node.weights) || !node.weights.every(Number.isFinite))) fail(`${where}.weights`, 'is not an array of finite numbers');
    if (node.children === undefined) return;
    if (!Array.isArray(node.children)) return fail(`${where}.children`, 'is not an array');
    node.children.forEach((value, c) => {
      const child = reference(value, nodes, 'node', `${where}.children[${c}]`);
      if (child === i) fail(where, 'lists itself as its own child');
      if (parent[child] !== -1) fail(`node ${child}`, `is a child of both node ${parent[child]} and node ${i}; each node may have one parent`);
      parent[child] = i;
    });
  });
  // With one parent at most, a cycle is a walk up the parents that meets itself. Each walk
  // stops at a node already placed, so every node is visited once; depths are filled in on the way back.
  const state = new Uint8Array(nodes.length); // 0 not seen, 1 on the current walk, 2 placed (depth known)
  const depth = new Int32Array(nodes.length);
  const walk: number[] = [];
  for (let start = 0; start < nodes.length; start++) {
    let node = start;
    while (node !== -1 && state[node] === 0) {
      state[node] = 1;
      walk.push(node);
      node = parent[node];
    }
    if (node !== -1 && state[node] === 1) fail(`node ${node}`, `is its own ancestor (${cycleText(node, parent)}, parent to child); the node hierarchy must be a tree`);
    let level = node === -1 ? 0 : depth[node];
    for (let k = walk.length - 1; k >= 0; k--) {
      level++;
      if (level > GLTF_LIMITS.nodeDepth) fail(`node ${walk[k]}`, `is ${level} levels below its root, deeper than the ${GLTF_LIMITS.nodeDepth} an avatar may nest`);
      depth[walk[k]] = level;
      state[walk[k]] = 2;
    }
    walk.length = 0;
  }
  return parent;
}

/** "3 → 5 → 3": the cycle through `node`, parent to child, shortened when long. */
function cycleText(node: number, parent: Int32Array): string {
  // Walking up the parents from `node` lists the cycle child to parent; reversed, it reads parent to child.
  const ancestors: number[] = [];
  for (let current = parent[node]; current !== node && ancestors.length < 8; current = parent[current]) ancestors.push(current);
  const shown = ancestors.reverse().map(String);
  if (ancestors.length === 8) shown.unshift('…');
  return [String(node), ...shown, String(node)].join(' → ');
}

/** Nesting depth and array lengths of the whole JSON, walked without recursion (the JSON may be deeper than the stack). */
function checkJsonShape(json: Json, fail: (where: string, problem: string) => never): void {
  const stack: Array<{ value: unknown; depth: number }> = [{ value: json, depth: 1 }];
  while (stack.length > 0) {
    const { value, depth } = stack.pop()!;
    if (depth > GLTF_LIMITS.jsonDepth) fail('its JSON', `nests arrays and objects more than ${GLTF_LIMITS.jsonDepth} levels deep`);
    if (Array.isArray(value) && value.length > GLTF_LIMITS.arrayItems) fail('its JSON', `has an array of ${value.length} entries, more than the ${GLTF_LIMITS.arrayItems} an avatar may have`);
    for (const child of Object.values(value as Json)) if (typeof child === 'object' && child !== null) stack.push({ value: child, depth: depth + 1 });
  }
}

/** Every `…Texture: { index }` inside a material (its extensions included) must name a texture. */
function checkTextureReferences(value: Json, depth: number, where: string, check: (index: unknown, where: string) => unknown): void {
  for (const [key, child] of Object.entries(value)) {
    if (!isObject(child)) continue;
    if (key.endsWith('Texture') && 'index' in child) check(child.index, `${where}.${key}.index`);
    else if (depth > 1) checkTextureReferences(child, depth - 1, `${where}.${key}`, check);
  }
}

function isObject(value: unknown): value is Json {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** 'bufferViews' → 'bufferView', for messages. */
function singular(name: string): string {
  return name === 'meshes' ? 'mesh' : name.slice(0, -1);
}
