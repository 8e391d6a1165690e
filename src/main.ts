import { AppStore } from './client/appState';
import { browserConnectionEnvironment } from './client/browserEnvironment';
import { BridgeConnection } from './client/connection';
import { createSynthesisWorker, SEGMENT_DATABASE_URL } from './client/createSynthesisWorker';
import { resolveSocketUrl } from './client/socketUrl';
import { SynthesisWorkerClient } from './client/synthesisWorkerClient';
import { startAvatarDownload } from './app/avatarDownload';
import { CONNECTION_MESSAGE_KEY, connectionNotice } from './app/connectionNotice';
import type { DebugState } from './app/debugHook';
import { requireElement } from './app/dom';
import { FrameStats } from './app/frameStats';
import { MessageArea } from './app/messageArea';
import { markMilestone, whenMilestone } from './app/milestones';
import { watchPolicyViolations } from './app/policyViolations';
import { PrivacyIndicator } from './app/privacyIndicator';
import { PrivacyMode } from './app/privacyMode';
import type { RenderLoop } from './app/renderLoop';
import { FIRST_POSE_GRACE_MS } from './app/startupTiming';
import { StatusPill } from './app/statusPill';
import { DEFAULT_AVATAR_URL, parseAppOptions } from './app/urlOptions';
import { CrowdNotice, UserSelection } from './app/userFilter';
import { startPageSource } from './app/pageSource';
import { SourceControls } from './app/sourceControls';
import type { RecordedFrame } from './recording/recordingTypes';

// Wiring only: bridge connection → synthesis worker → render loop, and the controls around them.
// This module is small and starts the worker, the socket and the avatar's download at once; the
// renderer (three.js, most of the page's code) loads meanwhile and makes the scene
// (app/startView.ts).

const options = parseAppOptions(location.search);
const store = new AppStore({ ui: options.ui, overlay: options.overlay, stats: options.stats, mirror: options.mirror, framing: options.framing, privacy: options.privacy, background: options.background });
const messages = new MessageArea();
watchPolicyViolations(messages);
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
// while the renderer's code is fetched and compiled.
const stats = new FrameStats();
/** Callers waiting for the next worker pose to be applied (a source in the page paces itself by it). */
const poseWaiters: (() => void)[] = [];
/** Longest wait for a pose, ms: a frame the worker drops or fails must not stall the source. */
const POSE_WAIT_MS = 150;
const nextPose = (): Promise<void> =>
  new Promise((resolve) => {
    poseWaiters.push(resolve);
    setTimeout(resolve, POSE_WAIT_MS);
  });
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
    for (const resolve of poseWaiters.splice(0)) resolve();
  },
  onError: (failure) => {
    if (failure.fatal) workerStatus = 'failed';
    messages.show({ kind: 'error', key: `worker:${failure.code}`, title: failure.fatal ? 'Motion synthesis stopped' : 'Motion synthesis skipped a frame', detail: failure.message });
  },
});
const avatarDownloadAbort = new AbortController();
const avatarDownload = startAvatarDownload(options.avatar ?? DEFAULT_AVATAR_URL, location.href, avatarDownloadAbort.signal);

const users = new UserSelection(options.user);
const sourceControls = new SourceControls(options.source, messages);
const crowd = new CrowdNotice(messages);
/** Every source's frames (bridge, camera, video) take this one way to the worker. */
const acceptFrame = (frame: RecordedFrame, receivedAt: number, sentAt?: number): void => {
  markMilestone('first-frame');
  const selected = users.select(frame.users);
  crowd.note(selected.truncated);
  const sent = selected.users.map((user) => privacy.prepareUser(user));
  const sentFrame = { t: frame.t, frame: frame.frame, users: sent };
  sourceControls.note(sentFrame);
  pageSource?.publish(sentFrame);
  worker.sendFrame(frame.t, sent, receivedAt, sentAt);
};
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
  onFrame: (message, receivedAt) => acceptFrame(message.frame, receivedAt, message.sentAt),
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
// A source in the page (?source=camera|video) replaces the bridge's frames.
const pageSource = options.source.kind === 'bridge' ? null : startPageSource(options.source, options, { acceptFrame, statusPill, messages, showControls, nextPose, socketUrl });
if (pageSource === null) connection.start();

/** Nothing can be drawn: stop driving the page and show the controls (and the message). */
const giveUp = (): void => {
  showControls();
  connection.stop();
  pageSource?.stop();
  worker.dispose();
  avatarDownloadAbort.abort();
};

let view: typeof import('./app/startView') | null = null;
try {
  view = await import('./app/startView');
} catch (error) {
  // The renderer's code did not arrive (the bridge stopped while the page loaded, or a newer
  // release replaced the files): nothing can be drawn without it.
  giveUp();
  messages.show({ kind: 'error', title: 'The page could not load its renderer', detail: `${error instanceof Error ? error.message : String(error)}. Reload the page; if the bridge was restarted or updated meanwhile, that fetches the current files.` });
}
if (view !== null) {
  loop = view.startView({ options, store, messages, stats, worker, connection, privacy, uiLayer, giveUp, socketUrl, avatarDownload, workerStatus: () => workerStatus });
}

window.addEventListener('pagehide', () => {
  connection.stop();
  pageSource?.stop();
  worker.dispose();
  loop?.stop();
});
