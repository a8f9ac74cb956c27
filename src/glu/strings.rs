//! `gluErrorString` and `gluGetString`: the strings SGI GLU returns.

use std::ffi::CStr;

/// The message for a GL or GLU error code, as SGI GLU words it.
pub fn error_string(code: u32) -> Option<&'static CStr> {
    Some(match code {
        0 => c"no error",
        1280 => c"invalid enumerant",
        1281 => c"invalid value",
        1282 => c"invalid operation",
        1283 => c"stack overflow",
        1284 => c"stack underflow",
        1285 => c"out of memory",
        32817 => c"table too large",
        1286 => c"invalid framebuffer operation",
        100900 => c"invalid enumerant",
        100901 => c"invalid value",
        100902 => c"out of memory",
        100903 => c"incompatible gl version",
        100904 => c"invalid operation",
        100251 => c"spline order un-supported",
        100252 => c"too few knots",
        100253 => c"valid knot range is empty",
        100254 => c"decreasing knot sequence knot",
        100255 => c"knot multiplicity greater than order of spline",
        100256 => c"gluEndCurve() must follow gluBeginCurve()",
        100257 => c"gluBeginCurve() must precede gluEndCurve()",
        100258 => c"missing or extra geometric data",
        100259 => c"can't draw piecewise linear trimming curves",
        100260 => c"missing or extra domain data",
        100261 => c"missing or extra domain data",
        100262 => c"gluEndTrim() must precede gluEndSurface()",
        100263 => c"gluBeginSurface() must precede gluEndSurface()",
        100264 => c"curve of improper type passed as trim curve",
        100265 => c"gluBeginSurface() must precede gluBeginTrim()",
        100266 => c"gluEndTrim() must follow gluBeginTrim()",
        100267 => c"gluBeginTrim() must precede gluEndTrim()",
        100268 => c"invalid or missing trim curve",
        100269 => c"gluBeginTrim() must precede gluPwlCurve()",
        100270 => c"piecewise linear trimming curve referenced twice",
        100271 => c"piecewise linear trimming curve and nurbs curve mixed",
        100272 => c"improper usage of trim data type",
        100273 => c"nurbs curve referenced twice",
        100274 => c"nurbs curve and piecewise linear trimming curve mixed",
        100275 => c"nurbs surface referenced twice",
        100276 => c"invalid property",
        100277 => c"gluEndSurface() must follow gluBeginSurface()",
        100278 => c"intersecting or misoriented trim curves",
        100279 => c"intersecting trim curves",
        100280 => c"UNUSED",
        100281 => c"unconnected trim curves",
        100282 => c"unknown knot error",
        100283 => c"negative vertex count encountered",
        100284 => c"negative byte-stride encounteed",
        100285 => c"unknown type descriptor",
        100286 => c"null control point reference",
        100287 => c"duplicate point on piecewise linear trimming curve",
        100151 => c"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
        100152 => c"gluTessBeginContour() must precede a gluTessEndContour()",
        100153 => c"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
        100154 => c"gluTessEndContour() must follow a gluTessBeginContour()",
        100155 => c"a coordinate is too large",
        100156 => c"need combine callback",
        _ => return None,
    })
}

pub const VERSION: &CStr = c"1.3";
pub const EXTENSIONS: &CStr = c"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess ";

#[cfg(test)]
mod tests {
    #[test]
    fn known_and_unknown_codes() {
        assert_eq!(
            super::error_string(0x0502).unwrap().to_str().unwrap(),
            "invalid operation"
        );
        assert_eq!(super::error_string(100902).unwrap().to_str().unwrap(), "out of memory");
        assert!(super::error_string(0x1234).is_none());
    }
}
