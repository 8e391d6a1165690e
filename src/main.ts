import { AppStore } from './client/appState';
import { browserConnectionEnvironment } from './client/browserEnvironment';
import { BridgeConnection } from './client/connection';
import { createSynthesisWorker, SEGMENT_DATABASE_URL } from './client/createSynthesisWorker';
import { resolveSocketUrl } from './client/socketUrl';
import { SynthesisWorkerClient } from './client/synthesisWorkerClient';
import { installAvatarDrop } from './app/avatarDrop';
import { AvatarSlot, startAvatarDownload } from './app/avatarSlot';
import { CONNECTION_MESSAGE_KEY, connectionNotice } from './app/connectionNotice';
import { ControlBar } from './app/controlBar';
import { installDebugHook, type DebugState } from './app/debugHook';
import { requireElement } from './app/dom';
import { FrameStats } from './app/frameStats';
import { installIdleFade } from './app/idleControls';
import { installShortcuts } from './app/keyboardShortcuts';
import { MessageArea } from './app/messageArea';
import { markMilestone, whenMilestone } from './app/milestones';
import { OverlayLegend } from './app/overlayLegend';
import { PrivacyIndicator } from './app/privacyIndicator';
import { PrivacyMode } from './app/privacyMode';
import { FIRST_POSE_GRACE_MS, RenderLoop } from './app/renderLoop';
import { runShortcut } from './app/runShortcut';
import { SkeletonOverlay } from './app/skeletonOverlay';
import { startScene } from './app/startScene';
import { StatsPanel } from './app/statsPanel';
import { StatusPill } from './app/statusPill';
import { DEFAULT_AVATAR_URL, parseAppOptions } from './app/urlOptions';
import { bindViewSettings } from './app/viewSettings';

// Wiring only: bridge connection → synthesis worker → render loop, and the controls around them.

/** Longest wait for the worker to start before the avatar and the shaders, ms (it takes ~0.1 s). */
const WORKER_START_WAIT_MS = 500;

const options = parseAppOptions(location.search);
const store = new AppStore({ ui: options.ui, overlay: options.overlay, stats: options.stats, mirror: options.mirror, framing: options.framing, privacy: options.privacy, background: options.background });
const messages = new MessageArea();
for (const warning of options.warnings) messages.show({ kind: 'warning', title: 'Ignored a URL option', detail: warning, timeoutMs: 15_000 });

// The controls join the page with the avatar's first posed frame, a connection problem or no
// 3D graphics, at the latest after FIRST_POSE_GRACE_MS (index.html keeps them out of the first
// paint, which costs a software compositor about half a second the first posed frame would wait for).
const uiLayer = requireElement('ui', HTMLDivElement);
const showControls = (): void => uiLayer.removeAttribute('data-starting');
void whenMilestone('first-posed-frame').then(showControls);
setTimeout(showControls, FIRST_POSE_GRACE_MS);

// Everything that does not need the scene starts first, in parallel: the scene holds this
// thread for a while (seconds with a software renderer: the context, the shaders). The worker
// downloads and reads the database itself, the socket connects and the avatar downloads
// meanwhile; their callbacks run only once this module waits below, after the scene exists.
const stats = new FrameStats();
let loop: RenderLoop | null = null;
let workerStatus: DebugState['worker'] = 'starting';
const worker = new SynthesisWorkerClient(createSynthesisWorker(), {
  onReady: () => {
    markMilestone('worker-ready');
    workerStatus = 'ready';
    privacy.workerReady();
  },
  onPose: (pose, arrivedAt) => {
    markMilestone('first-pose');
    loop?.acceptPose(pose, arrivedAt);
  },
  onError: (failure) => {
    if (failure.fatal) workerStatus = 'failed';
    messages.show({ kind: 'error', key: `worker:${failure.code}`, title: failure.fatal ? 'Motion synthesis stopped' : 'Motion synthesis skipped a frame', detail: failure.message });
  },
});
const avatarDownloadAbort = new AbortController();
const avatarDownload = startAvatarDownload(options.avatar ?? DEFAULT_AVATAR_URL, location.href, avatarDownloadAbort.signal);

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
    if (state.kind === 'disconnected' || state.kind === 'failed' || state.kind === 'no-frames') showControls();
  },
  onFrame: (message, receivedAt) => {
    markMilestone('first-frame');
    worker.sendFrame(message.frame.t, privacy.prepareUser(message.frame.users[0] ?? null), receivedAt, message.sentAt);
  },
  onHello: (hello) => {
    markMilestone('socket-hello');
    privacy.bridgeHello(hello.privacy, hello.mayConfigure);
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
worker.init(new URL(SEGMENT_DATABASE_URL, document.baseURI).href, { privacy: privacy.effective });
connection.start();

// The WebGL context next, while the GPU process is still idle (once the page has painted, a
// software renderer is busy with that for a second).
const scene = startScene(requireElement('view', HTMLCanvasElement), options, messages);
if (scene === null) {
  // Without 3D graphics there is nothing to drive.
  showControls();
  connection.stop();
  worker.dispose();
  avatarDownloadAbort.abort();
} else {
  markMilestone('scene-ready');
  const overlay = new SkeletonOverlay();
  scene.scene.add(overlay.object);
  const legend = new OverlayLegend();
  // The loop reads the avatar slot only when a frame is drawn, after both exist.
  const renderLoop: RenderLoop = new RenderLoop(scene, { get current() { return avatars.current; } }, overlay, legend, stats);
  loop = renderLoop;
  const avatars = new AvatarSlot(scene, (message) => messages.show(message), (avatar) => {
    markMilestone('avatar-ready');
    renderLoop.avatarChanged(avatar);
  });

  const statsPanel = new StatsPanel(() => stats.snapshot());
  const loadFile = (file: File): void => void avatars.load(file, file.name);
  new ControlBar(store, loadFile);
  bindViewSettings(store, { scene, loop: renderLoop, statsPanel, legend, controls: uiLayer, root: document.documentElement });
  installIdleFade(window, uiLayer, requireElement('controls', HTMLElement));
  installShortcuts(window, (action) => runShortcut(store, action));
  installAvatarDrop(window, loadFile);
  const fitToWindow = (): void => {
    scene.setSize(window.innerWidth, window.innerHeight);
    overlay.setResolution(window.innerWidth, window.innerHeight);
  };
  fitToWindow();
  window.addEventListener('resize', fitToWindow);

  installDebugHook(window, {
    loop: renderLoop,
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

  // The worker starts, and gets its init, only through tasks on this thread: let that happen
  // before the avatar's parse and the shader warm-up hold the thread, so the database downloads
  // and is read meanwhile.
  await worker.whenStarted(WORKER_START_WAIT_MS);
  void avatars.loadInitial(options.avatar, avatarDownload ?? undefined);
  renderLoop.start();

  window.addEventListener('pagehide', () => {
    connection.stop();
    worker.dispose();
    renderLoop.stop();
  });
}
