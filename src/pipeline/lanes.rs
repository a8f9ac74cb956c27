//! Eight `f32` lanes as the batch's lane code ([`super::vertex_batch`])
//! uses them, in two builds of the same operations: `wide`'s [`f32x8`]
//! (two SSE2 registers on the baseline x86-64 target, `wide` choosing its
//! implementation when it is compiled) and [`Array8`], plain per-lane
//! arithmetic on eight floats that the compiler turns into whatever the
//! function it is inlined into may use: one AVX register per operation
//! inside a `#[target_feature(enable = "avx2")]` function.
//!
//! Both give the same bits for every input (which NaN comes out of an
//! operation on two aside: the compiler may swap a sum's or a product's
//! operands in either build): each operation is one IEEE operation per lane (no fused multiply-add, no reciprocal estimate),
//! masks are all ones or all zeros per lane, and the comparisons, the
//! select, the sign flip and the rounding to integers are the ones `wide`
//! makes (`ffi::cpu`'s tests run random batches through both).

use std::ops::{Add, BitAnd, Div, Mul, MulAssign, Neg, Sub};

use wide::f32x8;

/// What the lane code needs of eight lanes. A mask is a lane value whose
/// lanes are all ones (true) or all zeros (false).
pub trait Lane:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + BitAnd<Output = Self>
    + MulAssign
{
    const ZERO: Self;
    const ONE: Self;
    fn splat(v: f32) -> Self;
    fn new(v: [f32; 8]) -> Self;
    fn to_array(self) -> [f32; 8];
    /// Ordered comparisons (false where either lane is NaN) …
    fn simd_lt(self, o: Self) -> Self;
    fn simd_gt(self, o: Self) -> Self;
    fn simd_le(self, o: Self) -> Self;
    /// … and the unordered `!=` (true where either is NaN).
    fn simd_ne(self, o: Self) -> Self;
    fn is_nan(self) -> Self;
    /// `if_one`'s bits where the mask's are ones, `if_zero`'s elsewhere.
    fn bitselect(self, if_one: Self, if_zero: Self) -> Self;
    /// Bit k: lane k's sign bit.
    fn to_bitmask(self) -> u32;
    /// The sign bit cleared.
    fn abs(self) -> Self;
    fn sqrt(self) -> Self;
    /// To the nearest integer, ties to even; NaN to 0, beyond the range
    /// of `i32` to its end (`cvtps2dq` with `wide`'s fix-ups).
    fn round_int(self) -> [i32; 8];
    /// [`Self::round_int`] of lanes known to be NaN or within ±2^30 (the
    /// window snaps, clamped): the same integers, where a build can get them
    /// more cheaply than with the saturating conversion.
    fn round_int_within(self) -> [i32; 8];
}

impl Lane for f32x8 {
    const ZERO: Self = f32x8::ZERO;
    const ONE: Self = f32x8::ONE;
    #[inline(always)]
    fn splat(v: f32) -> Self {
        f32x8::splat(v)
    }
    #[inline(always)]
    fn new(v: [f32; 8]) -> Self {
        f32x8::new(v)
    }
    #[inline(always)]
    fn to_array(self) -> [f32; 8] {
        f32x8::to_array(self)
    }
    #[inline(always)]
    fn simd_lt(self, o: Self) -> Self {
        f32x8::simd_lt(self, o)
    }
    #[inline(always)]
    fn simd_gt(self, o: Self) -> Self {
        f32x8::simd_gt(self, o)
    }
    #[inline(always)]
    fn simd_le(self, o: Self) -> Self {
        f32x8::simd_le(self, o)
    }
    #[inline(always)]
    fn simd_ne(self, o: Self) -> Self {
        f32x8::simd_ne(self, o)
    }
    #[inline(always)]
    fn is_nan(self) -> Self {
        f32x8::is_nan(self)
    }
    #[inline(always)]
    fn bitselect(self, if_one: Self, if_zero: Self) -> Self {
        f32x8::bitselect(self, if_one, if_zero)
    }
    #[inline(always)]
    fn to_bitmask(self) -> u32 {
        f32x8::to_bitmask(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f32x8::abs(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f32x8::sqrt(self)
    }
    #[inline(always)]
    fn round_int(self) -> [i32; 8] {
        f32x8::round_int(self).to_array()
    }
    #[inline(always)]
    fn round_int_within(self) -> [i32; 8] {
        Lane::round_int(self)
    }
}

/// Eight lanes as plain floats, computed lane by lane (see the module's
/// comment: built for AVX2, each operation is one instruction).
#[derive(Clone, Copy, Debug)]
#[repr(C, align(32))]
pub struct Array8(pub [f32; 8]);

impl Array8 {
    #[inline(always)]
    fn map(self, f: impl Fn(f32) -> f32) -> Array8 {
        let mut out = [0.0; 8];
        for (o, a) in out.iter_mut().zip(self.0) {
            *o = f(a);
        }
        Array8(out)
    }

    #[inline(always)]
    fn zip(self, b: Array8, f: impl Fn(f32, f32) -> f32) -> Array8 {
        let mut out = [0.0; 8];
        for ((o, a), b) in out.iter_mut().zip(self.0).zip(b.0) {
            *o = f(a, b);
        }
        Array8(out)
    }

    #[inline(always)]
    fn bits(self, b: Array8, f: impl Fn(u32, u32) -> u32) -> Array8 {
        self.zip(b, |a, b| f32::from_bits(f(a.to_bits(), b.to_bits())))
    }

    #[inline(always)]
    fn compare(self, b: Array8, f: impl Fn(f32, f32) -> bool) -> Array8 {
        self.zip(b, |a, b| mask(f(a, b)))
    }
}

/// A mask lane.
#[inline(always)]
fn mask(b: bool) -> f32 {
    f32::from_bits(if b { u32::MAX } else { 0 })
}

impl Add for Array8 {
    type Output = Array8;
    #[inline(always)]
    fn add(self, o: Array8) -> Array8 {
        self.zip(o, |a, b| a + b)
    }
}

impl Sub for Array8 {
    type Output = Array8;
    #[inline(always)]
    fn sub(self, o: Array8) -> Array8 {
        self.zip(o, |a, b| a - b)
    }
}

impl Mul for Array8 {
    type Output = Array8;
    #[inline(always)]
    fn mul(self, o: Array8) -> Array8 {
        self.zip(o, |a, b| a * b)
    }
}

impl MulAssign for Array8 {
    #[inline(always)]
    fn mul_assign(&mut self, o: Array8) {
        *self = *self * o;
    }
}

impl Div for Array8 {
    type Output = Array8;
    #[inline(always)]
    fn div(self, o: Array8) -> Array8 {
        self.zip(o, |a, b| a / b)
    }
}

impl Neg for Array8 {
    type Output = Array8;
    /// The sign bit flipped, as `wide` does it.
    #[inline(always)]
    fn neg(self) -> Array8 {
        self.map(|a| f32::from_bits(a.to_bits() ^ 0x8000_0000))
    }
}

impl BitAnd for Array8 {
    type Output = Array8;
    #[inline(always)]
    fn bitand(self, o: Array8) -> Array8 {
        self.bits(o, |a, b| a & b)
    }
}

impl Lane for Array8 {
    const ZERO: Self = Array8([0.0; 8]);
    const ONE: Self = Array8([1.0; 8]);
    #[inline(always)]
    fn splat(v: f32) -> Self {
        Array8([v; 8])
    }
    #[inline(always)]
    fn new(v: [f32; 8]) -> Self {
        Array8(v)
    }
    #[inline(always)]
    fn to_array(self) -> [f32; 8] {
        self.0
    }
    #[inline(always)]
    fn simd_lt(self, o: Self) -> Self {
        self.compare(o, |a, b| a < b)
    }
    #[inline(always)]
    fn simd_gt(self, o: Self) -> Self {
        self.compare(o, |a, b| a > b)
    }
    #[inline(always)]
    fn simd_le(self, o: Self) -> Self {
        self.compare(o, |a, b| a <= b)
    }
    #[inline(always)]
    fn simd_ne(self, o: Self) -> Self {
        self.compare(o, |a, b| a != b)
    }
    #[inline(always)]
    fn is_nan(self) -> Self {
        self.compare(self, |a, b| a != b)
    }
    #[inline(always)]
    fn bitselect(self, if_one: Self, if_zero: Self) -> Self {
        let mut out = [0.0; 8];
        for (k, o) in out.iter_mut().enumerate() {
            let (m, a, b) = (self.0[k].to_bits(), if_one.0[k].to_bits(), if_zero.0[k].to_bits());
            *o = f32::from_bits((a & m) | (b & !m));
        }
        Array8(out)
    }
    /// By `wide`'s sign-bit moves: written as shifts of the lanes' bits,
    /// the compiler took a mask made of compares and ands apart into scalar
    /// tests, lane by lane (a hundred instructions for eight lanes).
    #[inline(always)]
    fn to_bitmask(self) -> u32 {
        f32x8::new(self.0).to_bitmask()
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(|a| f32::from_bits(a.to_bits() & 0x7fff_ffff))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f32::sqrt)
    }
    #[inline(always)]
    fn round_int(self) -> [i32; 8] {
        // `as` saturates and takes NaN to 0, as `wide`'s fix-ups do.
        self.0.map(|a| a.round_ties_even() as i32)
    }
    /// In double precision: a lane within ±2^30 plus 1.5·2^52 rounds to
    /// the integer nearest it, ties to even (the one rounding of the sum,
    /// whose unit in the last place is 1), and that integer is the low 32
    /// bits of the sum's bits, in two's complement. NaN is taken to 0 first.
    /// Eight lanes compile to two conversions, two sums and a shuffle (the
    /// saturating `as i32` was a scalar conversion and its fix-ups per lane).
    #[inline(always)]
    fn round_int_within(self) -> [i32; 8] {
        const MAGIC: f64 = 6_755_399_441_055_744.0; // 1.5 · 2^52
        let mut out = [0; 8];
        for (o, a) in out.iter_mut().zip(self.0) {
            let a = if a.is_nan() { 0.0 } else { a };
            *o = (f64::from(a) + MAGIC).to_bits() as u32 as i32;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every operation of the two builds on the same lanes gives the same
    /// bits, for ordinary values, zeros of both signs, infinities, NaN and
    /// values beyond the range of `i32`.
    #[test]
    fn both_builds_give_the_same_bits() {
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1.5,
            2.5,
            -2.5,
            f32::MIN_POSITIVE,
            f32::MAX,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
            3e9,
            -3e9,
            2147483648.0,
            -2147483648.0,
            2147483520.0,
            -2147483520.0,
            1073741824.0,
            -1073741824.0,
            8388609.0,
            4194304.5,
            -4194303.5,
            0.499_999_97,
            -0.5,
            1e-40,
        ];
        let mut seed = 0x1234_5678_u32;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed
        };
        // Any NaN counts as one: LLVM may swap the operands of a sum or a
        // product, so neither build fixes which NaN of two comes out.
        let bits = |v: [f32; 8]| v.map(|v| if v.is_nan() { u32::MAX } else { v.to_bits() });
        for _ in 0..20_000 {
            let mut pick = || -> [f32; 8] {
                std::array::from_fn(|_| match next() % 5 {
                    0 => specials[next() as usize % specials.len()],
                    1 => f32::from_bits(next()),
                    2 => (next() as i32) as f32 / (1 << (next() % 24)) as f32,
                    _ => (next() as i32) as f32 / 65536.0,
                })
            };
            let (a, b, c) = (pick(), pick(), pick());
            let (wa, wb, wc) = (f32x8::new(a), f32x8::new(b), f32x8::new(c));
            let (pa, pb, pc) = (Array8(a), Array8(b), Array8(c));
            let m = Lane::simd_lt(wa, wb);
            let pm = Lane::simd_lt(pa, pb);
            let pairs: [([f32; 8], [f32; 8]); 16] = [
                ((wa + wb).to_array(), (pa + pb).0),
                ((wa - wb).to_array(), (pa - pb).0),
                ((wa * wb).to_array(), (pa * pb).0),
                ((wa / wb).to_array(), (pa / pb).0),
                ((-wa).to_array(), (-pa).0),
                ((wa & wb).to_array(), (pa & pb).0),
                (Lane::simd_lt(wa, wb).to_array(), pm.0),
                (Lane::simd_gt(wa, wb).to_array(), Lane::simd_gt(pa, pb).0),
                (Lane::simd_le(wa, wb).to_array(), Lane::simd_le(pa, pb).0),
                (Lane::simd_ne(wa, wb).to_array(), Lane::simd_ne(pa, pb).0),
                (Lane::is_nan(wa).to_array(), Lane::is_nan(pa).0),
                (Lane::bitselect(m, wc, wa).to_array(), pm.bitselect(pc, pa).0),
                (Lane::bitselect(wb, wc, wa).to_array(), pb.bitselect(pc, pa).0),
                (Lane::abs(wa).to_array(), Lane::abs(pa).0),
                (Lane::sqrt(wa).to_array(), Lane::sqrt(pa).0),
                (
                    {
                        let mut x = wa;
                        x *= wc;
                        x.to_array()
                    },
                    {
                        let mut x = pa;
                        x *= pc;
                        x.0
                    },
                ),
            ];
            for (i, (w, p)) in pairs.into_iter().enumerate() {
                assert_eq!(bits(w), bits(p), "operation {i} of {a:?} {b:?} {c:?}");
            }
            assert_eq!(Lane::to_bitmask(wa), Lane::to_bitmask(pa), "{a:?}");
            assert_eq!(Lane::round_int(wa), Lane::round_int(pa), "{a:?}");
            // Within ±2^30 (as the snaps are clamped), NaN kept.
            let limit = (1u32 << 30) as f32;
            let within = a.map(|v| if v.is_nan() { v } else { v.clamp(-limit, limit) });
            assert_eq!(
                Lane::round_int_within(Array8(within)),
                Lane::round_int(f32x8::new(within)),
                "{within:?}"
            );
            assert_eq!(
                Lane::round_int_within(f32x8::new(within)),
                Lane::round_int(f32x8::new(within))
            );
        }
    }
}
