//! Blending's GL 1.4 function and its extension names: `glBlendFuncSeparate`
//! (`GL_EXT_blend_func_separate`, `GL_INGR_blend_func_separate`), and the
//! `GL_EXT_blend_minmax` / `GL_EXT_blend_color` names of `glBlendEquation`
//! and `glBlendColor`.

use glam::Vec4;

use crate::abi::types::*;
use crate::ffi::gl::fragment_ops::{blend_color, blend_equation, blend_func_separate};

#[unsafe(no_mangle)]
pub extern "C" fn glBlendFuncSeparate(
    sfactorRGB: GLenum,
    dfactorRGB: GLenum,
    sfactorAlpha: GLenum,
    dfactorAlpha: GLenum,
) {
    blend_func_separate(
        "glBlendFuncSeparate",
        sfactorRGB,
        dfactorRGB,
        sfactorAlpha,
        dfactorAlpha,
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendFuncSeparateEXT(
    sfactorRGB: GLenum,
    dfactorRGB: GLenum,
    sfactorAlpha: GLenum,
    dfactorAlpha: GLenum,
) {
    blend_func_separate(
        "glBlendFuncSeparateEXT",
        sfactorRGB,
        dfactorRGB,
        sfactorAlpha,
        dfactorAlpha,
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendFuncSeparateINGR(
    sfactorRGB: GLenum,
    dfactorRGB: GLenum,
    sfactorAlpha: GLenum,
    dfactorAlpha: GLenum,
) {
    blend_func_separate(
        "glBlendFuncSeparateINGR",
        sfactorRGB,
        dfactorRGB,
        sfactorAlpha,
        dfactorAlpha,
    );
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquationEXT(mode: GLenum) {
    blend_equation("glBlendEquationEXT", mode);
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendColorEXT(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    blend_color("glBlendColorEXT", Vec4::new(red, green, blue, alpha));
}
