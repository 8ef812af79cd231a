//! Counting the rays a render traces: geometry that counts its queries, closest hits and
//! occlusion tests apart.

use std::sync::atomic::{AtomicU64, Ordering};

use drt_common::accel::RayQueries;
use drt_common::geometry::{Hit, Ray};

/// How many queries of each kind a render made.
#[derive(Debug, Default)]
pub struct RayCount {
    /// Closest-hit queries: camera rays and the rays a path goes on along.
    pub closest: AtomicU64,
    /// Occlusion queries: shadow rays.
    pub shadow: AtomicU64,
}

impl RayCount {
    /// Both kinds together.
    #[must_use]
    pub fn total(&self) -> u64 {
        self.closest.load(Ordering::Relaxed) + self.shadow.load(Ordering::Relaxed)
    }
}

/// `geometry` with every closest-hit and occlusion query counted in `count`.
#[derive(Debug)]
pub struct CountingGeometry<'a, G> {
    /// The geometry queried.
    pub geometry: &'a G,
    /// The queries so far.
    pub count: &'a RayCount,
}

impl<G: RayQueries> RayQueries for CountingGeometry<'_, G> {
    fn intersect(&self, ray: &Ray) -> Option<Hit> {
        self.count.closest.fetch_add(1, Ordering::Relaxed);
        self.geometry.intersect(ray)
    }

    fn occluded(&self, ray: &Ray) -> bool {
        self.count.shadow.fetch_add(1, Ordering::Relaxed);
        self.geometry.occluded(ray)
    }

    fn material_bound(&self) -> u32 {
        self.geometry.material_bound()
    }
}
