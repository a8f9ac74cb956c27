//! Snapping window coordinates to the sub-pixel grid. Transform snaps each
//! vertex once (a vertex is shared by the triangles of a strip or fan) and
//! the rasterizers work on the snapped positions, so both use this.

/// Sub-pixel precision: 8 bits, as llvmpipe.
pub const SUBPIXEL_BITS: u32 = 8;

/// A window coordinate in 1/256 pixels, rounded to nearest with ties to
/// even as llvmpipe's snapping does (adding 1.5·2^52 rounds an f64 to an
/// integer in one instruction; window coordinates are far below 2^51).
#[inline]
pub fn snap_coordinate(v: f32) -> i64 {
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    // Clipping keeps positions within about 2^20 pixels of the window; the
    // clamp (2^22 pixels) never moves a vertex that got there, and keeps
    // the edge arithmetic of anything that did not (∞, a clipping bug) from
    // overflowing. NaN becomes 0.
    const LIMIT: f64 = (1u64 << 30) as f64;
    let x = (f64::from(v) * f64::from(1u32 << SUBPIXEL_BITS)).clamp(-LIMIT, LIMIT);
    ((x + MAGIC) - MAGIC) as i64
}
