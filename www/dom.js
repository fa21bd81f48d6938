// The page's small DOM helpers: an element by its id, a text offered as a download, and
// a "Copy link" button's copy of a link.

export const $ = (id) => document.getElementById(id);

/// Offers `text` as the file `name` of MIME type `type`.
export function download(name, type, text) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/// Puts `url` in the address bar and on the clipboard; `button` says which it managed.
export async function copyLink(button, url) {
  history.replaceState(null, '', url);
  try {
    await navigator.clipboard.writeText(url);
    button.textContent = 'Link copied';
  } catch {
    button.textContent = 'Link in address bar';
  }
  setTimeout(() => (button.textContent = 'Copy link'), 1500);
}
