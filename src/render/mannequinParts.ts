import { BONE_INDEX, type CanonicalBoneName } from '../skeleton/canonicalSkeleton';
import { REST_JOINT_POSITIONS } from '../skeleton/restPose';
import { chainWeights, smoothstep, type TubeSpec, type VertexWeights } from './mannequinTube';

/**
 * The default mannequin as data: every body part is a rounded tube (see mannequinTube.ts) laid
 * on the canonical T-pose. Lengths are metres in the canonical rest space (y up, facing +z,
 * left = +x); the joints are the rest pose's (skeleton/restPose.ts), so the mesh always fits the skeleton.
 *
 * Only the centre line and the LEFT side are described; mannequinMesh.ts mirrors the left parts
 * to the right (x → −x, bones swapped with BONE_MIRROR).
 *
 * Look: a light wooden art mannequin. Limbs are continuous tubes that narrow at the joints and
 * blend their skin weights across them; darker balls sit in the elbows, knees, shoulders, wrists
 * and ankles. A ball centred on a joint and bound to the child bone only ever rotates about its
 * own centre, so it never deforms and covers the crease of the bent tube.
 */

export type MannequinMaterial = 'body' | 'joint';

export interface MannequinPart {
  readonly name: string;
  readonly material: MannequinMaterial;
  /** true for left-side parts that mannequinMesh.ts mirrors to the right. */
  readonly mirrored: boolean;
  readonly tube: TubeSpec;
}

/** Rest world position of every canonical joint, [B×3] metres. */
/** Rest world position of a canonical joint, metres. */
export function restJoint(name: CanonicalBoneName): [number, number, number] {
  const i = BONE_INDEX[name] * 3;
  return [REST_JOINT_POSITIONS[i], REST_JOINT_POSITIONS[i + 1], REST_JOINT_POSITIONS[i + 2]];
}

const bone = (name: CanonicalBoneName): number => BONE_INDEX[name];
const rigid =
  (name: CanonicalBoneName) =>
  (): VertexWeights => [[bone(name), 1]];

const X: [number, number, number] = [1, 0, 0];
const Y: [number, number, number] = [0, 1, 0];
const Z: [number, number, number] = [0, 0, 1];
const DOWN: [number, number, number] = [0, -1, 0];

const spine = restJoint('spine');
const chest = restJoint('chest');
const upperChest = restJoint('upperChest');
const neck = restJoint('neck');
const head = restJoint('head');
const shoulder = restJoint('leftShoulder');
const upperArm = restJoint('leftUpperArm');
const lowerArm = restJoint('leftLowerArm');
const hand = restJoint('leftHand');
const upperLeg = restJoint('leftUpperLeg');
const lowerLeg = restJoint('leftLowerLeg');
const foot = restJoint('leftFoot');
const toes = restJoint('leftToes');

/** Torso weights: along the spine, plus the top outer corners follow the shoulder bones. */
function torsoWeights(p: readonly [number, number, number]): VertexWeights {
  const spineChain = chainWeights(p[1], [
    { at: -Infinity, bone: bone('hips'), halfWidth: 0 },
    { at: spine[1], bone: bone('spine'), halfWidth: 0.05 },
    { at: chest[1], bone: bone('chest'), halfWidth: 0.05 },
    { at: upperChest[1], bone: bone('upperChest'), halfWidth: 0.05 },
  ]);
  const side = p[0] >= 0 ? bone('leftShoulder') : bone('rightShoulder');
  const toShoulder = 0.85 * smoothstep(0.07, 0.16, Math.abs(p[0])) * smoothstep(upperChest[1] - 0.04, shoulder[1], p[1]);
  if (toShoulder <= 0) return spineChain;
  return [...spineChain.map(([b, w]): [number, number] => [b, w * (1 - toShoulder)]), [side, toShoulder]];
}

/** A ball joint centred on a joint, bound rigidly to the bone that starts there. */
function ball(name: string, centre: [number, number, number], radius: number, boneName: CanonicalBoneName, radial: number): MannequinPart {
  return {
    name,
    material: 'joint',
    mirrored: true,
    tube: {
      origin: centre,
      axis: X,
      u: Y,
      stations: [{ s: 0, ru: radius, rv: radius }],
      radial,
      rings: 1,
      capStart: radius,
      capEnd: radius,
      capRings: 4,
      weights: rigid(boneName),
    },
  };
}

const torso: MannequinPart = {
  name: 'torso',
  material: 'body',
  mirrored: false,
  tube: {
    origin: [0, 0, 0],
    axis: Y,
    u: X,
    // rv runs along v = y × x = −z, so a positive cv moves the section BACKWARDS.
    stations: [
      { s: 0.86, ru: 0.135, rv: 0.088, cv: 0.004 },
      { s: 0.91, ru: 0.175, rv: 0.104, cv: 0.008 },
      { s: 0.96, ru: 0.174, rv: 0.106, cv: 0.014 },
      { s: 1.03, ru: 0.15, rv: 0.096, cv: 0.008 },
      { s: 1.1, ru: 0.13, rv: 0.088, cv: 0.0 },
      { s: 1.18, ru: 0.138, rv: 0.094, cv: -0.006 },
      { s: 1.28, ru: 0.158, rv: 0.106, cv: -0.014 },
      { s: 1.36, ru: 0.172, rv: 0.106, cv: -0.012 },
      { s: 1.41, ru: 0.176, rv: 0.097, cv: -0.004 },
      // Sloping shoulders (trapezius) up to the base of the neck.
      { s: 1.45, ru: 0.158, rv: 0.088, cv: 0.0 },
      { s: 1.475, ru: 0.115, rv: 0.074, cv: 0.004 },
    ],
    radial: 32,
    rings: 20,
    capStart: 0.045,
    capEnd: 0.025,
    capRings: 4,
    exponent: 2.5,
    weights: torsoWeights,
  },
};

const neckPart: MannequinPart = {
  name: 'neck',
  material: 'body',
  mirrored: false,
  tube: {
    origin: neck,
    axis: Y,
    u: X,
    stations: [
      { s: -0.04, ru: 0.062, rv: 0.062, cv: 0.008 },
      { s: 0.04, ru: 0.054, rv: 0.056, cv: 0.004 },
      { s: 0.13, ru: 0.051, rv: 0.054, cv: -0.002 },
    ],
    radial: 16,
    rings: 8,
    capStart: 0.02,
    capEnd: 0.02,
    capRings: 2,
    weights: (p) =>
      chainWeights(p[1], [
        { at: -Infinity, bone: bone('upperChest'), halfWidth: 0 },
        { at: neck[1], bone: bone('neck'), halfWidth: 0.03 },
        { at: head[1], bone: bone('head'), halfWidth: 0.03 },
      ]),
  },
};

/** Head: an ellipsoid, 21 cm tall, tapered below its equator into a jaw and chin. */
const HEAD_CENTRE: [number, number, number] = [0, head[1] + 0.1, 0.008];
const HEAD_HALF_HEIGHT = 0.105;
const headPart: MannequinPart = {
  name: 'head',
  material: 'body',
  mirrored: false,
  tube: {
    origin: HEAD_CENTRE,
    axis: Y,
    u: X,
    stations: [{ s: 0, ru: 0.077, rv: 0.097 }],
    radial: 24,
    rings: 1,
    capStart: HEAD_HALF_HEIGHT,
    capEnd: HEAD_HALF_HEIGHT,
    capRings: 10,
    deform: (p) => {
      // t² has zero slope at the equator, so the taper keeps the surface smooth there.
      const t = (p[1] - HEAD_CENTRE[1]) / HEAD_HALF_HEIGHT;
      const below = t < 0 ? t * t : 0;
      const above = t > 0 ? t * t : 0;
      p[0] = HEAD_CENTRE[0] + (p[0] - HEAD_CENTRE[0]) * (1 - 0.3 * below);
      p[2] = HEAD_CENTRE[2] + (p[2] - HEAD_CENTRE[2]) * (1 - 0.15 * below) + 0.014 * below - 0.008 * above;
    },
    weights: rigid('head'),
  },
};

const armPart: MannequinPart = {
  name: 'leftArm',
  material: 'body',
  mirrored: true,
  tube: {
    origin: [0, shoulder[1], 0],
    axis: X,
    u: Y,
    // v = x × y = +z
    stations: [
      { s: upperArm[0] + 0.01, ru: 0.04, rv: 0.04 },
      { s: 0.24, ru: 0.047, rv: 0.046 },
      { s: 0.31, ru: 0.042, rv: 0.04 },
      { s: 0.41, ru: 0.033, rv: 0.033 },
      { s: lowerArm[0], ru: 0.029, rv: 0.031 },
      { s: 0.52, ru: 0.035, rv: 0.038 },
      { s: 0.63, ru: 0.028, rv: 0.031 },
      { s: hand[0] - 0.012, ru: 0.02, rv: 0.026 },
    ],
    radial: 16,
    rings: 26,
    capStart: 0.02,
    capEnd: 0.012,
    capRings: 3,
    weights: (_p, s) =>
      chainWeights(s, [
        // The tube starts inside the shoulder ball, so all of it follows the upper arm.
        { at: -Infinity, bone: bone('leftUpperArm'), halfWidth: 0 },
        { at: lowerArm[0], bone: bone('leftLowerArm'), halfWidth: 0.035 },
        { at: hand[0], bone: bone('leftHand'), halfWidth: 0.02 },
      ]),
  },
};

const handPart: MannequinPart = {
  name: 'leftHand',
  material: 'body',
  mirrored: true,
  tube: {
    origin: hand,
    axis: X,
    u: Y,
    stations: [
      { s: -0.005, ru: 0.017, rv: 0.026 },
      { s: 0.03, ru: 0.02, rv: 0.04 },
      { s: 0.09, ru: 0.016, rv: 0.044 },
      { s: 0.14, ru: 0.012, rv: 0.039 },
      { s: 0.162, ru: 0.01, rv: 0.032 },
    ],
    radial: 12,
    rings: 12,
    capStart: 0.01,
    capEnd: 0.018,
    capRings: 3,
    exponent: 2.6,
    weights: (_p, s) =>
      chainWeights(s, [
        { at: -Infinity, bone: bone('leftLowerArm'), halfWidth: 0 },
        { at: 0, bone: bone('leftHand'), halfWidth: 0.015 },
      ]),
  },
};

/** Thumb: forward (+z) and towards the finger tips, palm down in the T-pose. */
const thumbDirection = ((): [number, number, number] => {
  const d: [number, number, number] = [0.55, -0.2, 0.8];
  const length = Math.hypot(...d);
  return [d[0] / length, d[1] / length, d[2] / length];
})();
const thumbPart: MannequinPart = {
  name: 'leftThumb',
  material: 'body',
  mirrored: true,
  tube: {
    origin: [hand[0] + 0.015, hand[1] - 0.006, hand[2] + 0.022],
    axis: thumbDirection,
    u: perpendicularFromY(thumbDirection),
    stations: [
      { s: 0.0, ru: 0.014, rv: 0.016 },
      { s: 0.03, ru: 0.012, rv: 0.013 },
      { s: 0.055, ru: 0.01, rv: 0.011 },
    ],
    radial: 10,
    rings: 6,
    capStart: 0.01,
    capEnd: 0.011,
    capRings: 2,
    weights: rigid('leftHand'),
  },
};

const legPart: MannequinPart = {
  name: 'leftLeg',
  material: 'body',
  mirrored: true,
  tube: {
    origin: upperLeg,
    axis: DOWN,
    u: X,
    // v = (−y) × x = +z
    stations: [
      { s: -0.06, ru: 0.05, rv: 0.06 },
      { s: 0.04, ru: 0.07, rv: 0.076 },
      { s: 0.12, ru: 0.075, rv: 0.078 },
      { s: 0.2, ru: 0.068, rv: 0.071 },
      { s: 0.33, ru: 0.053, rv: 0.055 },
      { s: 0.42, ru: 0.043, rv: 0.045 },
      { s: 0.5, ru: 0.049, rv: 0.052, cv: -0.008 },
      { s: 0.58, ru: 0.048, rv: 0.051, cv: -0.01 },
      { s: 0.74, ru: 0.033, rv: 0.035, cv: -0.003 },
      { s: 0.82, ru: 0.029, rv: 0.031 },
    ],
    radial: 22,
    rings: 30,
    capStart: 0.04,
    capEnd: 0.03,
    capRings: 3,
    weights: (_p, s) =>
      chainWeights(s, [
        { at: -Infinity, bone: bone('hips'), halfWidth: 0 },
        { at: 0.02, bone: bone('leftUpperLeg'), halfWidth: 0.06 },
        { at: upperLeg[1] - lowerLeg[1], bone: bone('leftLowerLeg'), halfWidth: 0.045 },
        { at: upperLeg[1] - foot[1], bone: bone('leftFoot'), halfWidth: 0.025 },
      ]),
  },
};

const footPart: MannequinPart = {
  name: 'leftFoot',
  material: 'body',
  mirrored: true,
  tube: {
    origin: [foot[0], 0, 0],
    axis: Z,
    u: X,
    // v = z × x = +y; the section sinks below the floor and deform() flattens it into a sole.
    stations: [
      { s: -0.035, ru: 0.03, rv: 0.05, cv: 0.045 },
      { s: 0.0, ru: 0.034, rv: 0.055, cv: 0.048 },
      { s: 0.06, ru: 0.04, rv: 0.045, cv: 0.038 },
      { s: toes[2], ru: 0.044, rv: 0.03, cv: 0.022 },
      { s: 0.175, ru: 0.041, rv: 0.024, cv: 0.017 },
    ],
    radial: 14,
    rings: 12,
    capStart: 0.028,
    capEnd: 0.028,
    capRings: 4,
    exponent: 2.3,
    deform: (p) => {
      p[1] = Math.max(p[1], 0);
    },
    weights: (_p, s) =>
      chainWeights(s, [
        { at: -Infinity, bone: bone('leftFoot'), halfWidth: 0 },
        { at: toes[2], bone: bone('leftToes'), halfWidth: 0.03 },
      ]),
  },
};

/** A unit vector perpendicular to `axis`, taken from world y where possible. */
function perpendicularFromY(axis: readonly [number, number, number]): [number, number, number] {
  const dot = axis[1];
  const p: [number, number, number] = [-axis[0] * dot, 1 - axis[1] * dot, -axis[2] * dot];
  const length = Math.hypot(...p);
  return [p[0] / length, p[1] / length, p[2] / length];
}

/** Every part of the default mannequin, centre line and left side. */
export const MANNEQUIN_PARTS: readonly MannequinPart[] = [
  torso,
  neckPart,
  headPart,
  armPart,
  handPart,
  thumbPart,
  legPart,
  footPart,
  ball('leftShoulderBall', upperArm, 0.047, 'leftUpperArm', 14),
  ball('leftElbowBall', lowerArm, 0.04, 'leftLowerArm', 14),
  ball('leftWristBall', hand, 0.029, 'leftHand', 12),
  ball('leftKneeBall', lowerLeg, 0.051, 'leftLowerLeg', 14),
  ball('leftAnkleBall', foot, 0.04, 'leftFoot', 12),
];
