//! `glBegin`/`glEnd`, `glEdgeFlag`, and the helpers behind the generated
//! vertex-attribute entry points in `attribs.rs`.

use crate::abi::gl::*;
use crate::abi::types::*;
pub use crate::ffi::boundary::array;
use crate::ffi::boundary::{attribute, command, command_anywhere, primitive_edge, quick};
use crate::gl::diagnostics;
use crate::gl::lists::{Attribute, Compiled};
use crate::gl::{Context, GlError};
use glam::{Vec3, Vec4};

/// Signed integer colour/normal components map to [-1, 1]: (2c + 1)/(2^b − 1).
pub fn snorm8(c: GLbyte) -> f32 {
    (2.0 * f32::from(c) + 1.0) / 255.0
}
pub fn snorm16(c: GLshort) -> f32 {
    (2.0 * f32::from(c) + 1.0) / 65535.0
}
pub fn snorm32(c: GLint) -> f32 {
    ((2.0 * f64::from(c) + 1.0) / 4294967295.0) as f32
}
/// Unsigned ones map to [0, 1]: c/(2^b − 1).
#[inline(always)]
pub fn unorm8(c: GLubyte) -> f32 {
    UNORM8[usize::from(c)]
}

/// c/255 for every byte c, divided when compiled (the same correctly
/// rounded quotients): `glColor3ub` looks its three up instead of dividing.
static UNORM8: [f32; 256] = {
    let mut t = [0.0; 256];
    let mut c = 0;
    while c < 256 {
        t[c] = c as f32 / 255.0;
        c += 1;
    }
    t
};
pub fn unorm16(c: GLushort) -> f32 {
    f32::from(c) / 65535.0
}
pub fn unorm32(c: GLuint) -> f32 {
    (f64::from(c) / 4294967295.0) as f32
}

fn null_pointer(name: &'static str) {
    command_anywhere(name, move |_| Err(GlError::InvalidValue));
}

/// Runs `f` on `v`, or raises `GL_INVALID_VALUE` for a null array.
#[inline(always)]
fn with_array<const N: usize>(name: &'static str, v: Option<[f32; N]>, f: fn(&'static str, [f32; N])) {
    match v {
        Some(v) => f(name, v),
        None => null_pointer(name),
    }
}

// The current attributes' setters for [`quick`]: stores only.
#[inline(always)]
fn set_color(ctx: &mut Context, c: Vec4) -> bool {
    ctx.set_color(c);
    true
}
#[inline(always)]
fn set_normal(ctx: &mut Context, n: Vec3) -> bool {
    ctx.set_normal(n);
    true
}
#[inline(always)]
fn set_texcoord(ctx: &mut Context, t: Vec4) -> bool {
    ctx.set_texcoord(t);
    true
}

// The per-vertex helpers are inlined into each entry point: called, they
// read back the array the entry point had just stored component by
// component, and the load waited for the stores (a third of glColor3f).
// Each tries the command's fast path first ([`quick`]: a few tests, then
// the stores of the attribute or of the vertex into the batch, with no
// call); everything else (no context on the fast slot, a list being
// compiled, the misuse report, a vertex the batch does not take) goes
// through the full path, out of line, with the components in registers:
// inlined, its cold paths made the entry point keep a frame and store its
// arguments up front.
#[inline(always)]
pub fn vertex(name: &'static str, v: [f32; 4]) {
    let object = Vec4::new(v[0], v[1], v[2], v[3]);
    if !quick(object, Context::push_vertex_quick) {
        vertex_full(name, v[0], v[1], v[2], v[3]);
    }
}
#[inline(never)]
fn vertex_full(name: &'static str, x: f32, y: f32, z: f32, w: f32) {
    // The vector is built in registers and both closures take it by value:
    // captured by reference, the closures' pointer was copied into the
    // panic guard's frame by a 16-byte load that waited for the stores.
    let object = Vec4::new(x, y, z, w);
    attribute(
        name,
        move || Compiled::attribute(Attribute::Vertex, object.to_array()),
        move |ctx| {
            if diagnostics::enabled() {
                diagnostics::on_vertex(ctx);
            }
            ctx.vertex(object);
        },
    );
}
#[inline(always)]
pub fn vertexv(name: &'static str, v: Option<[f32; 4]>) {
    with_array(name, v, vertex);
}

#[inline(always)]
pub fn color(name: &'static str, c: [f32; 4]) {
    let color = Vec4::new(c[0], c[1], c[2], c[3]);
    if !quick(color, set_color) {
        color_full(name, c[0], c[1], c[2], c[3]);
    }
}
#[inline(never)]
fn color_full(name: &'static str, r: f32, g: f32, b: f32, a: f32) {
    let color = Vec4::new(r, g, b, a);
    attribute(
        name,
        move || Compiled::attribute(Attribute::Color, color.to_array()),
        move |ctx| ctx.set_color(color),
    );
}
#[inline(always)]
pub fn colorv(name: &'static str, c: Option<[f32; 4]>) {
    with_array(name, c, color);
}

#[inline(always)]
pub fn normal(name: &'static str, n: [f32; 3]) {
    let normal = Vec3::new(n[0], n[1], n[2]);
    if !quick(normal, set_normal) {
        normal_full(name, n[0], n[1], n[2]);
    }
}
#[inline(never)]
fn normal_full(name: &'static str, x: f32, y: f32, z: f32) {
    let normal = Vec3::new(x, y, z);
    attribute(
        name,
        move || Compiled::Normal(normal.to_array()),
        move |ctx| ctx.set_normal(normal),
    );
}
#[inline(always)]
pub fn normalv(name: &'static str, n: Option<[f32; 3]>) {
    with_array(name, n, normal);
}

#[inline(always)]
pub fn texcoord(name: &'static str, t: [f32; 4]) {
    let coords = Vec4::from_array(t);
    if !quick(coords, set_texcoord) {
        texcoord_full(name, t[0], t[1], t[2], t[3]);
    }
}
#[inline(never)]
fn texcoord_full(name: &'static str, s: f32, t: f32, r: f32, q: f32) {
    let coords = Vec4::new(s, t, r, q);
    attribute(
        name,
        move || Compiled::attribute(Attribute::TexCoord, coords.to_array()),
        move |ctx| ctx.set_texcoord(coords),
    );
}
#[inline(always)]
pub fn texcoordv(name: &'static str, t: Option<[f32; 4]>) {
    with_array(name, t, texcoord);
}

/// `glMultiTexCoord`: unit 0's coordinates are `glTexCoord`'s (recorded
/// inline in a list); the other units' are recorded as commands. Units past
/// `GL_MAX_TEXTURE_UNITS` in the enum range are accepted and dropped (no
/// error, as in Mesa); other targets raise `GL_INVALID_ENUM`.
pub fn texcoord_unit(name: &'static str, target: GLenum, t: [f32; 4]) {
    match crate::gl::texture::unit_index(target) {
        Ok(0) => texcoord(name, t),
        Ok(unit) => command_anywhere(name, move |ctx| {
            ctx.set_unit_texcoord(unit, Vec4::from_array(t));
            Ok(())
        }),
        Err(_) if (GL_TEXTURE0..=GL_TEXTURE31).contains(&target) => {}
        Err(e) => command_anywhere(name, move |_| Err(e)),
    }
}
pub fn texcoord_unitv(name: &'static str, target: GLenum, t: Option<[f32; 4]>) {
    match t {
        Some(t) => texcoord_unit(name, target, t),
        None => null_pointer(name),
    }
}

/// `glSecondaryColor` (GL 1.4): alpha stays 1, as the current secondary
/// colour's alpha is defined to be.
pub fn secondary_color(name: &'static str, c: [f32; 3]) {
    command_anywhere(name, move |ctx| {
        ctx.set_secondary_color(Vec4::new(c[0], c[1], c[2], 1.0));
        Ok(())
    });
}
pub fn secondary_colorv(name: &'static str, c: Option<[f32; 3]>) {
    with_array(name, c, secondary_color);
}

/// `glFogCoord` (GL 1.4).
pub fn fog_coord(name: &'static str, f: [f32; 1]) {
    command_anywhere(name, move |ctx| {
        ctx.set_fog_coord(f[0]);
        Ok(())
    });
}
pub fn fog_coordv(name: &'static str, f: Option<[f32; 1]>) {
    with_array(name, f, fog_coord);
}

/// `glIndex`: colour-index mode does not exist in softgl's RGBA contexts;
/// the current index has no effect on drawing.
pub fn index(name: &'static str, _i: [f32; 1]) {
    command_anywhere(name, move |_| Ok(()));
}
pub fn indexv(name: &'static str, i: Option<[f32; 1]>) {
    with_array(name, i, index);
}

pub fn rect(name: &'static str, r: [f32; 4]) {
    command(name, move |ctx| ctx.rect(r[0], r[1], r[2], r[3]));
}
pub fn rectv(name: &'static str, r: Option<[f32; 4]>) {
    with_array(name, r, rect);
}

#[unsafe(no_mangle)]
pub extern "C" fn glBegin(mode: GLenum) {
    primitive_edge("glBegin", |ctx| ctx.begin_immediate(mode), move |ctx| ctx.begin(mode));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEnd() {
    primitive_edge("glEnd", |ctx| ctx.end_immediate(), move |ctx| ctx.end());
}

#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    command_anywhere("glEdgeFlag", move |ctx| {
        ctx.set_edge_flag(flag != GL_FALSE);
        Ok(())
    });
}

/// # Safety
/// `flag` must be null or point to one `GLboolean`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    // SAFETY: glEdgeFlagv reads one GLboolean; null is checked.
    match unsafe { array::<GLboolean, 1>(flag) } {
        Some([f]) => glEdgeFlag(f),
        None => null_pointer("glEdgeFlagv"),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn unorm8_looks_up_the_quotients_of_a_division_at_run_time() {
        for c in 0..=u8::MAX {
            let divided = f32::from(std::hint::black_box(c)) / std::hint::black_box(255.0);
            assert_eq!(super::unorm8(c).to_bits(), divided.to_bits(), "{c}");
        }
    }
}
