//! What `glGetString(GL_VERSION)` and `GL_EXTENSIONS` say. The version is
//! computed, not written down: the highest OpenGL version every function of
//! which (and of every version before it) softgl implements. The extensions
//! are the list below: add a name when softgl implements the extension
//! whole (its functions and its state); `tests/gl_api.rs` checks that each
//! listed extension's functions are implemented.

/// The extensions softgl implements completely, as `GL_EXTENSIONS` lists them.
pub const EXTENSIONS: &[&str] = &[
    "GL_ARB_multitexture",
    "GL_ARB_point_parameters",
    "GL_ARB_occlusion_query",
    "GL_ARB_texture_env_add",
    "GL_ARB_texture_env_combine",
    "GL_ARB_texture_cube_map",
    "GL_ARB_texture_env_crossbar",
    "GL_ARB_texture_env_dot3",
    "GL_ARB_transpose_matrix",
    "GL_ARB_window_pos",
    "GL_ARB_vertex_buffer_object",
    "GL_EXT_blend_color",
    "GL_EXT_blend_func_separate",
    "GL_EXT_blend_minmax",
    "GL_EXT_blend_subtract",
    "GL_EXT_fog_coord",
    "GL_EXT_multi_draw_arrays",
    "GL_EXT_point_parameters",
    "GL_EXT_provoking_vertex",
    "GL_EXT_rescale_normal",
    "GL_EXT_secondary_color",
    "GL_EXT_separate_specular_color",
    "GL_MESA_window_pos",
    "GL_EXT_stencil_wrap",
    "GL_ATI_separate_stencil",
    "GL_EXT_stencil_two_side",
    "GL_EXT_texture_env_add",
    // GL 1.x-era extensions Mesa lists too, each whole in softgl: depth
    // textures and their comparison (every function), wrap modes, square
    // blend factors, BGRA and packed pixel types, mipmap generation, LOD
    // clamps and bias, 3D textures, the EXT vertex-array entry points and
    // BGRA colour arrays, the implementation's read format.
    "GL_ARB_depth_texture",
    "GL_ARB_shadow",
    "GL_EXT_shadow_funcs",
    "GL_ARB_texture_border_clamp",
    "GL_SGIS_texture_border_clamp",
    "GL_SGIS_texture_edge_clamp",
    "GL_EXT_texture_edge_clamp",
    "GL_ARB_texture_mirrored_repeat",
    "GL_IBM_texture_mirrored_repeat",
    "GL_NV_blend_square",
    "GL_EXT_bgra",
    "GL_EXT_packed_pixels",
    "GL_SGIS_generate_mipmap",
    "GL_SGIS_texture_lod",
    "GL_EXT_texture_lod_bias",
    "GL_EXT_texture3D",
    "GL_EXT_vertex_array",
    "GL_EXT_vertex_array_bgra",
    "GL_OES_read_format",
    "GL_ARB_map_buffer_range",
    // Depth clamping (near and far planes off, depths clamped to the
    // range), both names llvmpipe lists.
    "GL_ARB_depth_clamp",
    "GL_NV_depth_clamp",
    // GL_DEPTH_STENCIL with GL_UNSIGNED_INT_24_8 in every pixel command
    // and as a texture format (the NV name is the same tokens).
    "GL_EXT_packed_depth_stencil",
    "GL_NV_packed_depth_stencil",
];

/// The lowest version softgl reports even where its API is not complete:
/// every libGL on Linux exports the whole GL 1.1 API (so does softgl, parts
/// of it as functions that report they are not implemented yet), and loaders
/// refuse a context that says 1.0 (GLEW's glewInit fails on it).
const LOWEST: &str = "1.1";

/// The OpenGL versions softgl knows the functions of, oldest first.
const VERSIONS: &[&str] = &["1.0", "1.1", "1.2", "1.3", "1.4", "1.5", "2.0", "2.1"];

/// Every GL 1.0-2.1 function, and the other names of the GL 1.x ones, by
/// version and extension (written by `api/generate.py`).
const FUNCTIONS: &str = include_str!("api/functions.txt");

/// The functions of the other extensions listed (by hand).
const EXTENSION_FUNCTIONS: &str = include_str!("api/extension_functions.txt");

/// The functions of the version (`"1.4"`) or extension
/// (`"GL_EXT_blend_minmax"`) `group`; empty for one with none.
pub fn functions(group: &str) -> Vec<&'static str> {
    let mut in_group = false;
    let mut out = Vec::new();
    let lines = FUNCTIONS.lines().chain(EXTENSION_FUNCTIONS.lines());
    for line in lines.filter(|l| !l.starts_with('#')) {
        if let Some(g) = line
            .strip_prefix("version ")
            .or_else(|| line.strip_prefix("extension "))
        {
            in_group = g == group;
        } else if in_group {
            out.push(line);
        }
    }
    out
}

/// Every name in the list (versions and extensions), each once.
pub fn all_functions() -> Vec<&'static str> {
    let mut all: Vec<&str> = FUNCTIONS.lines().filter(|l| l.starts_with("gl")).collect();
    all.sort_unstable();
    all.dedup();
    all
}

/// The versions up to and including `version`.
pub fn versions_up_to(version: &str) -> impl Iterator<Item = &'static str> + '_ {
    VERSIONS.iter().copied().take_while(move |v| *v <= version)
}

/// The highest version all of whose functions, and those of the versions
/// before it, satisfy `implemented` (never below [`LOWEST`]).
pub fn version(implemented: impl Fn(&str) -> bool) -> &'static str {
    let mut reached = LOWEST;
    for v in VERSIONS {
        if !functions(v).iter().all(|f| implemented(f)) {
            break;
        }
        reached = reached.max(v);
    }
    reached
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_have_their_functions() {
        assert!(functions("1.0").contains(&"glBegin"));
        assert!(functions("1.1").contains(&"glDrawArrays"));
        assert!(!functions("1.1").contains(&"glBegin"));
        assert_eq!(functions("GL_EXT_blend_minmax"), ["glBlendEquationEXT"]);
        assert!(functions("GL_EXT_blend_subtract").is_empty());
        assert_eq!(
            functions("GL_ARB_map_buffer_range"),
            ["glFlushMappedBufferRange", "glMapBufferRange"]
        );
        assert!(all_functions().len() > 700);
    }

    #[test]
    fn version_is_the_last_complete_one() {
        assert_eq!(version(|_| true), "2.1");
        assert_eq!(version(|f| f != "glBlendFuncSeparate"), "1.3");
        assert_eq!(version(|f| f != "glBegin"), LOWEST);
        assert_eq!(versions_up_to("1.2").collect::<Vec<_>>(), ["1.0", "1.1", "1.2"]);
    }
}
