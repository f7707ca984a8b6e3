// The sentence a person reads for a value that was not used: the link's or a later change's, the
// parameter named, the value quoted only when it is short plain text, and what is used instead.

import { describe, expect, it } from 'vitest';
import { paramWarning } from '../../../src/scene/params';
import { warningText } from '../../../src/ui/state-notices';

describe('warningText', () => {
  it("names a link's value, why it was ignored and what is used instead", () => {
    const warning = paramWarning('fov', '500', 'is outside [0.01, 170]', '45');
    expect(warningText(warning, 'link')).toBe(
      'The link\'s fov "500" was ignored: it is outside [0.01, 170]; using 45.',
    );
    expect(warningText(warning, 'change')).toBe('The fov "500" was ignored: it is outside [0.01, 170]; using 45.');
  });

  it('describes a value that is not short plain text instead of echoing it', () => {
    const markup = paramWarning(
      'pattern',
      '<img src=x onerror=alert(1)>',
      'is not a pattern name',
      'the checkered pattern',
    );
    expect(warningText(markup, 'link')).toBe(
      "The link's pattern value was ignored: it is not a pattern name; using the checkered pattern.",
    );
    const long = paramWarning('pattern', 'a'.repeat(41), 'is not a pattern name', null);
    expect(warningText(long, 'change')).toBe('The pattern value was ignored: it is not a pattern name.');
  });

  it('calls a name that is no parameter a parameter, quoted only when it is plain', () => {
    const unknown = paramWarning('zoom', null, 'is no parameter of this page', null);
    expect(warningText(unknown, 'link')).toBe(
      'The link\'s parameter "zoom" was ignored: it is no parameter of this page.',
    );
    const hostile = paramWarning('<b>', null, 'is no parameter of this page', null);
    expect(warningText(hostile, 'change')).toBe(
      'The parameter whose name cannot be shown was ignored: it is no parameter of this page.',
    );
  });
});
