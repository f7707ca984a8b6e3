// The equations under the plot as MathML text: the quartic's coefficients in world units agree
// with the plotted F, its terms and signs are written as MathML numbers and operators, and the
// torus's equation reads (x² + y² + z² + R² − r²)² = 4R²(x² + z²).

import { describe, expect, it } from 'vitest';
import { mathText, quarticMath, torusMath, worldCoefficients } from '../../../../src/features/inspector/equations';
import { worldQuartic, type QuarticAlongRay } from '../../../../src/features/inspector/plot';
import { seededRandom } from '../../../support/random';

const QUARTIC: QuarticAlongRay = { coefficients: [-1.5, 0.25, 0.3], tMin: -2, span: [-1.2, 1.2], majorRadius: 2 };

describe('the quartic written out', () => {
  it('has coefficients in world units that give the plotted F, over seeded rays (seed 9)', () => {
    const random = seededRandom(9);
    for (let k = 0; k < 200; k++) {
      const quartic: QuarticAlongRay = {
        coefficients: [random() * 4 - 3, random() * 2 - 1, random() * 2 - 1],
        tMin: -1 - random() * 5,
        span: [-1, 1],
        majorRadius: 0.5 + random() * 3,
      };
      const [c3, c2, c1, c0] = worldCoefficients(quartic);
      const F = worldQuartic(quartic);
      for (const t of [0, 0.7, 2.5, 6]) {
        const expanded = t ** 4 + (c3 ?? 0) * t ** 3 + (c2 ?? 0) * t ** 2 + (c1 ?? 0) * t + (c0 ?? 0);
        expect(expanded, `ray ${k} (seed 9), t = ${t}`).toBeCloseTo(F(t), 6);
      }
    }
  });

  it('is MathML with its coefficients as numbers, signs as operators, on two lines', () => {
    // c3 = 4·(−2)·2 = −16, c2 = (24 − 1.5)·4 = 90, c1 = (−32 + 6 + 0.25)·8 = −206, c0 = 16·(16 − 6 − 0.5 + 0.3) = 156.8
    expect(worldCoefficients(QUARTIC).map((c) => Number(c.toPrecision(6)))).toEqual([-16, 90, -206, 156.8]);
    const text = mathText(quarticMath(QUARTIC));
    expect(
      text.startsWith(
        '<math display="block"><mtable columnalign="left"><mtr><mtd><mrow><mi>F</mi><mo>(</mo><mi>t</mi><mo>)</mo><mo>=</mo>',
      ),
    ).toBe(true);
    expect(text).toContain(
      '<msup><mi>t</mi><mn>4</mn></msup><mo>−</mo><mn>16</mn><mo>\u2062</mo><msup><mi>t</mi><mn>3</mn></msup>',
    );
    expect(text).toContain('<mo>+</mo><mn>90</mn><mo>\u2062</mo><msup><mi>t</mi><mn>2</mn></msup></mrow></mtd></mtr>');
    expect(text).toContain(
      '<mspace width="2em"></mspace><mo>−</mo><mn>206</mn><mo>\u2062</mo><mi>t</mi><mo>+</mo><mn>156.8</mn>',
    );
    expect(text.endsWith('</mrow></mtd></mtr></mtable></math>')).toBe(true);
  });

  it('writes very large and very small coefficients with a power of ten', () => {
    const far: QuarticAlongRay = { coefficients: [-1.5, 0.25, 0.3], tMin: -2000, span: [-1.2, 1.2], majorRadius: 1 };
    const text = mathText(quarticMath(far));
    expect(text).toMatch(/<mn>1\.6<\/mn><mo>×<\/mo><msup><mn>10<\/mn><mn>13<\/mn><\/msup>/);
  });
});

describe('the torus equation', () => {
  it('reads (x² + y² + z² + R² − r²)² = 4R²(x² + z²)', () => {
    const sq = (v: string) => `<msup><mi>${v}</mi><mn>2</mn></msup>`;
    expect(mathText(torusMath())).toBe(
      `<math display="block"><msup><mrow><mo>(</mo>${sq('x')}<mo>+</mo>${sq('y')}<mo>+</mo>${sq('z')}<mo>+</mo>${sq('R')}<mo>−</mo>${sq('r')}<mo>)</mo></mrow><mn>2</mn></msup><mo>=</mo><mn>4</mn>${sq('R')}<mrow><mo>(</mo>${sq('x')}<mo>+</mo>${sq('z')}<mo>)</mo></mrow></math>`,
    );
  });
});
