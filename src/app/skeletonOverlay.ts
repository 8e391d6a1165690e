import { BufferAttribute, BufferGeometry, CanvasTexture, Color, DoubleSide, DynamicDrawUsage, Group, type InterleavedBufferAttribute, Points, PointsMaterial, Quaternion, SRGBColorSpace, Vector3 } from 'three';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { BONE_COUNT, BONE_PARENT, REST_END_SITES, REST_OFFSETS } from '../skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT, SENSOR_PARENT } from '../skeleton/sensorJoints';
import { sensorToCanonicalPosition } from '../skeleton/sensorSpace';
import { boneOverlaySource, jointOverlaySource, OVERLAY_COLORS, type OverlaySource } from './overlayColors';

/**
 * The skeleton overlay (key O), drawn over the avatar without depth test:
 *
 * - the avatar's canonical skeleton as lines, each bone coloured by where its rotation came
 *   from (PoseMessage.boneSource): sensor, replaced by a segment, never sensed, or not sent
 *   (privacy mode);
 * - the 15 sensor joints as they were received (PoseMessage.sensorPositions, mm, sensor space)
 *   as dots joined by thin lines, green when reliable and orange when unreliable and replaced;
 *   joints that were not received (privacy mode) are not drawn.
 *
 * Both are placed like the avatar: the same horizontal and floor offset (RootPlacement) and
 * the avatar's size (its hips height over the canonical one), mirrored with it. The scene graph
 * objects live under `object`; update() writes into preallocated buffers and allocates nothing.
 */

/** Canonical line segments: `from` joint → `to` (a joint, or the end site of `owner` when to < 0). */
interface BoneSegment {
  readonly owner: number;
  readonly from: number;
  readonly to: number;
}

/** Every bone from its joint to its end site, and a connector where a child does not start at its parent's end (pelvis, shoulders). */
const BONE_SEGMENTS: readonly BoneSegment[] = (() => {
  const segments: BoneSegment[] = [];
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    segments.push({ owner: bone, from: bone, to: -1 });
    const parent = BONE_PARENT[bone];
    if (parent < 0) continue;
    const startsAtParentEnd = [0, 1, 2].every((c) => REST_OFFSETS[bone * 3 + c] === REST_END_SITES[parent * 3 + c]);
    if (!startsAtParentEnd) segments.push({ owner: parent, from: parent, to: bone });
  }
  return segments;
})();

/** Sensor skeleton lines: parent → child, coloured by the child. */
const SENSOR_SEGMENTS: readonly number[] = Array.from({ length: SENSOR_JOINT_COUNT }, (_, joint) => joint).filter((joint) => SENSOR_PARENT[joint] >= 0);

/** Where hidden sensor dots go: far below the view, so they are clipped. */
const HIDDEN_Y = -1e4;
/** Screen sizes, CSS pixels: canonical bones stand out, the sensor skeleton is finer. */
const POINT_SIZE_PX = 11;
const BONE_WIDTH_PX = 4;
const SENSOR_LINE_WIDTH_PX = 1.5;

// Module-level scratch: update() allocates nothing.
const rotation = new Quaternion();
const endSite = new Vector3();
const canonicalJoint = new Float64Array(3);

export class SkeletonOverlay {
  readonly object = new Group();
  private readonly linear: Record<OverlaySource, Float32Array>;
  private readonly bonePositions = new Float32Array(BONE_SEGMENTS.length * 6);
  private readonly boneColors = new Float32Array(BONE_SEGMENTS.length * 6);
  private readonly sensorLinePositions = new Float32Array(SENSOR_SEGMENTS.length * 6);
  private readonly sensorLineColors = new Float32Array(SENSOR_SEGMENTS.length * 6);
  private readonly pointPositions = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private readonly pointColors = new Float32Array(SENSOR_JOINT_COUNT * 3);
  /** [15×3] received sensor joints in canonical metres, before placement; NaN when missing. */
  private readonly sensorCanonical = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private readonly attributes: { needsUpdate: boolean }[] = [];
  private readonly lineMaterials: LineMaterial[] = [];
  private readonly disposables: { dispose(): void }[] = [];

  constructor() {
    this.object.name = 'skeletonOverlay';
    this.object.visible = false;
    this.linear = {
      sensor: linearColor(OVERLAY_COLORS.sensor),
      replaced: linearColor(OVERLAY_COLORS.replaced),
      never: linearColor(OVERLAY_COLORS.never),
      withheld: linearColor(OVERLAY_COLORS.withheld),
    };
    const bones = this.lines(this.bonePositions, this.boneColors, BONE_WIDTH_PX, 0.9);
    const sensorLines = this.lines(this.sensorLinePositions, this.sensorLineColors, SENSOR_LINE_WIDTH_PX, 0.8);
    const pointGeometry = this.pointGeometry(this.pointPositions, this.pointColors);
    const dot = dotTexture();
    const pointMaterial = new PointsMaterial({ size: POINT_SIZE_PX, sizeAttenuation: false, vertexColors: true, map: dot, alphaTest: 0.5, depthTest: false, depthWrite: false, toneMapped: false });
    this.disposables.push(pointMaterial, dot);
    const points = new Points(pointGeometry, pointMaterial);
    points.frustumCulled = false;
    points.renderOrder = 12;
    bones.renderOrder = 10;
    sensorLines.renderOrder = 11;
    this.object.add(bones, sensorLines, points);
  }

  setVisible(visible: boolean): void {
    this.object.visible = visible;
  }

  /** Size of the drawing buffer in CSS pixels: thick lines need it to keep their width on screen. */
  setResolution(width: number, height: number): void {
    for (const material of this.lineMaterials) material.resolution.set(width, height);
  }

  /** The avatar's size relative to the canonical skeleton and the view's mirror. */
  setTransform(scale: number, mirror: boolean): void {
    this.object.scale.set(mirror ? -scale : scale, scale, scale);
  }

  /**
   * Redraws from one displayed pose.
   *
   * @param positions [B×3] canonical joint positions before placement (RootPlacement.positions).
   * @param worldRotations [B×4] canonical world rotations (RootPlacement.worldRotations).
   * @param offset [3] the placement offset subtracted from the root (RootPlacement.offset).
   * @param boneSource [B] PoseMessage.boneSource.
   * @param sensorPositions [15×3] PoseMessage.sensorPositions, mm, sensor space, NaN when missing.
   * @param jointReliable [15] PoseMessage.jointReliable.
   * @param privacy privacy is in effect (PrivacyMode.effective): bones of the joints it removes are drawn as not sent.
   */
  update(positions: ArrayLike<number>, worldRotations: ArrayLike<number>, offset: ArrayLike<number>, boneSource: ArrayLike<number>, sensorPositions: ArrayLike<number>, jointReliable: ArrayLike<number>, privacy: boolean): void {
    for (let s = 0; s < BONE_SEGMENTS.length; s++) {
      const segment = BONE_SEGMENTS[s];
      const p = s * 6;
      for (let c = 0; c < 3; c++) this.bonePositions[p + c] = positions[segment.from * 3 + c] - offset[c];
      if (segment.to >= 0) {
        for (let c = 0; c < 3; c++) this.bonePositions[p + 3 + c] = positions[segment.to * 3 + c] - offset[c];
      } else {
        const b = segment.owner;
        rotation.set(worldRotations[b * 4], worldRotations[b * 4 + 1], worldRotations[b * 4 + 2], worldRotations[b * 4 + 3]);
        endSite.set(REST_END_SITES[b * 3], REST_END_SITES[b * 3 + 1], REST_END_SITES[b * 3 + 2]).applyQuaternion(rotation);
        this.bonePositions[p + 3] = positions[b * 3] + endSite.x - offset[0];
        this.bonePositions[p + 4] = positions[b * 3 + 1] + endSite.y - offset[1];
        this.bonePositions[p + 5] = positions[b * 3 + 2] + endSite.z - offset[2];
      }
      const color = this.linear[boneOverlaySource(boneSource[segment.owner], segment.owner, privacy)];
      this.boneColors.set(color, p);
      this.boneColors.set(color, p + 3);
    }

    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const present = Number.isFinite(sensorPositions[j * 3]);
      const p = j * 3;
      if (present) {
        sensorToCanonicalPosition(sensorPositions, p, canonicalJoint, 0);
        for (let c = 0; c < 3; c++) this.sensorCanonical[p + c] = canonicalJoint[c] - offset[c];
      } else {
        this.sensorCanonical[p] = Number.NaN;
      }
      const source = jointOverlaySource(jointReliable[j], present);
      if (source === null) {
        this.pointPositions[p] = 0;
        this.pointPositions[p + 1] = HIDDEN_Y;
        this.pointPositions[p + 2] = 0;
        continue;
      }
      for (let c = 0; c < 3; c++) this.pointPositions[p + c] = this.sensorCanonical[p + c];
      this.pointColors.set(this.linear[source], p);
    }

    for (let s = 0; s < SENSOR_SEGMENTS.length; s++) {
      const child = SENSOR_SEGMENTS[s];
      const parent = SENSOR_PARENT[child];
      const p = s * 6;
      const drawn = Number.isFinite(this.sensorCanonical[child * 3]) && Number.isFinite(this.sensorCanonical[parent * 3]);
      for (let c = 0; c < 3; c++) {
        // A line with a missing end collapses to a point at the hidden spot and draws nothing.
        this.sensorLinePositions[p + c] = drawn ? this.sensorCanonical[parent * 3 + c] : c === 1 ? HIDDEN_Y : 0;
        this.sensorLinePositions[p + 3 + c] = drawn ? this.sensorCanonical[child * 3 + c] : c === 1 ? HIDDEN_Y : 0;
      }
      const color = this.linear[jointOverlaySource(jointReliable[child], true) ?? 'replaced'];
      this.sensorLineColors.set(color, p);
      this.sensorLineColors.set(color, p + 3);
    }
    for (const attribute of this.attributes) attribute.needsUpdate = true;
  }

  dispose(): void {
    this.object.removeFromParent();
    for (const item of this.disposables) item.dispose();
  }

  private pointGeometry(positions: Float32Array, colors: Float32Array): BufferGeometry {
    const geometry = new BufferGeometry();
    const position = new BufferAttribute(positions, 3);
    const color = new BufferAttribute(colors, 3);
    // Rewritten every frame.
    position.setUsage(DynamicDrawUsage);
    color.setUsage(DynamicDrawUsage);
    geometry.setAttribute('position', position);
    geometry.setAttribute('color', color);
    this.attributes.push(position, color);
    this.disposables.push(geometry);
    return geometry;
  }

  /**
   * Screen-space thick lines (WebGL lines are 1 px). The geometry keeps our Float32Arrays as
   * its instance buffers, so update() writes them in place and only flags them.
   */
  private lines(positions: Float32Array, colors: Float32Array, widthPx: number, opacity: number): LineSegments2 {
    const geometry = new LineSegmentsGeometry();
    geometry.setPositions(positions);
    geometry.setColors(colors);
    for (const name of ['instanceStart', 'instanceColorStart']) {
      const buffer = (geometry.getAttribute(name) as InterleavedBufferAttribute).data;
      buffer.setUsage(DynamicDrawUsage);
      this.attributes.push(buffer);
    }
    // Both sides: the mirror is a negative x scale on `object`, for which three draws a mesh's
    // back faces as its front (LineSegments2 is a Mesh), but LineMaterial lays its quads out in
    // screen space with the same winding either way, so with front faces only every line of the
    // mirrored overlay would be culled.
    const material = new LineMaterial({ vertexColors: true, linewidth: widthPx, side: DoubleSide, depthTest: false, depthWrite: false, transparent: true, opacity, toneMapped: false });
    this.lineMaterials.push(material);
    this.disposables.push(geometry, material);
    const lines = new LineSegments2(geometry, material);
    lines.frustumCulled = false;
    return lines;
  }
}

/** sRGB components → the renderer's linear working space. */
function linearColor(srgb: readonly [number, number, number]): Float32Array {
  const color = new Color().setRGB(srgb[0], srgb[1], srgb[2], SRGBColorSpace);
  return Float32Array.of(color.r, color.g, color.b);
}

/** A round dot with a dark rim for the joint points (drawn once into a small canvas); vertex colours tint the white centre. */
function dotTexture(): CanvasTexture {
  const size = 32;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const context = canvas.getContext('2d');
  if (context === null) throw new Error('the skeleton overlay needs a 2D canvas context for its joint dots, and the browser gave none');
  context.fillStyle = '#101214';
  context.beginPath();
  context.arc(size / 2, size / 2, size / 2 - 1, 0, Math.PI * 2);
  context.fill();
  context.fillStyle = '#ffffff';
  context.beginPath();
  context.arc(size / 2, size / 2, size / 2 - 6, 0, Math.PI * 2);
  context.fill();
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  return texture;
}
