import { Matrix4, type Object3D, Quaternion, Vector3 } from 'three';
import {
  BONE_COUNT,
  BONE_INDEX,
  BONE_PARENT,
  CANONICAL_BONES,
  type CanonicalBoneName,
  REST_END_SITES,
  REST_OFFSETS,
  REST_ROOT_POSITION,
} from '../skeleton/canonicalSkeleton';
import { forwardKinematics } from '../skeleton/forwardKinematics';

/**
 * Drives an avatar skeleton with canonical poses.
 *
 * All "world" rotations here are relative to the avatar's root object (the object the app adds
 * to the scene), so whatever the app does above it (mirror, placement) does not matter.
 *
 * Canonical rest world rotations are the identity (the canonical rest is a T-pose with identity
 * rotations), so a canonical pose gives each bone c a world rotation Wc that rotates its rest
 * direction d_c into the posed direction. An avatar bone a bound to c has its own rest world
 * rotation R_a, and its rest direction d_a (head → child head) may differ from d_c (A-pose arms).
 * A swing S_a, the shortest rotation taking d_a onto d_c, fixes that, and the posed world rotation
 * of the avatar bone is
 *
 *     P_a = Wc · S_a · R_a          (for a T-pose avatar S_a = I, so P_a = Wc · R_a)
 *
 * so P_a rotates the avatar's rest direction onto Wc · d_c, where the canonical pose puts it.
 * The local rotation written to the bone is L_a = P_parent⁻¹ · P_a, with P_parent the posed world
 * rotation of the avatar's actual parent node (bones without a canonical counterpart, e.g. a
 * missing upperChest or twist bones, keep their rest local rotation and pass it on:
 * P = P_parent · L_rest). Nodes that are neither bound nor ancestors of a bound bone (fingers)
 * are never touched, so they keep the pose the avatar was modelled in.
 *
 * Swing rules (SWING_RULE): arms and legs get their own swing (A-pose arms, splayed legs);
 * hands copy the forearm's swing so a hand hanging with an A-pose arm comes up with it; the
 * trunk, neck, head, shoulders, feet and toes get none: their directions differ between
 * skeletons by anatomy, not by pose, and straightening them would bend a spine, tilt a head or
 * lift a sole off the floor at rest.
 */
export type SwingRule = 'own' | 'parent' | 'none';

export const SWING_RULE: Readonly<Record<CanonicalBoneName, SwingRule>> = Object.freeze({
  hips: 'none',
  spine: 'none',
  chest: 'none',
  upperChest: 'none',
  neck: 'none',
  head: 'none',
  leftShoulder: 'none',
  leftUpperArm: 'own',
  leftLowerArm: 'own',
  leftHand: 'parent',
  rightShoulder: 'none',
  rightUpperArm: 'own',
  rightLowerArm: 'own',
  rightHand: 'parent',
  leftUpperLeg: 'own',
  leftLowerLeg: 'own',
  leftFoot: 'none',
  leftToes: 'none',
  rightUpperLeg: 'own',
  rightLowerLeg: 'own',
  rightFoot: 'none',
  rightToes: 'none',
});

/** Canonical bone → the avatar node that it drives. `hips` is required. */
export type RetargetBones = Readonly<Partial<Record<CanonicalBoneName, Object3D>>>;

/** Canonical hips height in the rest pose, metres. */
export const CANONICAL_HIPS_HEIGHT = REST_ROOT_POSITION[1];

// Module-level scratch: apply() allocates nothing.
const parentWorld = new Quaternion();
const posed = new Quaternion();
const scratch = new Quaternion();
const hipsTarget = new Vector3();

/** A canonical-pose driver for one avatar skeleton (see the module comment for the recipe). */
export class PoseRetarget {
  /** Avatar hips height above the root's origin in the rest pose, metres. */
  readonly hipsHeight: number;
  /** avatar hips height / canonical hips height: scales the root position. */
  readonly scale: number;

  private readonly nodes: Object3D[] = [];
  /** Per driven node: canonical bone index, or −1 for an ancestor that only passes rotation on. */
  private readonly canonical: Int16Array;
  /** Per driven node: index of its parent in `nodes`, or −1 when the parent is the root. */
  private readonly parentSlot: Int16Array;
  /** Per driven node [n×4]: rest local rotation, and S_a · R_a (swing times rest world). */
  private readonly restLocal: Float64Array;
  private readonly swungRest: Float64Array;
  /** Per driven node [n×4]: posed world rotation of the current frame. */
  private readonly posedWorld: Float64Array;
  private readonly hips: Object3D;
  private readonly hipsRestPosition = new Vector3();
  /** Root space → the hips' parent space, at rest (the hips' ancestors are never translated). */
  private readonly hipsParentInverse = new Matrix4();
  /** Canonical FK scratch: [B×3] positions (unused), [B×4] world rotations Wc. */
  private readonly canonicalPositions = new Float64Array(BONE_COUNT * 3);
  private readonly canonicalWorld = new Float64Array(BONE_COUNT * 4);

  /**
   * Measures the avatar's rest pose. Call it with the avatar in its rest pose. Allocates.
   *
   * @param root the avatar's root object; every bone must be a descendant.
   * @param bones canonical bone → avatar node.
   */
  constructor(root: Object3D, bones: RetargetBones) {
    const hips = bones.hips;
    if (hips === undefined) throw new Error('PoseRetarget needs a hips bone: the root position is applied to it');
    this.hips = hips;
    root.updateWorldMatrix(true, true);
    const rootInverse = new Matrix4().copy(root.matrixWorld).invert();
    const relative = (node: Object3D): Matrix4 => new Matrix4().multiplyMatrices(rootInverse, node.matrixWorld);

    const bound = new Map<Object3D, number>();
    for (const name of CANONICAL_BONES) {
      const node = bones[name];
      if (node !== undefined) bound.set(node, BONE_INDEX[name]);
    }
    const tracked = new Set<Object3D>();
    for (const node of bound.keys()) {
      let current: Object3D | null = node;
      while (current !== null && current !== root) {
        tracked.add(current);
        current = current.parent;
      }
      if (current !== root) throw new Error(`PoseRetarget: bone "${node.name}" is not a descendant of the avatar root "${root.name}"`);
    }
    root.traverse((node) => {
      if (tracked.has(node)) this.nodes.push(node);
    });

    const n = this.nodes.length;
    this.canonical = new Int16Array(n);
    this.parentSlot = new Int16Array(n);
    this.restLocal = new Float64Array(n * 4);
    this.swungRest = new Float64Array(n * 4);
    this.posedWorld = new Float64Array(n * 4);
    const restPositions = this.nodes.map((node) => new Vector3().setFromMatrixPosition(relative(node)));
    const slotOf = new Map(this.nodes.map((node, slot) => [node, slot]));
    const boneSlot = new Int16Array(BONE_COUNT).fill(-1);
    this.nodes.forEach((node, slot) => {
      this.canonical[slot] = bound.get(node) ?? -1;
      if (this.canonical[slot] >= 0) boneSlot[this.canonical[slot]] = slot;
      this.parentSlot[slot] = node.parent === null ? -1 : (slotOf.get(node.parent) ?? -1);
      node.quaternion.toArray(this.restLocal, slot * 4);
    });

    // Swings first (a hand copies its forearm's), then S_a · R_a per bound node.
    const swing = Array.from({ length: BONE_COUNT }, () => new Quaternion());
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const slot = boneSlot[bone];
      const rule = SWING_RULE[CANONICAL_BONES[bone]];
      if (slot < 0 || rule === 'none') continue;
      if (rule === 'parent') {
        swing[bone].copy(swing[BONE_PARENT[bone]]);
        continue;
      }
      const avatarDirection = this.restDirection(slot, bone, boneSlot, restPositions, relative);
      if (avatarDirection === null) continue;
      const canonicalDirection = new Vector3().fromArray(REST_END_SITES, bone * 3).normalize();
      swing[bone].setFromUnitVectors(avatarDirection, canonicalDirection);
    }
    const restWorld = new Quaternion();
    const scale = new Vector3();
    const position = new Vector3();
    this.nodes.forEach((node, slot) => {
      relative(node).decompose(position, restWorld, scale);
      const bone = this.canonical[slot];
      if (bone >= 0) restWorld.premultiply(swing[bone]);
      restWorld.toArray(this.swungRest, slot * 4);
    });

    this.hipsRestPosition.copy(hips.position);
    this.hipsParentInverse.copy(hips.parent === null ? new Matrix4() : relative(hips.parent)).invert();
    this.hipsHeight = restPositions[slotOf.get(hips) ?? 0].y;
    this.scale = this.hipsHeight / CANONICAL_HIPS_HEIGHT;
  }

  /** Unit rest direction (root space) of a bound node towards its canonical child, else its children's mean; null if none. */
  private restDirection(slot: number, bone: number, boneSlot: Int16Array, restPositions: Vector3[], relative: (node: Object3D) => Matrix4): Vector3 | null {
    const childBone = canonicalMainChild(bone);
    const target = new Vector3();
    if (childBone >= 0 && boneSlot[childBone] >= 0) {
      target.copy(restPositions[boneSlot[childBone]]);
    } else {
      const children = this.nodes[slot].children;
      if (children.length === 0) return null;
      for (const child of children) target.add(new Vector3().setFromMatrixPosition(relative(child)));
      target.divideScalar(children.length);
    }
    const direction = target.sub(restPositions[slot]);
    return direction.lengthSq() < 1e-12 ? null : direction.normalize();
  }

  /**
   * Poses the avatar. Allocation-free.
   *
   * @param rootPosition [3] canonical hips position, metres (scaled by `scale` for this avatar).
   * @param rotations [B×4] canonical local rotations x,y,z,w (CANONICAL_BONES order); not modified.
   */
  apply(rootPosition: ArrayLike<number>, rotations: ArrayLike<number>): void {
    forwardKinematics(rotations, rootPosition, REST_OFFSETS, this.canonicalPositions, this.canonicalWorld);
    const world = this.canonicalWorld;
    for (let slot = 0; slot < this.nodes.length; slot++) {
      const parent = this.parentSlot[slot];
      if (parent < 0) parentWorld.identity();
      else parentWorld.fromArray(this.posedWorld, parent * 4);
      const bone = this.canonical[slot];
      if (bone < 0) {
        posed.fromArray(this.restLocal, slot * 4).premultiply(parentWorld);
      } else {
        const b = bone * 4;
        posed.set(world[b], world[b + 1], world[b + 2], world[b + 3]).normalize();
        posed.multiply(scratch.fromArray(this.swungRest, slot * 4));
        // L = P_parent⁻¹ · P
        this.nodes[slot].quaternion.copy(parentWorld.invert()).multiply(posed);
      }
      posed.toArray(this.posedWorld, slot * 4);
    }
    hipsTarget.set(rootPosition[0], rootPosition[1], rootPosition[2]).multiplyScalar(this.scale).applyMatrix4(this.hipsParentInverse);
    this.hips.position.copy(hipsTarget);
  }

  /** Puts every driven node back into its rest pose. */
  restore(): void {
    this.nodes.forEach((node, slot) => node.quaternion.fromArray(this.restLocal, slot * 4));
    this.hips.position.copy(this.hipsRestPosition);
  }
}

/** The canonical child a bone points at (its offset equals the bone's end site), or −1. */
function canonicalMainChild(bone: number): number {
  for (let child = 0; child < BONE_COUNT; child++) {
    if (BONE_PARENT[child] !== bone) continue;
    const same =
      REST_OFFSETS[child * 3] === REST_END_SITES[bone * 3] &&
      REST_OFFSETS[child * 3 + 1] === REST_END_SITES[bone * 3 + 1] &&
      REST_OFFSETS[child * 3 + 2] === REST_END_SITES[bone * 3 + 2];
    if (same) return child;
  }
  return -1;
}
