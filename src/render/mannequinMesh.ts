import { BONE_MIRROR } from '../skeleton/canonicalSkeleton';
import { MANNEQUIN_PARTS, type MannequinMaterial, type MannequinPart } from './mannequinParts';
import { buildTube, type TubeMesh, type VertexWeights } from './mannequinTube';

/** Most joints a glTF vertex may be bound to (one JOINTS_0 / WEIGHTS_0 pair). */
export const MAX_WEIGHTS_PER_VERTEX = 4;

/**
 * One primitive of the mannequin, ready for glTF accessors.
 *
 * Layouts: positions [n×3] metres (rest T-pose, canonical space); normals [n×3] unit;
 * joints [n×4] canonical bone indices (CANONICAL_BONES order = the skin's joint order);
 * weights [n×4] unsigned bytes that sum to exactly 255 per vertex (normalized in glTF);
 * indices [m×3] counter-clockwise seen from outside.
 */
export interface MannequinPrimitive {
  readonly material: MannequinMaterial;
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  readonly joints: Uint8Array;
  readonly weights: Uint8Array;
  readonly indices: Uint16Array;
}

/** The right-side copy of a left part: x → −x, bones swapped, triangles re-wound. */
function mirrorMesh(mesh: TubeMesh): TubeMesh {
  const positions = mesh.positions.map((value, i) => (i % 3 === 0 ? -value : value));
  const indices: number[] = [];
  for (let t = 0; t < mesh.indices.length; t += 3) indices.push(mesh.indices[t], mesh.indices[t + 2], mesh.indices[t + 1]);
  const weights = mesh.weights.map((pairs): VertexWeights => pairs.map(([bone, weight]) => [BONE_MIRROR[bone], weight] as const));
  return { positions, indices, weights };
}

/** Area-weighted smooth normals of one connected part. */
function smoothNormals(mesh: TubeMesh): number[] {
  const p = mesh.positions;
  const normals = new Array<number>(p.length).fill(0);
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const a = mesh.indices[t] * 3;
    const b = mesh.indices[t + 1] * 3;
    const c = mesh.indices[t + 2] * 3;
    const e1x = p[b] - p[a];
    const e1y = p[b + 1] - p[a + 1];
    const e1z = p[b + 2] - p[a + 2];
    const e2x = p[c] - p[a];
    const e2y = p[c + 1] - p[a + 1];
    const e2z = p[c + 2] - p[a + 2];
    // The unnormalized cross product weighs each face by twice its area.
    const nx = e1y * e2z - e1z * e2y;
    const ny = e1z * e2x - e1x * e2z;
    const nz = e1x * e2y - e1y * e2x;
    for (const v of [a, b, c]) {
      normals[v] += nx;
      normals[v + 1] += ny;
      normals[v + 2] += nz;
    }
  }
  for (let v = 0; v < normals.length; v += 3) {
    const length = Math.hypot(normals[v], normals[v + 1], normals[v + 2]) || 1;
    normals[v] /= length;
    normals[v + 1] /= length;
    normals[v + 2] /= length;
  }
  return normals;
}

/**
 * Keeps the four largest weights, merges repeated bones and quantizes to bytes summing to 255,
 * the rounding remainder going to the largest weight (glTF requires normalized weights).
 */
export function quantizeWeights(pairs: VertexWeights, outJoints: Uint8Array, outWeights: Uint8Array, offset: number): void {
  const merged = new Map<number, number>();
  for (const [bone, weight] of pairs) if (weight > 0) merged.set(bone, (merged.get(bone) ?? 0) + weight);
  const sorted = [...merged.entries()].sort((a, b) => b[1] - a[1] || a[0] - b[0]).slice(0, MAX_WEIGHTS_PER_VERTEX);
  if (sorted.length === 0) throw new Error('mannequin vertex without skin weights: every part must bind each vertex to a bone');
  const total = sorted.reduce((sum, [, weight]) => sum + weight, 0);
  let used = 0;
  for (let k = 0; k < MAX_WEIGHTS_PER_VERTEX; k++) {
    const entry = sorted[k];
    const quantized = entry === undefined ? 0 : Math.round((entry[1] / total) * 255);
    outJoints[offset + k] = entry === undefined ? 0 : entry[0];
    outWeights[offset + k] = quantized;
    used += quantized;
  }
  outWeights[offset] += 255 - used;
}

/** Builds the mannequin's primitives, one per material. Deterministic; allocates. */
export function buildMannequinMesh(parts: readonly MannequinPart[] = MANNEQUIN_PARTS): MannequinPrimitive[] {
  const byMaterial = new Map<MannequinMaterial, TubeMesh[]>();
  for (const part of parts) {
    const mesh = buildTube(part.tube);
    const list = byMaterial.get(part.material) ?? [];
    list.push(mesh);
    if (part.mirrored) list.push(mirrorMesh(mesh));
    byMaterial.set(part.material, list);
  }
  const primitives: MannequinPrimitive[] = [];
  for (const material of ['body', 'joint'] as const) {
    const meshes = byMaterial.get(material);
    if (meshes === undefined) continue;
    const vertexCount = meshes.reduce((sum, mesh) => sum + mesh.positions.length / 3, 0);
    if (vertexCount > 0xffff) throw new Error(`mannequin ${material} primitive has ${vertexCount} vertices; 16-bit indices hold at most 65535`);
    const indexCount = meshes.reduce((sum, mesh) => sum + mesh.indices.length, 0);
    const positions = new Float32Array(vertexCount * 3);
    const normals = new Float32Array(vertexCount * 3);
    const joints = new Uint8Array(vertexCount * 4);
    const weights = new Uint8Array(vertexCount * 4);
    const indices = new Uint16Array(indexCount);
    let vertexBase = 0;
    let indexBase = 0;
    for (const mesh of meshes) {
      positions.set(mesh.positions, vertexBase * 3);
      normals.set(smoothNormals(mesh), vertexBase * 3);
      mesh.weights.forEach((pairs, v) => quantizeWeights(pairs, joints, weights, (vertexBase + v) * 4));
      for (let i = 0; i < mesh.indices.length; i++) indices[indexBase + i] = vertexBase + mesh.indices[i];
      vertexBase += mesh.positions.length / 3;
      indexBase += mesh.indices.length;
    }
    primitives.push({ material, positions, normals, joints, weights, indices });
  }
  return primitives;
}
