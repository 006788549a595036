/**
 * Small text panels for a page's side columns: a titled `vh-panel` and a table of strings. DOM built with
 * `textContent` only (the site's CSP allows no inline HTML); styles are set as properties.
 */
import type { PageLayout } from './page.js';

/** A titled panel: append `root` to the page, put the content in `body`. */
export interface Panel {
  readonly root: HTMLDivElement;
  readonly body: HTMLDivElement;
}

/** A `vh-panel` with a title line, at most 520 px wide. */
export function createPanel(title: string): Panel {
  const root = document.createElement('div');
  root.className = 'vh-panel';
  root.style.marginTop = '8px';
  root.style.maxWidth = '520px';
  const t = document.createElement('div');
  t.className = 'vh-panel-title';
  t.textContent = title;
  const body = document.createElement('div');
  root.append(t, body);
  return { root, body };
}

/** A table of strings with a header row; the first column is left-aligned, the others right-aligned. */
export function createTable(headers: readonly string[], rows: readonly (readonly string[])[], testid: string): HTMLTableElement {
  const el = document.createElement('table');
  el.dataset.testid = testid;
  el.style.borderCollapse = 'collapse';
  el.style.fontVariantNumeric = 'tabular-nums';
  const head = el.createTHead().insertRow();
  for (const h of headers) {
    const th = document.createElement('th');
    th.textContent = h;
    th.style.padding = '1px 6px';
    th.style.textAlign = 'right';
    head.appendChild(th);
  }
  const body = el.createTBody();
  for (const r of rows) {
    const tr = body.insertRow();
    r.forEach((v, i) => {
      const td = tr.insertCell();
      td.textContent = v;
      td.style.padding = '1px 6px';
      td.style.textAlign = i === 0 ? 'left' : 'right';
    });
  }
  return el;
}

/** A line of text in `parent`. */
export function createNote(parent: HTMLElement, text: string): HTMLDivElement {
  const note = document.createElement('div');
  note.textContent = text;
  note.style.marginTop = '4px';
  parent.appendChild(note);
  return note;
}

/**
 * Adds panels to a page's layout: `column` ones at the end of the left column (under the live plot), `right`
 * ones under the controls, whose column then scrolls within the window.
 */
export function addPanels(layout: PageLayout, where: { column?: readonly Panel[]; right?: readonly Panel[] }): void {
  for (const p of where.column ?? []) layout.column.appendChild(p.root);
  if (where.right && where.right.length > 0) {
    layout.right.style.maxHeight = 'calc(100vh - 20px)';
    layout.right.style.overflowY = 'auto';
    layout.right.append(...where.right.map((p) => p.root));
  }
}
