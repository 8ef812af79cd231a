//! Counting the rays a render traces: geometry that counts its queries.

use std::sync::atomic::{AtomicU64, Ordering};

use drt_common::accel::RayQueries;
use drt_common::geometry::{Hit, Ray};

/// `geometry` with every closest-hit and occlusion query counted in `rays`.
#[derive(Debug)]
pub struct CountingGeometry<'a, G> {
    /// The geometry queried.
    pub geometry: &'a G,
    /// The queries so far.
    pub rays: &'a AtomicU64,
}

impl<G: RayQueries> RayQueries for CountingGeometry<'_, G> {
    fn intersect(&self, ray: &Ray) -> Option<Hit> {
        self.rays.fetch_add(1, Ordering::Relaxed);
        self.geometry.intersect(ray)
    }

    fn occluded(&self, ray: &Ray) -> bool {
        self.rays.fetch_add(1, Ordering::Relaxed);
        self.geometry.occluded(ray)
    }

    fn material_bound(&self) -> u32 {
        self.geometry.material_bound()
    }
}
