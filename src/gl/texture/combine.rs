//! The `GL_COMBINE` texture environment's state (OpenGL 1.5 §3.8.13, from
//! ARB_texture_env_combine and ARB_texture_env_dot3): the RGB and alpha
//! functions, their three sources and operands, and the two scales, as
//! `glTexEnv` sets them and `glGetTexEnv` reads them.

use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::gl::error::{GlError, GlResult, check_enum};

/// One half (RGB or alpha) of the combiner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CombineHalf {
    /// `GL_COMBINE_RGB` / `GL_COMBINE_ALPHA`.
    pub function: GLenum,
    /// `GL_SOURCEn_RGB` / `GL_SOURCEn_ALPHA`.
    pub sources: [GLenum; 3],
    /// `GL_OPERANDn_RGB` / `GL_OPERANDn_ALPHA`.
    pub operands: [GLenum; 3],
    /// `GL_RGB_SCALE` / `GL_ALPHA_SCALE`: 1, 2 or 4.
    pub scale: f32,
}

/// The combiner's state of a texture unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combine {
    pub rgb: CombineHalf,
    pub alpha: CombineHalf,
}

impl Default for Combine {
    fn default() -> Self {
        let sources = [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT];
        Combine {
            rgb: CombineHalf {
                function: GL_MODULATE,
                sources,
                operands: [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
                scale: 1.0,
            },
            alpha: CombineHalf {
                function: GL_MODULATE,
                sources,
                operands: [GL_SRC_ALPHA; 3],
                scale: 1.0,
            },
        }
    }
}

/// Whether `pname` is one of the combiner's `glTexEnv` names.
pub fn is_combine_param(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_COMBINE_RGB
            | GL_COMBINE_ALPHA
            | GL_SOURCE0_RGB..=GL_SOURCE2_RGB
            | GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA
            | GL_OPERAND0_RGB..=GL_OPERAND2_RGB
            | GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA
            | GL_RGB_SCALE
            | GL_ALPHA_SCALE
    )
}

/// Whether `source` names a source the combiner takes. `units` is the number
/// of texture units: `GL_TEXTUREn` names unit n's texel (the crossbar of
/// ARB_texture_env_crossbar, core in GL 1.4).
fn valid_source(source: GLenum, units: u32) -> bool {
    matches!(source, GL_TEXTURE | GL_CONSTANT | GL_PRIMARY_COLOR | GL_PREVIOUS)
        || (GL_TEXTURE0..GL_TEXTURE0 + units).contains(&source)
}

impl Combine {
    /// `glTexEnv(GL_TEXTURE_ENV, pname, v)` for a combiner name.
    pub fn set(&mut self, pname: GLenum, v: f32, units: u32) -> GlResult {
        let e = v as GLenum;
        match pname {
            GL_COMBINE_RGB => {
                check_enum(matches!(
                    e,
                    GL_REPLACE
                        | GL_MODULATE
                        | GL_ADD
                        | GL_ADD_SIGNED
                        | GL_INTERPOLATE
                        | GL_SUBTRACT
                        | GL_DOT3_RGB
                        | GL_DOT3_RGBA
                ))?;
                self.rgb.function = e;
            }
            GL_COMBINE_ALPHA => {
                check_enum(matches!(
                    e,
                    GL_REPLACE | GL_MODULATE | GL_ADD | GL_ADD_SIGNED | GL_INTERPOLATE | GL_SUBTRACT
                ))?;
                self.alpha.function = e;
            }
            GL_SOURCE0_RGB..=GL_SOURCE2_RGB => {
                check_enum(valid_source(e, units))?;
                self.rgb.sources[(pname - GL_SOURCE0_RGB) as usize] = e;
            }
            GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA => {
                check_enum(valid_source(e, units))?;
                self.alpha.sources[(pname - GL_SOURCE0_ALPHA) as usize] = e;
            }
            GL_OPERAND0_RGB..=GL_OPERAND2_RGB => {
                check_enum(matches!(
                    e,
                    GL_SRC_COLOR | GL_ONE_MINUS_SRC_COLOR | GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA
                ))?;
                self.rgb.operands[(pname - GL_OPERAND0_RGB) as usize] = e;
            }
            GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA => {
                check_enum(matches!(e, GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA))?;
                self.alpha.operands[(pname - GL_OPERAND0_ALPHA) as usize] = e;
            }
            GL_RGB_SCALE | GL_ALPHA_SCALE => {
                if ![1.0, 2.0, 4.0].contains(&v) {
                    return Err(GlError::InvalidValue);
                }
                if pname == GL_RGB_SCALE {
                    self.rgb.scale = v;
                } else {
                    self.alpha.scale = v;
                }
            }
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// `glGetTexEnv` of a combiner name: the value, and whether it is an enum.
    pub fn get(&self, pname: GLenum) -> Option<(f32, bool)> {
        let e = |v: GLenum| Some((v as f32, true));
        match pname {
            GL_COMBINE_RGB => e(self.rgb.function),
            GL_COMBINE_ALPHA => e(self.alpha.function),
            GL_SOURCE0_RGB..=GL_SOURCE2_RGB => e(self.rgb.sources[(pname - GL_SOURCE0_RGB) as usize]),
            GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA => e(self.alpha.sources[(pname - GL_SOURCE0_ALPHA) as usize]),
            GL_OPERAND0_RGB..=GL_OPERAND2_RGB => e(self.rgb.operands[(pname - GL_OPERAND0_RGB) as usize]),
            GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA => e(self.alpha.operands[(pname - GL_OPERAND0_ALPHA) as usize]),
            GL_RGB_SCALE => Some((self.rgb.scale, false)),
            GL_ALPHA_SCALE => Some((self.alpha.scale, false)),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combine_parameters_are_checked() {
        let mut c = Combine::default();
        assert_eq!(c.set(GL_COMBINE_RGB, GL_DOT3_RGBA as f32, 1), Ok(()));
        assert_eq!(
            c.set(GL_COMBINE_ALPHA, GL_DOT3_RGB as f32, 1),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(c.set(GL_SOURCE1_ALPHA, GL_TEXTURE0 as f32, 1), Ok(()));
        assert_eq!(
            c.set(GL_SOURCE1_ALPHA, GL_TEXTURE1 as f32, 1),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            c.set(GL_OPERAND2_ALPHA, GL_SRC_COLOR as f32, 1),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(c.set(GL_RGB_SCALE, 3.0, 1), Err(GlError::InvalidValue));
        assert_eq!(c.set(GL_ALPHA_SCALE, 4.0, 1), Ok(()));
        assert_eq!(c.get(GL_SOURCE1_ALPHA), Some((GL_TEXTURE0 as f32, true)));
        assert_eq!(c.get(GL_ALPHA_SCALE), Some((4.0, false)));
        assert_eq!(c.get(GL_OPERAND2_RGB), Some((GL_SRC_ALPHA as f32, true)));
    }
}
