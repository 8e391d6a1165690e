/**
 * Finds an element of index.html by id and checks its type. A missing element is a build
 * mistake (index.html and the code disagree), so it throws with the id rather than failing later.
 */
export function requireElement<T extends HTMLElement>(id: string, type: abstract new () => T): T {
  const element = document.getElementById(id);
  if (!(element instanceof type)) throw new Error(`index.html has no <${type.name}> with id "${id}"; the page and its code are from different builds: reload, or rebuild with npm run build`);
  return element;
}

/** Sets an element's text only when it changed (no layout work at frame rate otherwise). */
export function setText(element: HTMLElement, text: string): void {
  if (element.textContent !== text) element.textContent = text;
}
