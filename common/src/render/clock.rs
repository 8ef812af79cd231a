//! The render's wall clock.
//!
//! WebAssembly in a web page (`wasm32-unknown-unknown`, where the book's interactive figures
//! run) has no clock that std can read: `Instant::now` panics there. A render on that target
//! reports 0 seconds, and the page times it with its own clock.

/// Measures the seconds since it was started.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Stopwatch {
    #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
    start: std::time::Instant,
}

impl Stopwatch {
    /// A stopwatch started now.
    pub(crate) fn start() -> Self {
        Self {
            #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
            start: std::time::Instant::now(),
        }
    }

    /// The seconds since [`Self::start`]; 0 where there is no clock.
    pub(crate) fn seconds(self) -> f64 {
        #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
        return self.start.elapsed().as_secs_f64();
        #[cfg(all(target_family = "wasm", target_os = "unknown"))]
        return 0.0;
    }
}
