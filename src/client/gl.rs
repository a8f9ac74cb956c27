//! The GL calls of GLU and GLUT geometry: immediate mode, the matrices GLU
//! multiplies in, and what GLUT's fonts need, looked up like the OSMesa
//! table (so that over Mesa they are Mesa's).

use core::ffi::c_void;
use std::sync::OnceLock;

use super::resolve;
use crate::abi::types::{GLbitfield, GLdouble, GLenum, GLfloat, GLint, GLsizei, GLubyte};

type VoidFn = unsafe extern "C" fn();
type BeginFn = unsafe extern "C" fn(GLenum);
type Float2Fn = unsafe extern "C" fn(GLfloat, GLfloat);
type Float3Fn = unsafe extern "C" fn(GLfloat, GLfloat, GLfloat);
type Float4Fn = unsafe extern "C" fn(GLfloat, GLfloat, GLfloat, GLfloat);
type GetFloatvFn = unsafe extern "C" fn(GLenum, *mut GLfloat);
type PixelStoreiFn = unsafe extern "C" fn(GLenum, GLint);
type BitmapFn = unsafe extern "C" fn(GLsizei, GLsizei, GLfloat, GLfloat, GLfloat, GLfloat, *const GLubyte);
type BitfieldFn = unsafe extern "C" fn(GLbitfield);
type Double3Fn = unsafe extern "C" fn(GLdouble, GLdouble, GLdouble);
type Double6Fn = unsafe extern "C" fn(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble);
type MatrixfFn = unsafe extern "C" fn(*const GLfloat);
type MatrixdFn = unsafe extern "C" fn(*const GLdouble);
type GetIntegervFn = unsafe extern "C" fn(GLenum, *mut GLint);
type Enum2Fn = unsafe extern "C" fn(GLenum, GLenum);

/// The GL functions GLU and GLUT shapes and fonts draw with.
pub struct Gl {
    begin: Option<BeginFn>,
    end: Option<VoidFn>,
    normal3f: Option<Float3Fn>,
    tex_coord2f: Option<Float2Fn>,
    tex_coord4f: Option<Float4Fn>,
    vertex2f: Option<Float2Fn>,
    vertex3f: Option<Float3Fn>,
    color4f: Option<Float4Fn>,
    translatef: Option<Float3Fn>,
    translated: Option<Double3Fn>,
    scalef: Option<Float3Fn>,
    mult_matrixf: Option<MatrixfFn>,
    mult_matrixd: Option<MatrixdFn>,
    ortho: Option<Double6Fn>,
    get_floatv: Option<GetFloatvFn>,
    pixel_storei: Option<PixelStoreiFn>,
    push_client_attrib: Option<BitfieldFn>,
    pop_client_attrib: Option<VoidFn>,
    bitmap: Option<BitmapFn>,
    vertex4f: Option<Float4Fn>,
    get_integerv: Option<GetIntegervFn>,
    polygon_mode: Option<Enum2Fn>,
    push_attrib: Option<BitfieldFn>,
    pop_attrib: Option<VoidFn>,
}

impl Gl {
    fn resolve() -> Gl {
        Gl {
            begin: resolve!("glBegin", BeginFn),
            end: resolve!("glEnd", VoidFn),
            normal3f: resolve!("glNormal3f", Float3Fn),
            tex_coord2f: resolve!("glTexCoord2f", Float2Fn),
            tex_coord4f: resolve!("glTexCoord4f", Float4Fn),
            vertex2f: resolve!("glVertex2f", Float2Fn),
            vertex3f: resolve!("glVertex3f", Float3Fn),
            color4f: resolve!("glColor4f", Float4Fn),
            translatef: resolve!("glTranslatef", Float3Fn),
            translated: resolve!("glTranslated", Double3Fn),
            scalef: resolve!("glScalef", Float3Fn),
            mult_matrixf: resolve!("glMultMatrixf", MatrixfFn),
            mult_matrixd: resolve!("glMultMatrixd", MatrixdFn),
            ortho: resolve!("glOrtho", Double6Fn),
            get_floatv: resolve!("glGetFloatv", GetFloatvFn),
            pixel_storei: resolve!("glPixelStorei", PixelStoreiFn),
            push_client_attrib: resolve!("glPushClientAttrib", BitfieldFn),
            pop_client_attrib: resolve!("glPopClientAttrib", VoidFn),
            bitmap: resolve!("glBitmap", BitmapFn),
            vertex4f: resolve!("glVertex4f", Float4Fn),
            get_integerv: resolve!("glGetIntegerv", GetIntegervFn),
            polygon_mode: resolve!("glPolygonMode", Enum2Fn),
            push_attrib: resolve!("glPushAttrib", BitfieldFn),
            pop_attrib: resolve!("glPopAttrib", VoidFn),
        }
    }

    pub fn translate(&self, x: f32, y: f32, z: f32) {
        if let Some(f) = self.translatef {
            // SAFETY: plain float arguments.
            unsafe { f(x, y, z) }
        }
    }

    pub fn translate_d(&self, x: f64, y: f64, z: f64) {
        if let Some(f) = self.translated {
            // SAFETY: plain double arguments.
            unsafe { f(x, y, z) }
        }
    }

    pub fn scale(&self, x: f32, y: f32, z: f32) {
        if let Some(f) = self.scalef {
            // SAFETY: plain float arguments.
            unsafe { f(x, y, z) }
        }
    }

    /// `glMultMatrixf` (column-major, as the GL stores it).
    pub fn mult_matrix_f(&self, m: &[f32; 16]) {
        if let Some(f) = self.mult_matrixf {
            // SAFETY: the GL reads 16 floats, which `m` holds.
            unsafe { f(m.as_ptr()) }
        }
    }

    /// `glMultMatrixd` (column-major, as the GL stores it).
    pub fn mult_matrix_d(&self, m: &[f64; 16]) {
        if let Some(f) = self.mult_matrixd {
            // SAFETY: the GL reads 16 doubles, which `m` holds.
            unsafe { f(m.as_ptr()) }
        }
    }

    pub fn ortho(&self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        if let Some(f) = self.ortho {
            // SAFETY: plain double arguments.
            unsafe { f(left, right, bottom, top, near, far) }
        }
    }

    pub fn color(&self, c: [f32; 4]) {
        if let Some(f) = self.color4f {
            // SAFETY: plain float arguments.
            unsafe { f(c[0], c[1], c[2], c[3]) }
        }
    }

    /// `glGetFloatv` of a state with up to four values.
    pub fn get_float4(&self, pname: GLenum) -> Option<[f32; 4]> {
        let f = self.get_floatv?;
        // Room for the largest state a query writes (a matrix).
        let mut v = [0.0f32; 16];
        // SAFETY: 16 floats cover every glGet result.
        unsafe { f(pname, v.as_mut_ptr()) };
        Some([v[0], v[1], v[2], v[3]])
    }

    /// `glGetFloatv` of a matrix.
    pub fn get_matrix(&self, pname: GLenum) -> Option<[f32; 16]> {
        let f = self.get_floatv?;
        let mut v = [0.0f32; 16];
        // SAFETY: 16 floats cover every glGet result.
        unsafe { f(pname, v.as_mut_ptr()) };
        Some(v)
    }

    /// `glGetIntegerv` of a state with up to four values.
    pub fn get_integer4(&self, pname: GLenum) -> Option<[i32; 4]> {
        let f = self.get_integerv?;
        let mut v = [0i32; 16];
        // SAFETY: 16 ints cover every glGet result.
        unsafe { f(pname, v.as_mut_ptr()) };
        Some([v[0], v[1], v[2], v[3]])
    }

    /// `glVertex4f`.
    pub fn vertex4(&self, v: [f32; 4]) {
        if let Some(f) = self.vertex4f {
            // SAFETY: plain float arguments.
            unsafe { f(v[0], v[1], v[2], v[3]) }
        }
    }

    /// `glTexCoord4f`.
    pub fn tex_coord4(&self, t: [f32; 4]) {
        if let Some(f) = self.tex_coord4f {
            // SAFETY: plain float arguments.
            unsafe { f(t[0], t[1], t[2], t[3]) }
        }
    }

    /// `glPolygonMode`.
    pub fn polygon_mode(&self, face: GLenum, mode: GLenum) {
        if let Some(f) = self.polygon_mode {
            // SAFETY: plain enum arguments.
            unsafe { f(face, mode) }
        }
    }

    /// `glPushAttrib`.
    pub fn push_attrib(&self, mask: GLbitfield) {
        if let Some(f) = self.push_attrib {
            // SAFETY: plain bitfield argument.
            unsafe { f(mask) }
        }
    }

    /// `glPopAttrib`.
    pub fn pop_attrib(&self) {
        if let Some(f) = self.pop_attrib {
            // SAFETY: no arguments.
            unsafe { f() }
        }
    }

    /// Sets the current normal and texture coordinates (restoring them).
    pub fn set_normal_and_tex(&self, n: [f32; 4], t: [f32; 4]) {
        if let Some(f) = self.normal3f {
            // SAFETY: plain float arguments.
            unsafe { f(n[0], n[1], n[2]) }
        }
        if let Some(f) = self.tex_coord4f {
            // SAFETY: plain float arguments.
            unsafe { f(t[0], t[1], t[2], t[3]) }
        }
    }

    pub fn pixel_store(&self, pname: GLenum, value: i32) {
        if let Some(f) = self.pixel_storei {
            // SAFETY: plain integer arguments.
            unsafe { f(pname, value) }
        }
    }

    /// `glPushClientAttrib`.
    pub fn push_client_attrib(&self, mask: GLbitfield) {
        if let Some(f) = self.push_client_attrib {
            // SAFETY: plain bitfield argument.
            unsafe { f(mask) }
        }
    }

    /// `glPopClientAttrib`.
    pub fn pop_client_attrib(&self) {
        if let Some(f) = self.pop_client_attrib {
            // SAFETY: no arguments.
            unsafe { f() }
        }
    }

    /// `glBitmap` of `width` × `height` bits, rows of ⌈width/8⌉ bytes with
    /// no padding (the caller has set `GL_UNPACK_ALIGNMENT` to 1 and the
    /// other unpack modes to their defaults). Nothing is drawn when `bits`
    /// is shorter than that.
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(&self, width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, bits: &[u8]) {
        let (w, h) = (width.max(0) as usize, height.max(0) as usize);
        let (w, h, ptr) = if bits.len() >= w.div_ceil(8) * h {
            (width, height, bits.as_ptr())
        } else {
            (0, 0, std::ptr::null())
        };
        if let Some(f) = self.bitmap {
            // SAFETY: `ptr` is null with an empty bitmap, or points to
            // h rows of ⌈w/8⌉ bytes, which is what the GL reads under the
            // unpack modes the caller set.
            unsafe { f(w, h, xorig, yorig, xmove, ymove, ptr) }
        }
    }
}

/// The drawing table, resolved on first use.
pub fn gl() -> &'static Gl {
    static GL: OnceLock<Gl> = OnceLock::new();
    GL.get_or_init(Gl::resolve)
}

/// Where GLU and GLUT geometry goes: the GL's immediate mode, or (in
/// tests) a recorder.
pub trait Immediate {
    fn begin(&mut self, mode: GLenum);
    fn end(&mut self);
    fn normal(&mut self, x: f32, y: f32, z: f32);
    fn tex_coord(&mut self, s: f32, t: f32);
    fn vertex(&mut self, x: f32, y: f32, z: f32);
    /// `glVertex2f` (stroke fonts send two coordinates).
    fn vertex2(&mut self, x: f32, y: f32);
}

/// [`Immediate`] calls into the GL through [`gl`].
pub struct GlSink;

impl Immediate for GlSink {
    fn begin(&mut self, mode: GLenum) {
        if let Some(f) = gl().begin {
            // SAFETY: plain enum argument.
            unsafe { f(mode) }
        }
    }
    fn end(&mut self) {
        if let Some(f) = gl().end {
            // SAFETY: no arguments.
            unsafe { f() }
        }
    }
    fn normal(&mut self, x: f32, y: f32, z: f32) {
        if let Some(f) = gl().normal3f {
            // SAFETY: plain float arguments.
            unsafe { f(x, y, z) }
        }
    }
    fn tex_coord(&mut self, s: f32, t: f32) {
        if let Some(f) = gl().tex_coord2f {
            // SAFETY: plain float arguments.
            unsafe { f(s, t) }
        }
    }
    fn vertex(&mut self, x: f32, y: f32, z: f32) {
        if let Some(f) = gl().vertex3f {
            // SAFETY: plain float arguments.
            unsafe { f(x, y, z) }
        }
    }
    fn vertex2(&mut self, x: f32, y: f32) {
        if let Some(f) = gl().vertex2f {
            // SAFETY: plain float arguments.
            unsafe { f(x, y) }
        }
    }
}
