/**
 * Starts downloading the first avatar (`?avatar=` or the default) at page start, before the
 * scene exists, for AvatarSlot.loadInitial. A failure surfaces there, with the usual message;
 * null when `url` is not a URL at all (loadInitial reports that too).
 */
export function startAvatarDownload(url: string, pageUrl: string, signal: AbortSignal): Promise<Response> | null {
  let resolved: URL;
  try {
    resolved = new URL(url, pageUrl);
  } catch {
    // Not a URL: loadAvatar gives the message when it tries the same string.
    return null;
  }
  const response = fetch(resolved, { signal });
  // Rejections are handled where the response is awaited (loadAvatar); this only keeps the
  // browser from reporting one as unhandled while the scene is still being made.
  response.catch(() => undefined);
  return response;
}
