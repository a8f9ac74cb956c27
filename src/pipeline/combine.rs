//! The `GL_COMBINE` texture environment (OpenGL 1.5 §3.8.13, tables 3.23
//! and 3.24): each of the RGB and alpha halves picks three arguments (a
//! source's colour or alpha, possibly inverted), combines them with one
//! function, scales and clamps the result.
//!
//! Colours are in [0, 255] units, as the rest of the texture stage has
//! them; the arithmetic is done in [0, 1] (so ADD_SIGNED's ½ and DOT3's
//! ½ offsets are the spec's).

use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::gl::texture::combine::{Combine, CombineHalf};

/// A combiner source, resolved once per state.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Source {
    /// The unit's own texel.
    Texture,
    Constant,
    Primary,
    Previous,
    /// `GL_TEXTUREn` of another textured unit (the crossbar): its texel, by
    /// its slot among the textured units.
    Unit(usize),
    /// `GL_TEXTUREn` of a unit that does not texture: (0, 0, 0, 0), as
    /// Mesa's fixed-function fragment program reads such a unit.
    Zero,
}

/// One half of the combiner, ready to run.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Half {
    function: GLenum,
    sources: [Source; 3],
    operands: [GLenum; 3],
    scale: f32,
}

/// The combiner of a texture unit for the current state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CombineSetup {
    rgb: Half,
    alpha: Half,
}

/// The colours a combiner reads, each RGBA in [0, 1] (the textured units'
/// texels × 255, by slot).
pub struct Inputs<'a> {
    pub texture: [f32; 4],
    pub constant: [f32; 4],
    pub primary: [f32; 4],
    pub previous: [f32; 4],
    pub texels: &'a [[f32; 4]],
}

impl Inputs<'_> {
    fn of(&self, s: Source) -> [f32; 4] {
        match s {
            Source::Texture => self.texture,
            Source::Constant => self.constant,
            Source::Primary => self.primary,
            Source::Previous => self.previous,
            Source::Unit(slot) => self.texels[slot].map(|v| v / 255.0),
            Source::Zero => [0.0; 4],
        }
    }
}

/// Where the textured units' texels are: `slots[n]` is unit n's slot, and
/// `own` the unit whose combiner this is.
pub struct UnitSlots<'a> {
    pub slots: &'a [Option<usize>],
    pub own: usize,
}

fn resolve(h: &CombineHalf, units: &UnitSlots<'_>) -> Half {
    Half {
        function: h.function,
        sources: h.sources.map(|s| match s {
            GL_CONSTANT => Source::Constant,
            GL_PRIMARY_COLOR => Source::Primary,
            GL_PREVIOUS => Source::Previous,
            GL_TEXTURE => Source::Texture,
            // GL_TEXTUREn (validated by glTexEnv).
            s => {
                let n = (s - GL_TEXTURE0) as usize;
                if n == units.own {
                    Source::Texture
                } else {
                    units.slots.get(n).copied().flatten().map_or(Source::Zero, Source::Unit)
                }
            }
        }),
        operands: h.operands,
        scale: h.scale,
    }
}

impl CombineSetup {
    pub fn new(c: &Combine, units: &UnitSlots<'_>) -> CombineSetup {
        CombineSetup {
            rgb: resolve(&c.rgb, units),
            alpha: resolve(&c.alpha, units),
        }
    }

    /// The combined colour, RGBA in [0, 1].
    pub fn apply(&self, inputs: &Inputs) -> [f32; 4] {
        // The RGB arguments (table 3.24's operands).
        let rgb_arg = |k: usize| -> [f32; 3] {
            let c = inputs.of(self.rgb.sources[k]);
            match self.rgb.operands[k] {
                GL_ONE_MINUS_SRC_COLOR => [1.0 - c[0], 1.0 - c[1], 1.0 - c[2]],
                GL_SRC_ALPHA => [c[3]; 3],
                GL_ONE_MINUS_SRC_ALPHA => [1.0 - c[3]; 3],
                _ => [c[0], c[1], c[2]],
            }
        };
        let alpha_arg = |k: usize| -> f32 {
            let a = inputs.of(self.alpha.sources[k])[3];
            if self.alpha.operands[k] == GL_ONE_MINUS_SRC_ALPHA {
                1.0 - a
            } else {
                a
            }
        };
        // Only the arguments a function reads are looked up.
        let uses = |f: GLenum| match f {
            GL_REPLACE => 1,
            GL_INTERPOLATE => 3,
            _ => 2,
        };
        let mut a = [[0.0f32; 3]; 3];
        for (k, arg) in a.iter_mut().enumerate().take(uses(self.rgb.function)) {
            *arg = rgb_arg(k);
        }
        let clamp = |v: f32, scale: f32| (v * scale).clamp(0.0, 1.0);
        let dot3 = || 4.0 * (0..3).map(|k| (a[0][k] - 0.5) * (a[1][k] - 0.5)).sum::<f32>();
        let mut out = [0.0f32; 4];
        match self.rgb.function {
            GL_DOT3_RGB | GL_DOT3_RGBA => {
                let d = dot3();
                out = [clamp(d, self.rgb.scale); 4];
                if self.rgb.function == GL_DOT3_RGBA {
                    // The dot product is the alpha too (COMBINE_ALPHA is
                    // ignored), scaled by ALPHA_SCALE as both Mesa drivers do.
                    out[3] = clamp(d, self.alpha.scale);
                    return out;
                }
            }
            f => {
                for k in 0..3 {
                    out[k] = clamp(function(f, [a[0][k], a[1][k], a[2][k]]), self.rgb.scale);
                }
            }
        }
        let mut b = [0.0f32; 3];
        for (k, arg) in b.iter_mut().enumerate().take(uses(self.alpha.function)) {
            *arg = alpha_arg(k);
        }
        out[3] = clamp(function(self.alpha.function, b), self.alpha.scale);
        out
    }
}

/// Table 3.23's functions of the arguments (DOT3 aside).
#[inline]
fn function(f: GLenum, a: [f32; 3]) -> f32 {
    match f {
        GL_REPLACE => a[0],
        GL_ADD => a[0] + a[1],
        GL_ADD_SIGNED => a[0] + a[1] - 0.5,
        GL_INTERPOLATE => a[0] * a[2] + a[1] * (1.0 - a[2]),
        GL_SUBTRACT => a[0] - a[1],
        _ => a[0] * a[1],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXELS: [[f32; 4]; 2] = [[255.0, 127.5, 63.75, 127.5], [0.0, 51.0, 255.0, 255.0]];

    fn inputs() -> Inputs<'static> {
        Inputs {
            texture: [1.0, 0.5, 0.25, 0.5],
            constant: [0.0, 0.0, 1.0, 0.25],
            primary: [0.5, 0.5, 0.5, 1.0],
            previous: [0.5, 0.5, 0.5, 1.0],
            texels: &TEXELS,
        }
    }

    /// Unit 0 combining, units 0 and 2 textured (slots 0 and 1).
    const UNITS: UnitSlots<'static> = UnitSlots {
        slots: &[Some(0), None, Some(1)],
        own: 0,
    };

    fn run(set: &[(GLenum, GLenum)]) -> [f32; 4] {
        let mut c = Combine::default();
        for &(p, v) in set {
            c.set(p, v as f32, 8).unwrap();
        }
        CombineSetup::new(&c, &UNITS).apply(&inputs())
    }

    #[test]
    fn functions_operands_and_scales() {
        // The default: texture × previous for both halves.
        assert_eq!(run(&[]), [0.5, 0.25, 0.125, 0.5]);
        assert_eq!(
            run(&[(GL_COMBINE_RGB, GL_ADD_SIGNED), (GL_COMBINE_ALPHA, GL_SUBTRACT)]),
            [1.0, 0.5, 0.25, 0.0]
        );
        // INTERPOLATE: texture·constant.alpha-as-weight … with source 2 the
        // constant's alpha (operand 2 defaults to SRC_ALPHA).
        assert_eq!(run(&[(GL_COMBINE_RGB, GL_INTERPOLATE)]), [0.625, 0.5, 0.4375, 0.5]);
        let mut c = Combine::default();
        c.set(GL_COMBINE_RGB, GL_REPLACE as f32, 1).unwrap();
        c.set(GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR as f32, 1).unwrap();
        c.set(GL_RGB_SCALE, 2.0, 1).unwrap();
        assert_eq!(CombineSetup::new(&c, &UNITS).apply(&inputs()), [0.0, 1.0, 1.0, 0.5]);
    }

    #[test]
    fn dot3() {
        // (1−½)(½−½)·4 + (½−½)… = 0 for the grey previous colour; against
        // the texture itself: 4·(¼ + 0 + 1/16) = 1.25, clamped.
        assert_eq!(run(&[(GL_COMBINE_RGB, GL_DOT3_RGB)]), [0.0, 0.0, 0.0, 0.5]);
        assert_eq!(
            run(&[(GL_COMBINE_RGB, GL_DOT3_RGBA), (GL_SOURCE1_RGB, GL_TEXTURE)]),
            [1.0; 4]
        );
    }

    #[test]
    fn crossbar_sources_read_other_units() {
        // GL_TEXTURE2 is slot 1's texel; GL_TEXTURE0 the unit's own; a unit
        // that does not texture reads as zero.
        let replace = |src: GLenum| run(&[(GL_COMBINE_RGB, GL_REPLACE), (GL_SOURCE0_RGB, src)]);
        assert_eq!(replace(GL_TEXTURE2), [0.0, 0.2, 1.0, 0.5]);
        assert_eq!(replace(GL_TEXTURE0), [1.0, 0.5, 0.25, 0.5]);
        assert_eq!(replace(GL_TEXTURE1), [0.0, 0.0, 0.0, 0.5]);
    }
}
