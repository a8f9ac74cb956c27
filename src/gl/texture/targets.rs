//! Texture targets (OpenGL 1.5 §3.8): one-, two- and three-dimensional
//! textures and cube maps, the targets each image command accepts, and
//! the cube map's face selection (§3.8.6).

use std::sync::Arc;

use super::image::{BaseFormat, TexImage};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::gl::error::{GlError, GlResult};

/// A texture target, in increasing enable precedence.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Target {
    D1,
    D2,
    D3,
    Cube,
}

impl Target {
    pub const ALL: [Target; 4] = [Target::D1, Target::D2, Target::D3, Target::Cube];

    pub fn index(self) -> usize {
        self as usize
    }

    /// The target `glBindTexture`, `glTexParameter` and `glEnable` name.
    pub fn of(target: GLenum) -> Option<Target> {
        Some(match target {
            GL_TEXTURE_1D => Target::D1,
            GL_TEXTURE_2D => Target::D2,
            GL_TEXTURE_3D => Target::D3,
            GL_TEXTURE_CUBE_MAP => Target::Cube,
            _ => return None,
        })
    }

    pub fn gl_enum(self) -> GLenum {
        match self {
            Target::D1 => GL_TEXTURE_1D,
            Target::D2 => GL_TEXTURE_2D,
            Target::D3 => GL_TEXTURE_3D,
            Target::Cube => GL_TEXTURE_CUBE_MAP,
        }
    }

    /// Coordinates that address a texel (a cube map's face images are 2D).
    pub fn dims(self) -> usize {
        match self {
            Target::D1 => 1,
            Target::D2 | Target::Cube => 2,
            Target::D3 => 3,
        }
    }

    /// `GL_MAX_TEXTURE_SIZE`, `GL_MAX_3D_TEXTURE_SIZE`,
    /// `GL_MAX_CUBE_MAP_TEXTURE_SIZE`: llvmpipe's.
    pub fn max_size(self) -> usize {
        match self {
            Target::D3 => MAX_3D_TEXTURE_SIZE,
            _ => super::MAX_TEXTURE_SIZE,
        }
    }

    /// The number of mipmap levels of the largest texture of this target.
    pub fn max_levels(self) -> usize {
        super::max_level_for(self.max_size()) + 1
    }
}

/// `GL_MAX_3D_TEXTURE_SIZE` (llvmpipe's: 12 levels).
pub const MAX_3D_TEXTURE_SIZE: usize = 2048;

/// The most bytes one texture image may take, as llvmpipe's resource limit
/// (1 GiB, counted at the size llvmpipe stores each texel with): larger
/// images fail the proxy check and are `GL_OUT_OF_MEMORY`.
pub const MAX_IMAGE_BYTES: u64 = 1 << 30;

/// Where a `glTexImage*` / `glCopyTexImage*` / `glGetTexImage` target
/// puts its image: the texture target, the cube face (0 otherwise) and
/// whether it is the proxy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageTarget {
    pub target: Target,
    pub face: usize,
    pub proxy: bool,
}

/// The image target of a `dims`-dimensional image command, or
/// `GL_INVALID_ENUM`. Proxies only when `proxy_ok`.
pub fn image_target(target: GLenum, dims: usize, proxy_ok: bool) -> GlResult<ImageTarget> {
    let t = |target, face, proxy| ImageTarget { target, face, proxy };
    let found = match (dims, target) {
        (1, GL_TEXTURE_1D) => t(Target::D1, 0, false),
        (1, GL_PROXY_TEXTURE_1D) => t(Target::D1, 0, true),
        (2, GL_TEXTURE_2D) => t(Target::D2, 0, false),
        (2, GL_PROXY_TEXTURE_2D) => t(Target::D2, 0, true),
        (2, GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) => {
            t(Target::Cube, (target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize, false)
        }
        (2, GL_PROXY_TEXTURE_CUBE_MAP) => t(Target::Cube, 0, true),
        (3, GL_TEXTURE_3D) => t(Target::D3, 0, false),
        (3, GL_PROXY_TEXTURE_3D) => t(Target::D3, 0, true),
        _ => return Err(GlError::InvalidEnum),
    };
    if found.proxy && !proxy_ok {
        return Err(GlError::InvalidEnum);
    }
    Ok(found)
}

/// Bytes per texel of the format llvmpipe stores `internal` in (for the
/// memory limit): 16-bit components for the 12- and 16-bit formats.
pub fn stored_bytes(internal: i32, base: BaseFormat) -> u64 {
    let wide = matches!(
        GLenum::try_from(internal).unwrap_or(0),
        GL_ALPHA12
            | GL_ALPHA16
            | GL_LUMINANCE12
            | GL_LUMINANCE16
            | GL_LUMINANCE12_ALPHA4
            | GL_LUMINANCE12_ALPHA12
            | GL_LUMINANCE16_ALPHA16
            | GL_INTENSITY12
            | GL_INTENSITY16
            | GL_RGB12
            | GL_RGB16
            | GL_RGBA12
            | GL_RGBA16
    );
    let comps = match base {
        BaseFormat::Alpha | BaseFormat::Luminance | BaseFormat::Intensity => 1,
        BaseFormat::LuminanceAlpha => 2,
        BaseFormat::Depth => return 4,
        BaseFormat::Rgb | BaseFormat::Rgba => 4,
    };
    comps * if wide { 2 } else { 1 }
}

impl TexImage {
    /// A `width × height × depth` image of one texel value.
    pub fn volume(
        size: [usize; 3],
        internal_format: i32,
        base: BaseFormat,
        border: i32,
        texel: [u8; 4],
    ) -> GlResult<TexImage> {
        let rows = size[1].checked_mul(size[2]).ok_or(GlError::OutOfMemory)?;
        let mut img = TexImage::filled(size[0], rows, internal_format, base, border, texel)?;
        img.height = size[1];
        img.depth = size[2];
        Ok(img)
    }

    /// The texel at (x, y, z).
    pub fn at(&self, x: usize, y: usize, z: usize) -> [u8; 4] {
        self.texels[(z * self.height + y) * self.width + x]
    }

    /// The size as [width, height, depth].
    pub fn size(&self) -> [usize; 3] {
        [self.width, self.height, self.depth]
    }

    /// An image of the same format with no texels, as proxies record.
    pub fn parameters_only(&self) -> TexImage {
        TexImage {
            texels: Arc::new(Vec::new()),
            ..self.clone()
        }
    }
}

/// The cube face a direction (s, t, r) selects and the coordinates on it
/// (table 3.21): the face of the major axis (ties go to x, then y, as
/// softpipe chooses), s' = (sc/|ma| + 1)/2, t' = (tc/|ma| + 1)/2.
pub fn cube_face(s: f32, t: f32, r: f32) -> (usize, f32, f32) {
    let (ax, ay, az) = (s.abs(), t.abs(), r.abs());
    let (face, sc, tc, ma) = if ax >= ay && ax >= az {
        if s >= 0.0 { (0, -r, -t, ax) } else { (1, r, -t, ax) }
    } else if ay >= az {
        if t >= 0.0 { (2, s, r, ay) } else { (3, s, -r, ay) }
    } else if r >= 0.0 {
        (4, s, -t, az)
    } else {
        (5, -s, -t, az)
    };
    if ma == 0.0 || !ma.is_finite() {
        return (face, 0.5, 0.5);
    }
    (face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_follow_the_major_axis() {
        assert_eq!(cube_face(1.0, 0.0, 0.0), (0, 0.5, 0.5));
        assert_eq!(cube_face(-2.0, 1.0, 0.0).0, 1);
        // t up on +x is toward -t in the face image.
        assert_eq!(cube_face(1.0, 0.5, 0.0), (0, 0.5, 0.25));
        assert_eq!(cube_face(0.0, 1.0, 0.5), (2, 0.5, 0.75));
        assert_eq!(cube_face(0.0, -1.0, 0.5), (3, 0.5, 0.25));
        assert_eq!(cube_face(0.5, 0.0, 1.0), (4, 0.75, 0.5));
        assert_eq!(cube_face(0.5, 0.0, -1.0), (5, 0.25, 0.5));
        assert_eq!(cube_face(0.0, 0.0, 0.0).1, 0.5);
    }

    #[test]
    fn image_targets_by_dimension() {
        assert_eq!(image_target(GL_TEXTURE_1D, 2, true), Err(GlError::InvalidEnum));
        let c = image_target(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 2, false).unwrap();
        assert_eq!((c.target, c.face, c.proxy), (Target::Cube, 3, false));
        assert_eq!(image_target(GL_PROXY_TEXTURE_3D, 3, false), Err(GlError::InvalidEnum));
        assert!(image_target(GL_PROXY_TEXTURE_3D, 3, true).unwrap().proxy);
    }
}
