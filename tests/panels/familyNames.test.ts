import { describe, expect, it } from 'vitest';
import { familyNames } from '../../src/panels/picture/vpLabels';

describe('familyNames: the families one vanishing point serves, in few words', () => {
  it('says a shared name once', () => {
    expect(familyNames(['green verticals', 'blue verticals', 'red verticals'])).toBe(
      'green, blue, red verticals',
    );
    expect(familyNames(['blue right-hand edges', 'red right-hand edges'])).toBe(
      'blue, red right-hand edges',
    );
  });

  it('lists names in full when they differ beyond their first word, and one name as it is', () => {
    expect(familyNames(['green verticals', 'receding lines'])).toBe(
      'green verticals; receding lines',
    );
    expect(familyNames(['the axle'])).toBe('the axle');
    expect(familyNames(['axle', 'axle'])).toBe('axle; axle');
    expect(familyNames([])).toBe('');
  });
});
