//! The per-unit texture coordinates a vertex carries to its fragments (the
//! first slots of the "varyings" of ARCHITECTURE.md): a fixed-capacity array
//! with one slot per texture unit and a mask of the live slots. Only live
//! slots are computed, interpolated by clipping and set up as planes, so
//! with one unit textured the cost is one unit's.

use glam::Vec4;

pub use crate::gl::texture::MAX_UNITS;

/// Texture coordinates (s, t, r, q) per unit; the slots outside `mask`
/// are not meaningful.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TexCoords {
    pub units: [Vec4; MAX_UNITS],
    /// Bit `u`: unit `u`'s coordinates are live.
    pub mask: u8,
}

impl TexCoords {
    /// The coordinates at `t` along the way to `o` (the live units of `self`).
    #[inline]
    pub fn lerp(&self, o: &TexCoords, t: f32) -> TexCoords {
        let mut out = *self;
        for u in live_units(self.mask) {
            out.units[u] = self.units[u].lerp(o.units[u], t);
        }
        out
    }
}

/// The units whose bit is set in `mask`, in order (one step per set bit).
#[inline]
pub fn live_units(mask: u8) -> impl Iterator<Item = usize> {
    let mut rest = mask;
    std::iter::from_fn(move || {
        (rest != 0).then(|| {
            let u = rest.trailing_zeros() as usize;
            rest &= rest - 1;
            u
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_live_units_are_interpolated() {
        let mut a = TexCoords {
            mask: 0b101,
            ..TexCoords::default()
        };
        let mut b = a;
        for u in 0..MAX_UNITS {
            a.units[u] = Vec4::splat(u as f32);
            b.units[u] = Vec4::splat(10.0 + u as f32);
        }
        let m = a.lerp(&b, 0.5);
        assert_eq!(m.units[0], Vec4::splat(5.0));
        assert_eq!(m.units[2], Vec4::splat(7.0));
        // A dead slot keeps the first vertex's (unread) value.
        assert_eq!(m.units[1], Vec4::splat(1.0));
        assert_eq!(live_units(0b1001_0010).collect::<Vec<_>>(), vec![1, 4, 7]);
    }
}
