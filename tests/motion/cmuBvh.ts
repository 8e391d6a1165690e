/**
 * Writes small BVH files with the CMU/Hahne joint names (tests only; fixtures are made in code).
 *
 * The skeleton's rest pose is the canonical T-pose: spine and head straight up, arms along ±x,
 * legs straight down, feet pointing along the canonical foot direction. So a file at its rest
 * pose imports as identity rotations, and a rotation given to one joint shows up unchanged
 * on the canonical bone that takes that joint's rotation. Lengths are in CMU units
 * (1 unit = 0.056444 m); each leg (LeftUpLeg → LeftFoot) is CMU_TEST_LEG_UNITS long.
 */
export interface BvhJoint {
  readonly name: string;
  readonly offset: readonly [number, number, number];
  readonly children: readonly BvhJoint[];
  /** End Site offset for a joint without children. */
  readonly end?: readonly [number, number, number];
}

/** Thigh plus shin of the test skeleton, CMU units. */
export const CMU_TEST_LEG_UNITS = 15;

function leg(side: 'Left' | 'Right', short: 'L' | 'R', sign: 1 | -1, shinOffset: readonly [number, number, number]): BvhJoint {
  return {
    name: `${short}HipJoint`,
    offset: [0, 0, 0],
    children: [
      {
        name: `${side}UpLeg`,
        offset: [sign * 1.6, -1.4, 0],
        children: [
          {
            name: `${side}Leg`,
            offset: [sign * shinOffset[0], shinOffset[1], shinOffset[2]],
            children: [
              {
                name: `${side}Foot`,
                offset: [0, -7.5, 0],
                // Along the canonical foot direction (0, −0.06, 0.13).
                children: [{ name: `${side}ToeBase`, offset: [0, -1.2, 2.6], children: [], end: [0, 0, 1.4] }],
              },
            ],
          },
        ],
      },
    ],
  };
}

function arm(side: 'Left' | 'Right', short: 'L' | 'R', sign: 1 | -1): BvhJoint {
  return {
    name: `${side}Shoulder`,
    offset: [sign * 0.5, 1.8, 0],
    children: [
      {
        name: `${side}Arm`,
        offset: [sign * 2.6, 0, 0],
        children: [
          {
            name: `${side}ForeArm`,
            offset: [sign * 5, 0, 0],
            children: [
              {
                name: `${side}Hand`,
                offset: [sign * 4.4, 0, 0],
                children: [
                  { name: `${side}FingerBase`, offset: [sign * 1, 0, 0], children: [{ name: `${side}HandIndex1`, offset: [sign * 1, 0, 0], children: [], end: [sign * 1, 0, 0] }] },
                  { name: `${short}Thumb`, offset: [sign * 0.5, 0, 0.5], children: [], end: [sign * 0.5, 0, 0.5] },
                ],
              },
            ],
          },
        ],
      },
    ],
  };
}

/**
 * The 31-joint CMU skeleton. `shinOffset` is LeftLeg's offset from LeftUpLeg (mirrored for the
 * right leg); the default keeps the legs straight down, another value spreads them apart.
 */
export function cmuSkeleton(shinOffset: readonly [number, number, number] = [0, -7.5, 0]): BvhJoint {
  return {
    name: 'Hips',
    offset: [0, 0, 0],
    children: [
      leg('Left', 'L', 1, shinOffset),
      leg('Right', 'R', -1, shinOffset),
      {
        name: 'LowerBack',
        offset: [0, 0.2, 0],
        children: [
          {
            name: 'Spine',
            offset: [0, 2, 0],
            children: [
              {
                name: 'Spine1',
                offset: [0, 2, 0],
                children: [
                  { name: 'Neck', offset: [0, 2.2, 0], children: [{ name: 'Neck1', offset: [0, 1, 0], children: [{ name: 'Head', offset: [0, 1, 0], children: [], end: [0, 3, 0] }] }] },
                  arm('Left', 'L', 1),
                  arm('Right', 'R', -1),
                ],
              },
            ],
          },
        ],
      },
    ],
  };
}

/** Joint names in file order (the order of the channels in every frame line). */
export function jointNames(root: BvhJoint): string[] {
  return [root.name, ...root.children.flatMap(jointNames)];
}

export interface BvhMotion {
  frames: number;
  /** Written as is after "Frame Time:", e.g. "0.0083333" for CMU's 120 fps. */
  frameTime: string;
  /** Hips position channels (x, y, z) of a frame, CMU units. Default: standing still at y = 17. */
  root?: (frame: number) => readonly [number, number, number];
  /** Rotation channels of a joint in a frame: degrees about z, y, x (CMU order). Default 0. */
  rotation?: (joint: string, frame: number) => readonly [number, number, number];
  /** Joint renames, to make files with a joint missing. */
  rename?: Readonly<Record<string, string>>;
  skeleton?: BvhJoint;
}

/** The text of a BVH file with the given motion. */
export function cmuBvhText(motion: BvhMotion): string {
  const skeleton = motion.skeleton ?? cmuSkeleton();
  const lines: string[] = ['HIERARCHY'];
  const write = (joint: BvhJoint, depth: number) => {
    const pad = '  '.repeat(depth);
    const name = motion.rename?.[joint.name] ?? joint.name;
    lines.push(`${pad}${depth === 0 ? 'ROOT' : 'JOINT'} ${name}`, `${pad}{`, `${pad}  OFFSET ${joint.offset.join(' ')}`);
    lines.push(`${pad}  CHANNELS ${depth === 0 ? '6 Xposition Yposition Zposition' : '3'} Zrotation Yrotation Xrotation`);
    for (const child of joint.children) write(child, depth + 1);
    if (joint.end) lines.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET ${joint.end.join(' ')}`, `${pad}  }`);
    lines.push(`${pad}}`);
  };
  write(skeleton, 0);
  lines.push('MOTION', `Frames: ${motion.frames}`, `Frame Time: ${motion.frameTime}`);
  const names = jointNames(skeleton);
  const root = motion.root ?? (() => [0, 17, 0] as const);
  const rotation = motion.rotation ?? (() => [0, 0, 0] as const);
  for (let f = 0; f < motion.frames; f++) {
    const values: number[] = [...root(f)];
    for (const name of names) values.push(...rotation(name, f));
    lines.push(values.join(' '));
  }
  return lines.join('\n') + '\n';
}
