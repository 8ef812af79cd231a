//! The shutter interval `[t0, t1]` and the lecture's time of a ray, `t = t0 + (t1 − t0)·ξ`.

use drt_common::limits::{LimitError, check_time};

/// Why a shutter cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ShutterError {
    /// A time is not finite or too large.
    #[error(transparent)]
    Time(#[from] LimitError),
    /// The shutter closes before it opens.
    #[error("the shutter closes at {close} before it opens at {open}: close must be at least open")]
    Reversed {
        /// The opening time.
        open: f32,
        /// The closing time.
        close: f32,
    },
}

/// The interval `[open, close]` during which the film is exposed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shutter {
    open: f32,
    close: f32,
}

impl Shutter {
    /// The shutter open from `open` to `close`; `open = close` is an instant (no motion blur).
    ///
    /// # Errors
    /// [`ShutterError`] for a time that is not finite or beyond `MAX_TIME`, or `close < open`.
    pub fn new(open: f32, close: f32) -> Result<Self, ShutterError> {
        check_time("the shutter's opening time", open)?;
        check_time("the shutter's closing time", close)?;
        if close < open {
            return Err(ShutterError::Reversed { open, close });
        }
        Ok(Self { open, close })
    }

    /// The shutter that opens and closes at `time`: one instant.
    ///
    /// # Errors
    /// As [`Shutter::new`].
    pub fn instant(time: f32) -> Result<Self, ShutterError> {
        Self::new(time, time)
    }

    /// When it opens, `t0`.
    #[must_use]
    pub fn open(&self) -> f32 {
        self.open
    }

    /// When it closes, `t1`.
    #[must_use]
    pub fn close(&self) -> f32 {
        self.close
    }

    /// Whether it stays open for a while (`t0 < t1`): only then has a ray's time a dimension.
    #[must_use]
    pub fn is_open(&self) -> bool {
        self.close > self.open
    }

    // ANCHOR: ray_time
    /// The time of a ray for the canonical uniform `xi ∈ [0, 1)`: in `[t0, t1]` (rounding may
    /// reach `t1` itself).
    #[must_use]
    pub fn time(&self, xi: f32) -> f32 {
        // SOLUTION: a ray's time: the uniform ξ spread linearly over the shutter interval
        // The lecture's t = t0 + (t1 − t0)·ξ; a shutter with t0 = t1 is an instant, t0 for every ξ.
        // The tests check t0 exactly at ξ = 0, linear steps, and that ξ next to 1 stays within t1.
        // DETAIL: the lecture's t = t0 + (t1 − t0)·ξ.
        self.open + (self.close - self.open) * xi
        // END SOLUTION
    }
    // ANCHOR_END: ray_time

    /// How far through the shutter `time` lies: 0 at `t0`, 1 at `t1`, linear between. A time
    /// before the shutter opens counts as `t0` and one after it closes as `t1` (a shape stays at
    /// its keyframe), and an instant's shutter is always at 0.
    #[must_use]
    pub fn fraction(&self, time: f32) -> f32 {
        if !self.is_open() {
            return 0.0;
        }
        let fraction = (time - self.open) / (self.close - self.open);
        fraction.clamp(0.0, 1.0)
    }
}
