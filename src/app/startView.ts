import type { AppStore } from '../client/appState';
import type { BridgeConnection } from '../client/connection';
import type { SynthesisWorkerClient } from '../client/synthesisWorkerClient';
import { installAvatarDrop } from './avatarDrop';
import { AvatarSlot } from './avatarSlot';
import { ControlBar } from './controlBar';
import { installDebugHook, type DebugState } from './debugHook';
import { requireElement } from './dom';
import type { FrameStats } from './frameStats';
import { installIdleFade } from './idleControls';
import { installShortcuts } from './keyboardShortcuts';
import type { MessageArea, UserMessage } from './messageArea';
import { PeopleAvatars } from './peopleAvatars';
import { describePeople } from './peopleSummary';
import { markMilestone } from './milestones';
import { OverlayLegend } from './overlayLegend';
import type { PrivacyMode } from './privacyMode';
import { RenderLoop } from './renderLoop';
import { runShortcut } from './runShortcut';
import { SkeletonOverlay } from './skeletonOverlay';
import { startScene } from './startScene';
import { StatsPanel } from './statsPanel';
import type { AppOptions } from './urlOptions';
import { bindViewSettings } from './viewSettings';

/** Shortest time between drawn frames while a source in the page runs on a software renderer, ms. */
const PAGE_SOURCE_FRAME_INTERVAL_MS = 100;

/** Longest wait for the worker to start before the avatar and the shaders, ms (it takes ~0.1 s). */
const WORKER_START_WAIT_MS = 500;

/** What main.ts has started before the renderer's code was loaded. */
export interface ViewContext {
  readonly options: AppOptions;
  readonly store: AppStore;
  readonly messages: MessageArea;
  readonly stats: FrameStats;
  readonly worker: SynthesisWorkerClient;
  readonly connection: BridgeConnection;
  readonly privacy: PrivacyMode;
  /** The controls' layer (#ui). */
  readonly uiLayer: HTMLDivElement;
  /** Stops the socket, the worker and the avatar download and shows the controls: nothing can be drawn. */
  readonly giveUp: () => void;
  readonly socketUrl: string;
  /** The first avatar's download, started with the page (null: not a URL). */
  readonly avatarDownload: Promise<Response> | null;
  readonly workerStatus: () => DebugState['worker'];
}

/**
 * The view: the three.js scene on the page's canvas, the avatar, the render loop and the
 * controls, wired to what main.ts started. Without WebGL the page says so, stops the socket and
 * the worker (there is nothing to drive), and null is returned.
 */
export function startView(context: ViewContext): RenderLoop | null {
  const { options, store, messages, stats, worker, connection, privacy, uiLayer } = context;
  const scene = startScene(requireElement('view', HTMLCanvasElement), options, messages);
  if (scene === null) {
    context.giveUp();
    return null;
  }
  markMilestone('scene-ready');
  const overlay = new SkeletonOverlay();
  scene.scene.add(overlay.object);
  const legend = new OverlayLegend();
  // The loop reads the avatar slot only when a frame is drawn, after both exist.
  const report = (message: UserMessage): void => messages.show(message);
  const avatars = new AvatarSlot(scene, report, (avatar) => {
    markMilestone('avatar-ready');
    people.avatarChanged();
    renderLoop.avatarChanged(avatar);
  });
  // Everyone after the first person gets a copy of the page's avatar and an overlay of their own.
  const people = new PeopleAvatars(scene, avatars, () => new SkeletonOverlay(), report);
  const renderLoop: RenderLoop = new RenderLoop(scene, avatars, overlay, legend, stats, privacy, people);

  // A pose estimator in the page shares this thread; on a CPU renderer 10 frames a second leave it the time.
  if (options.source.kind !== 'bridge' && scene.quality === 'low') renderLoop.setFrameInterval(PAGE_SOURCE_FRAME_INTERVAL_MS);
  const statsPanel = new StatsPanel(() => stats.snapshot(), () => describePeople(renderLoop.people, renderLoop.truncated));
  const loadFile = (file: File): void => void avatars.load(file, file.name);
  new ControlBar(store, loadFile);
  bindViewSettings(store, { scene, loop: renderLoop, statsPanel, legend, controls: uiLayer, root: document.documentElement });
  installIdleFade(window, uiLayer, requireElement('controls', HTMLElement));
  installShortcuts(window, (action) => runShortcut(store, action));
  installAvatarDrop(window, loadFile);
  const fitToWindow = (): void => {
    scene.setSize(window.innerWidth, window.innerHeight);
    overlay.setResolution(window.innerWidth, window.innerHeight);
    people.setResolution(window.innerWidth, window.innerHeight);
  };
  fitToWindow();
  window.addEventListener('resize', fitToWindow);
  // The background at once, before the avatar: the first frame with the canvas in it costs a
  // software compositor a third of a second, which is better spent now, while the worker reads
  // the database, than after the first pose.
  scene.render();

  installDebugHook(window, {
    loop: renderLoop,
    scene,
    stats: () => stats.snapshot(),
    droppedFrames: () => worker.droppedFrames,
    latency: () => stats.sensorToPose.toArray(),
    connection: () => connection.state,
    socketUrl: context.socketUrl,
    bridgePrivacy: () => privacy.bridge,
    worker: context.workerStatus,
    avatar: () => avatars.status,
    avatarHipsHeight: () => avatars.current?.hipsHeight ?? null,
    view: () => store.state,
    messages: () => messages.history,
  });

  // The worker starts, and gets its init, only through tasks on this thread (it has had them
  // while this code loaded, so this rarely waits): the avatar's parse and the shader warm-up
  // hold the thread next. Poses that arrive meanwhile are applied already (the loop exists).
  void worker.whenStarted(WORKER_START_WAIT_MS).then(() => {
    void avatars.loadInitial(options.avatar, context.avatarDownload ?? undefined);
    renderLoop.start();
  });
  return renderLoop;
}
