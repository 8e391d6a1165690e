import { requireElement } from './dom';

/**
 * Drag and drop of an avatar file anywhere on the page. While a file is dragged over the page
 * a dashed frame says what to drop; dropping hands the first file to `onFile` (which checks
 * the format and reports problems). Dragged text or links are ignored.
 */
export function installAvatarDrop(target: Window, onFile: (file: File) => void): () => void {
  const zone = requireElement('drop-zone', HTMLDivElement);
  // dragenter/dragleave fire for every child element crossed; count them to know when the drag left the page.
  let depth = 0;
  const carriesFiles = (event: DragEvent): boolean => event.dataTransfer?.types.includes('Files') ?? false;
  const onEnter = (event: DragEvent): void => {
    if (!carriesFiles(event)) return;
    event.preventDefault();
    depth++;
    zone.hidden = false;
  };
  const onOver = (event: DragEvent): void => {
    if (!carriesFiles(event)) return;
    // Without preventDefault the browser would open the file instead of letting us drop it.
    event.preventDefault();
    if (event.dataTransfer !== null) event.dataTransfer.dropEffect = 'copy';
  };
  const onLeave = (event: DragEvent): void => {
    if (!carriesFiles(event)) return;
    depth = Math.max(0, depth - 1);
    if (depth === 0) zone.hidden = true;
  };
  const onDrop = (event: DragEvent): void => {
    if (!carriesFiles(event)) return;
    event.preventDefault();
    depth = 0;
    zone.hidden = true;
    const file = event.dataTransfer?.files[0];
    if (file !== undefined) onFile(file);
  };
  target.addEventListener('dragenter', onEnter);
  target.addEventListener('dragover', onOver);
  target.addEventListener('dragleave', onLeave);
  target.addEventListener('drop', onDrop);
  return () => {
    target.removeEventListener('dragenter', onEnter);
    target.removeEventListener('dragover', onOver);
    target.removeEventListener('dragleave', onLeave);
    target.removeEventListener('drop', onDrop);
  };
}
