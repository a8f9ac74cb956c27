//! Multisample state (OpenGL 1.5 §3.2.1, §4.1.3): `glSampleCoverage`. softgl's
//! drawables have no sample buffers (`GL_SAMPLE_BUFFERS` is 0), so the
//! coverage value changes no fragment; it is kept for queries and for
//! `GL_MULTISAMPLE_BIT`.

/// `GL_SAMPLE_COVERAGE_VALUE` and `GL_SAMPLE_COVERAGE_INVERT`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleCoverage {
    pub value: f32,
    pub invert: bool,
}

impl Default for SampleCoverage {
    fn default() -> Self {
        SampleCoverage {
            value: 1.0,
            invert: false,
        }
    }
}

impl SampleCoverage {
    /// `glSampleCoverage`: the value clamped to [0, 1].
    pub fn set(&mut self, value: f32, invert: bool) {
        self.value = if value.is_nan() { 0.0 } else { value.clamp(0.0, 1.0) };
        self.invert = invert;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_value_is_clamped() {
        let mut s = SampleCoverage::default();
        s.set(2.0, true);
        assert_eq!(
            s,
            SampleCoverage {
                value: 1.0,
                invert: true
            }
        );
        s.set(-2.0, false);
        assert_eq!(s.value, 0.0);
    }
}
