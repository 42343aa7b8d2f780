/**
 * Notices that stay until dismissed (data safety: a backup was kept, another tab saved): a sentence for people,
 * buttons for what can be done, and the reader's own message one click away under "Details".
 * @module
 */

export interface NoticeAction {
  readonly label: string;
  /** Runs on click; the notice closes afterwards unless `keep` is set. */
  readonly run: () => void | Promise<void>;
  readonly keep?: boolean;
}

export interface NoticeOptions {
  /** A stable id: a new notice with the same id replaces the old one. */
  readonly id: string;
  readonly message: string;
  readonly detail?: string;
  readonly actions?: readonly NoticeAction[];
}

/** Shows a notice in `#notices` (replacing one of the same id); returns a function that closes it. */
export function showNotice(options: NoticeOptions): () => void {
  const host = document.getElementById('notices');
  if (!host) throw new Error('The page lacks #notices');
  host.querySelector(`[data-notice="${CSS.escape(options.id)}"]`)?.remove();
  const el = document.createElement('div');
  el.className = 'notice';
  el.setAttribute('role', 'alert');
  el.dataset.notice = options.id;
  const p = document.createElement('p');
  p.textContent = options.message;
  el.append(p);
  const close = () => {
    el.remove();
    host.hidden = host.childElementCount === 0;
  };
  const row = document.createElement('div');
  row.className = 'notice-actions';
  for (const a of options.actions ?? []) {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = a.label;
    b.addEventListener('click', async () => {
      await a.run();
      if (!a.keep) close();
    });
    row.append(b);
  }
  if (options.detail) {
    const d = document.createElement('details');
    const s = document.createElement('summary');
    s.textContent = 'Details';
    const code = document.createElement('code');
    code.textContent = options.detail;
    d.append(s, code);
    row.append(d);
  }
  el.append(row);
  const x = document.createElement('button');
  x.type = 'button';
  x.className = 'banner-close';
  x.setAttribute('aria-label', 'Dismiss');
  x.textContent = '×';
  x.addEventListener('click', close);
  el.append(x);
  host.append(el);
  host.hidden = false;
  return close;
}
