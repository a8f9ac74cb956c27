//! Image comparison: per-pixel metrics between two renderings.
