import { TakeRecorder } from '../camera/takeRecorder';
import type { RecordedFrame } from '../recording/recordingTypes';
import { requireElement, setText } from './dom';
import type { MessageArea } from './messageArea';
import type { SkeletonSourceOption } from './urlOptions';

/**
 * The address that switches the page's source: to the camera (`source=camera`, dropping a
 * video's `url=`), or back to the bridge (both removed). Other options stay.
 */
export function sourceSwitchUrl(href: string, toCamera: boolean): string {
  const url = new URL(href);
  url.searchParams.delete('url');
  if (toCamera) url.searchParams.set('source', 'camera');
  else url.searchParams.delete('source');
  return url.href;
}

/**
 * "Camera" switches between the bridge and this computer's camera (a reload with the other
 * source); "Record", shown while a source in the page runs, records what the page sends and
 * downloads it as a skeleton-recording v1 take when stopped.
 */
export class SourceControls {
  private readonly camera = requireElement('button-camera', HTMLButtonElement);
  private readonly record = requireElement('button-record', HTMLButtonElement);
  private recorder: TakeRecorder | null = null;
  private readonly source: SkeletonSourceOption;
  private readonly messages: MessageArea;
  private timer: number | null = null;

  constructor(source: SkeletonSourceOption, messages: MessageArea) {
    this.source = source;
    this.messages = messages;
    const inPage = source.kind !== 'bridge';
    this.camera.setAttribute('aria-pressed', String(inPage));
    this.camera.textContent = inPage ? 'Bridge' : 'Camera';
    this.camera.title = inPage ? 'Watch the bridge again instead of this page\u2019s camera or video' : this.camera.title;
    this.camera.addEventListener('click', () => location.assign(sourceSwitchUrl(location.href, !inPage)));
    this.record.hidden = !inPage;
    this.record.addEventListener('click', () => (this.recorder === null ? this.start() : this.stop()));
  }

  /** A frame as the page sends it on (users chosen, privacy applied). */
  note(frame: RecordedFrame): void {
    if (this.recorder === null) return;
    this.recorder.add(frame);
    if (this.recorder.full) this.stop();
  }

  private start(): void {
    const what = this.source.kind === 'video' ? `video ${this.source.url}` : 'camera';
    this.recorder = new TakeRecorder(`hoten page, ${what} through MediaPipe Pose`);
    this.record.setAttribute('aria-pressed', 'true');
    this.timer = window.setInterval(() => setText(this.record, `Stop (${this.recorder?.frames ?? 0} frames)`), 500);
    setText(this.record, 'Stop');
  }

  private stop(): void {
    const recorder = this.recorder;
    this.recorder = null;
    if (this.timer !== null) window.clearInterval(this.timer);
    this.timer = null;
    this.record.setAttribute('aria-pressed', 'false');
    setText(this.record, 'Record');
    if (recorder === null || recorder.frames === 0) {
      this.messages.show({ kind: 'info', title: 'Nothing was recorded', detail: 'No frame came from the camera while recording. Check that the camera source is running (the status pill says so).', timeoutMs: 8000 });
      return;
    }
    const blob = new Blob([recorder.text()], { type: 'application/x-ndjson' });
    const link = document.createElement('a');
    link.href = URL.createObjectURL(blob);
    link.download = `take-${new Date().toISOString().replace(/[:.]/g, '-')}.skel.jsonl`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 10_000);
    this.messages.show({ kind: 'info', title: 'Take saved', detail: `${recorder.frames} frames as ${link.download} (skeleton-recording v1): replay it with npm start -- --source replay:FILE.`, timeoutMs: 8000 });
  }
}
