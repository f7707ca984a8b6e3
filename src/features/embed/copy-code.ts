// Share's Copy embed code: the <iframe> snippet of this moment's picture (the pose on screen, as
// Copy link takes it) on the clipboard, with a notice; where the clipboard is refused, the snippet
// is shown selected in its own field for copying by hand.

import type { Notices } from '../../ui/notices';
import { LINK_CARRIES, showsOwnImage, type LinkedApp } from '../../ui/url-sync';
import { embedCode, embedLink } from './embed-code';

export async function copyEmbedCode(app: LinkedApp, field: HTMLInputElement, notices: Notices): Promise<void> {
  const state = app.stillState();
  const code = embedCode(embedLink(window.location, state));
  const carries = state.animate ? LINK_CARRIES.playing : LINK_CARRIES.still;
  const own = showsOwnImage(state) ? ' Your own image stays on this device: the frame shows a built-in pattern.' : '';
  const options = { key: 'link', kind: 'news' } as const;
  try {
    await navigator.clipboard.writeText(code);
    field.hidden = true;
    notices.show(`Embed code copied: an <iframe> of this picture for a web page; ${carries}.${own}`, options);
  } catch {
    field.value = code;
    field.hidden = false;
    field.select();
    const by = 'Copy the embed code from the field below the button (the clipboard was not available)';
    notices.show(`${by}; ${carries}.${own}`, options);
  }
}
