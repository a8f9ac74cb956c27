//! Rendering options beyond fixed-function GL: the quality mode and the
//! lecture's alternatives to OpenGL's shading. They are chosen per run from
//! the environment (so an unchanged program can be switched), read once when
//! a context is created; the defaults are OpenGL's behaviour as Mesa
//! renders it.
//!
//! | variable           | values                                   | default      |
//! |--------------------|------------------------------------------|--------------|
//! | `SOFTGL_QUALITY`   | `fast`, `conformant`, `exact`            | `conformant` |
//! | `SOFTGL_SHADING`   | `gouraud` (per vertex), `phong` (per pixel) | `gouraud` |
//! | `SOFTGL_SPECULAR`  | `blinn` ((n·h)^s), `phong` ((v·r)^s)     | `blinn`      |

/// Speed against accuracy.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Quality {
    /// Single precision and the cheapest watertight rasterization: colours
    /// interpolated without perspective correction, no quad batching.
    Fast,
    /// Matches Mesa within the recorded tolerances.
    #[default]
    Conformant,
    /// Double-precision transform, lighting and interpolation, edge
    /// functions on a 2^-32-pixel grid (no visible snapping), colours
    /// converted from doubles.
    Exact,
}

/// Where the lighting equation is evaluated for smooth-shaded polygons.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LightingMode {
    /// Per vertex, colours interpolated (OpenGL's smooth shading).
    #[default]
    Gouraud,
    /// Per fragment, from interpolated eye-space positions and normals.
    Phong,
}

/// The specular term of the lighting equation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Specular {
    /// OpenGL's modified Phong (Blinn) term, (n·h)^s.
    #[default]
    Blinn,
    /// Phong's original term, (v·r)^s with r = 2(n·l)n − l.
    Phong,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RenderOptions {
    pub quality: Quality,
    pub shading: LightingMode,
    pub specular: Specular,
}

impl RenderOptions {
    /// The options the environment asks for; an unknown value is reported
    /// on stderr and the default kept.
    pub fn from_env() -> RenderOptions {
        let read = |name: &str, values: &[&str]| -> usize {
            match std::env::var(name) {
                Ok(v) if !v.is_empty() => values
                    .iter()
                    .position(|x| x.eq_ignore_ascii_case(&v))
                    .unwrap_or_else(|| {
                        eprintln!(
                            "softgl: {name}={v} is not one of {}; using {}",
                            values.join(", "),
                            values[0]
                        );
                        0
                    }),
                _ => 0,
            }
        };
        RenderOptions {
            quality: [Quality::Conformant, Quality::Fast, Quality::Exact]
                [read("SOFTGL_QUALITY", &["conformant", "fast", "exact"])],
            shading: [LightingMode::Gouraud, LightingMode::Phong][read("SOFTGL_SHADING", &["gouraud", "phong"])],
            specular: [Specular::Blinn, Specular::Phong][read("SOFTGL_SPECULAR", &["blinn", "phong"])],
        }
    }

    /// The options that differ from the default, for `GL_RENDERER`
    /// (empty for the default).
    pub fn describe(&self) -> String {
        let mut parts = Vec::new();
        match self.quality {
            Quality::Fast => parts.push("fast"),
            Quality::Exact => parts.push("exact"),
            Quality::Conformant => {}
        }
        if self.shading == LightingMode::Phong {
            parts.push("per-pixel shading");
        }
        if self.specular == Specular::Phong {
            parts.push("Phong specular");
        }
        parts.join(", ")
    }
}
