import { AppStore } from './client/appState';
import { browserConnectionEnvironment } from './client/browserEnvironment';
import { BridgeConnection } from './client/connection';
import { createSynthesisWorker, fetchSegmentDatabase } from './client/createSynthesisWorker';
import { resolveSocketUrl } from './client/socketUrl';
import { SynthesisWorkerClient } from './client/synthesisWorkerClient';
import { installAvatarDrop } from './app/avatarDrop';
import { AvatarSlot } from './app/avatarSlot';
import { CONNECTION_MESSAGE_KEY, connectionNotice } from './app/connectionNotice';
import { ControlBar } from './app/controlBar';
import { installDebugHook, type DebugState } from './app/debugHook';
import { requireElement } from './app/dom';
import { FrameStats } from './app/frameStats';
import { installIdleFade } from './app/idleControls';
import { installShortcuts } from './app/keyboardShortcuts';
import { MessageArea } from './app/messageArea';
import { markMilestone } from './app/milestones';
import { OverlayLegend } from './app/overlayLegend';
import { PrivacyIndicator } from './app/privacyIndicator';
import { PrivacyMode } from './app/privacyMode';
import { RenderLoop } from './app/renderLoop';
import { runShortcut } from './app/runShortcut';
import { SkeletonOverlay } from './app/skeletonOverlay';
import { startScene } from './app/startScene';
import { StatsPanel } from './app/statsPanel';
import { StatusPill } from './app/statusPill';
import { parseAppOptions } from './app/urlOptions';
import { bindViewSettings } from './app/viewSettings';

// Wiring only: bridge connection → synthesis worker → render loop, and the controls around them.

const options = parseAppOptions(location.search);
const store = new AppStore({ ui: options.ui, overlay: options.overlay, stats: options.stats, mirror: options.mirror, framing: options.framing, privacy: options.privacy, background: options.background });
const messages = new MessageArea();
for (const warning of options.warnings) messages.show({ kind: 'warning', title: 'Ignored a URL option', detail: warning, timeoutMs: 15_000 });

// Downloads and the worker start first: creating the scene compiles shaders and may hold the
// main thread for a while (seconds with a software renderer), and they can proceed meanwhile.
const databaseDownload = fetchSegmentDatabase(document.baseURI);
const synthesisWorker = createSynthesisWorker();

const scene = startScene(requireElement('view', HTMLCanvasElement), options, messages);
if (scene === null) {
  synthesisWorker.terminate();
  // Without 3D graphics the database is not needed; its failure is only worth a console line.
  databaseDownload.catch((error: unknown) => console.warn(`hoten: motion database: ${error instanceof Error ? error.message : String(error)}`));
} else {
  markMilestone('scene-ready');
  const stats = new FrameStats();
  const overlay = new SkeletonOverlay();
  scene.scene.add(overlay.object);
  const legend = new OverlayLegend();
  // The loop reads the avatar slot only when a frame is drawn, after both exist.
  const loop: RenderLoop = new RenderLoop(scene, { get current() { return avatars.current; } }, overlay, legend, stats);
  const avatars = new AvatarSlot(scene, (message) => messages.show(message), (avatar) => {
    markMilestone('avatar-ready');
    loop.avatarChanged(avatar);
  });

  let workerStatus: DebugState['worker'] = 'starting';
  const worker = new SynthesisWorkerClient(synthesisWorker, {
    onReady: () => {
      markMilestone('worker-ready');
      workerStatus = 'ready';
      privacy.workerReady();
    },
    onPose: (pose, arrivedAt) => {
      markMilestone('first-pose');
      loop.acceptPose(pose, arrivedAt);
    },
    onError: (failure) => {
      if (failure.fatal) workerStatus = 'failed';
      messages.show({ kind: 'error', key: `worker:${failure.code}`, title: failure.fatal ? 'Motion synthesis stopped' : 'Motion synthesis skipped a frame', detail: failure.message });
    },
  });

  const socketUrl = resolveSocketUrl(options.server, options.room, location.href);
  const statusPill = new StatusPill(() => connection.retryNow());
  const indicator = new PrivacyIndicator();
  const connection = new BridgeConnection(socketUrl, browserConnectionEnvironment(), {
    onState: (state) => {
      statusPill.show(state);
      const notice = connectionNotice(state);
      if (notice === 'clear') messages.clear(CONNECTION_MESSAGE_KEY);
      else if (notice !== null) messages.show(notice);
      if (state.kind === 'disconnected' || state.kind === 'failed') privacy.disconnected();
    },
    onFrame: (message, receivedAt) => {
      markMilestone('first-frame');
      worker.sendFrame(message.frame.t, privacy.prepareUser(message.frame.users[0] ?? null), receivedAt, message.sentAt);
    },
    onHello: (hello) => {
      markMilestone('socket-hello');
      privacy.bridgeHello(hello.privacy);
    },
    onConfig: (config) => privacy.bridgeConfig(config.privacy),
    onConfigRefused: () => privacy.bridgeRefused(),
    onServerError: (error) => messages.show({ kind: 'error', key: `bridge:${error.code}`, title: 'The bridge refused a request', detail: `${error.message} (${error.code}).` }),
    onDecodeError: (error) => messages.show({ kind: 'warning', key: 'decode', title: 'Dropped a message from the bridge', detail: `${error.message} (${error.code}). The page and the bridge may be from different releases.`, timeoutMs: 10_000 }),
  });
  const privacy = new PrivacyMode(store, {
    sendToBridge: (on) => connection.sendPrivacy(on),
    configureWorker: (config) => {
      if (worker.isReady) worker.configure(config);
    },
    showStatus: (status) => indicator.show(status),
    report: (message) => messages.show(message),
  });

  const statsPanel = new StatsPanel(() => stats.snapshot());
  const loadFile = (file: File): void => void avatars.load(file, file.name);
  new ControlBar(store, loadFile);
  const controls = requireElement('ui', HTMLDivElement);
  bindViewSettings(store, { scene, loop, statsPanel, legend, controls, root: document.documentElement });
  installIdleFade(window, controls, requireElement('controls', HTMLElement));
  installShortcuts(window, (action) => runShortcut(store, action));
  installAvatarDrop(window, loadFile);
  const fitToWindow = (): void => {
    scene.setSize(window.innerWidth, window.innerHeight);
    overlay.setResolution(window.innerWidth, window.innerHeight);
  };
  fitToWindow();
  window.addEventListener('resize', fitToWindow);

  installDebugHook(window, {
    loop,
    scene,
    stats: () => stats.snapshot(),
    droppedFrames: () => worker.droppedFrames,
    latency: () => stats.sensorToPose.toArray(),
    connection: () => connection.state,
    socketUrl,
    bridgePrivacy: () => privacy.bridge,
    worker: () => workerStatus,
    avatar: () => avatars.status,
    avatarHipsHeight: () => avatars.current?.hipsHeight ?? null,
    view: () => store.state,
    messages: () => messages.history,
  });

  databaseDownload.then(
    (database) => {
      markMilestone('database-loaded');
      worker.init(database, { privacy: privacy.effective });
    },
    (error: unknown) => {
      workerStatus = 'failed';
      messages.show({ kind: 'error', key: 'database', title: 'The motion database did not load', detail: error instanceof Error ? error.message : String(error) });
    },
  );
  void avatars.loadInitial(options.avatar);
  loop.start();
  connection.start();

  window.addEventListener('pagehide', () => {
    connection.stop();
    worker.dispose();
    loop.stop();
  });
}
