import { Group, NeutralToneMapping, type Object3D, PCFShadowMap, PerspectiveCamera, Scene, SRGBColorSpace, WebGLRenderer } from 'three';
import { type Backdrop, createBackdrop } from './backgrounds';
import { type BackgroundSpec, DEFAULT_BACKGROUND } from './backgroundSpec';
import { type Framing, frameCamera, HEIGHT_PER_HIPS_HEIGHT } from './cameraFraming';
import { createQualityContext, QUALITY_SETTINGS, type QualityRequest, type RenderQuality } from './renderQuality';
import { buildLights, SCENE_LIGHTING } from './sceneLighting';

/** What the scene needs of an avatar (an Avatar from loadAvatar.ts fits). */
export interface SceneAvatar {
  readonly object: Object3D;
  /** Rest hips height, metres; sets the framing. */
  readonly hipsHeight: number;
}

export interface SceneOptions {
  /** Canvas to draw into; one is created (renderer.domElement) when absent. */
  canvas?: HTMLCanvasElement;
  background?: BackgroundSpec;
  framing?: Framing;
  /** Show the avatar mirrored left–right, like a webcam preview. */
  mirror?: boolean;
  /** Drawing buffer size in CSS pixels; 640×480 when absent. Call setSize() on resize. */
  width?: number;
  height?: number;
  /** Device pixel ratio; window.devicePixelRatio (capped at 2) when absent. */
  pixelRatio?: number;
  /** Render quality tier (renderQuality.ts); auto when absent. */
  quality?: QualityRequest;
}

/** The app's three.js scene: renderer, lights, camera presets, background and one avatar. */
export interface AvatarScene {
  readonly renderer: WebGLRenderer;
  readonly scene: Scene;
  readonly camera: PerspectiveCamera;
  /** The canvas drawn into: options.canvas, or the one that replaced it (renderQuality.ts). */
  readonly canvas: HTMLCanvasElement;
  /** The tier in use, and the renderer's name it was chosen by. */
  readonly quality: RenderQuality;
  readonly rendererName: string;
  /** Shows an avatar (replacing the previous one) and reframes for its size; null removes it. The scene does not dispose avatars. */
  setAvatar(avatar: SceneAvatar | null): void;
  /** Adds the avatar of another person beside the first (placed, mirrored and lit like it); the scene does not dispose it. */
  addFigure(object: Object3D): void;
  removeFigure(object: Object3D): void;
  /** How far from the middle the farthest of several people stands, metres: the framing widens to keep everyone in view. */
  setSpread(metres: number): void;
  setBackground(background: BackgroundSpec): void;
  setFraming(framing: Framing): void;
  /** Whether the control bar is shown: full framing leaves room under the feet for it. */
  setControlsShown(shown: boolean): void;
  setMirror(mirror: boolean): void;
  /** Resizes the drawing buffer (CSS pixels) and refits the camera. */
  setSize(width: number, height: number): void;
  render(): void;
  /**
   * Renders through a one-pixel scissor: every shader program and pipeline the next frame
   * needs gets compiled now (seconds on a software renderer) while almost nothing is drawn,
   * so the page can prepare its first frame before it has a pose to show.
   */
  renderHidden(): void;
  /** Frees the renderer and the background; the canvas stays in the page. */
  dispose(): void;
}

const FIELD_OF_VIEW = 30; // degrees, vertical: little perspective distortion on a body
const DEFAULT_AVATAR_HEIGHT = 1.76; // metres, framing before an avatar is set

/**
 * Creates the scene: renderer (its context made for the quality tier), lights
 * (sceneLighting.ts), camera, background.
 *
 * @throws Error when the browser gives no WebGL 2 context.
 */
export function createScene(options: SceneOptions = {}): AvatarScene {
  const made = createQualityContext(options.canvas ?? document.createElement('canvas'), options.quality ?? 'auto', {
    // Transparent backgrounds need alpha; tests and captures read pixels back.
    alpha: true,
    preserveDrawingBuffer: true,
  });
  if (made === null) throw new Error('WebGL 2 is not available');
  const settings = QUALITY_SETTINGS[made.quality];
  const renderer = new WebGLRenderer({ canvas: made.canvas, context: made.gl, antialias: settings.antialias, alpha: true, preserveDrawingBuffer: true });
  renderer.outputColorSpace = SRGBColorSpace;
  renderer.toneMapping = NeutralToneMapping;
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = PCFShadowMap;
  renderer.setPixelRatio(options.pixelRatio ?? Math.min(globalThis.devicePixelRatio ?? 1, 2));

  const scene = new Scene();
  // No environment map: prefiltering one (PMREM) compiles shaders for seconds on software
  // WebGL (measured 4–11 s in headless Chromium with SwiftShader), which delays the first posed
  // frame far past 1.5 s. A brighter hemisphere and a soft front fill give the highlights instead.
  const camera = new PerspectiveCamera(FIELD_OF_VIEW, 4 / 3, 0.05, 50);

  const lights = buildLights(SCENE_LIGHTING);
  scene.add(...lights.objects);
  const key = lights.shadowCaster;
  if (key !== null) {
    key.shadow.mapSize.set(settings.shadowMapSize, settings.shadowMapSize);
    key.shadow.camera.left = -1.6;
    key.shadow.camera.right = 1.6;
    key.shadow.camera.top = 2.2;
    key.shadow.camera.bottom = -1.2;
    key.shadow.camera.near = 0.5;
    key.shadow.camera.far = 10;
    key.shadow.bias = -0.0005;
    key.shadow.normalBias = 0.02;
    key.shadow.radius = 6;
  }

  // The avatar lives under a root that mirrors it (scale x −1; three flips the face winding).
  const avatarRoot = new Group();
  avatarRoot.name = 'avatarRoot';
  scene.add(avatarRoot);

  let backdrop: Backdrop | null = null;
  let framing: Framing = options.framing ?? 'full';
  let controlsShown = true;
  let spread = 0;
  let avatarHeight = DEFAULT_AVATAR_HEIGHT;
  let current: SceneAvatar | null = null;
  let width = options.width ?? 640;
  let height = options.height ?? 480;

  const fitCamera = (): void => {
    camera.aspect = width / height;
    const placement = frameCamera(framing, avatarHeight, camera.aspect, FIELD_OF_VIEW, controlsShown, spread);
    camera.position.set(...placement.position);
    camera.lookAt(...placement.target);
    camera.updateProjectionMatrix();
  };

  const api: AvatarScene = {
    renderer,
    scene,
    camera,
    canvas: renderer.domElement,
    quality: made.quality,
    rendererName: made.renderer,
    setAvatar(avatar) {
      if (current !== null) avatarRoot.remove(current.object);
      current = avatar;
      if (avatar === null) return;
      avatarRoot.add(avatar.object);
      avatarHeight = avatar.hipsHeight * HEIGHT_PER_HIPS_HEIGHT;
      fitCamera();
    },
    addFigure(object) {
      avatarRoot.add(object);
    },
    removeFigure(object) {
      avatarRoot.remove(object);
    },
    setSpread(metres) {
      const next = Math.max(0, metres);
      // Centimetres do not move the camera: no refit for every small change.
      if (Math.abs(next - spread) < 0.01) return;
      spread = next;
      fitCamera();
    },
    setBackground(background) {
      backdrop?.dispose();
      backdrop = createBackdrop(background, SCENE_LIGHTING);
      scene.add(backdrop.objects);
      renderer.setClearColor(backdrop.clearColor, backdrop.clearAlpha);
      if (key !== null) key.castShadow = backdrop.shadows;
    },
    setFraming(next) {
      framing = next;
      fitCamera();
    },
    setControlsShown(shown) {
      controlsShown = shown;
      fitCamera();
    },
    setMirror(mirror) {
      avatarRoot.scale.x = mirror ? -1 : 1;
    },
    setSize(nextWidth, nextHeight) {
      width = Math.max(1, nextWidth);
      height = Math.max(1, nextHeight);
      renderer.setSize(width, height);
      fitCamera();
    },
    render() {
      renderer.render(scene, camera);
    },
    renderHidden() {
      renderer.setScissorTest(true);
      renderer.setScissor(0, 0, 1, 1);
      renderer.render(scene, camera);
      renderer.setScissorTest(false);
    },
    dispose() {
      if (current !== null) avatarRoot.remove(current.object);
      current = null;
      backdrop?.dispose();
      backdrop = null;
      for (const light of lights.directional) light.dispose();
      renderer.dispose();
    },
  };
  api.setBackground(options.background ?? DEFAULT_BACKGROUND);
  api.setMirror(options.mirror ?? false);
  api.setSize(width, height);
  return api;
}
