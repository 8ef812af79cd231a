//! Evenness: how well a generator's numbers, and tuples of consecutive numbers, fill the unit
//! interval, square and cube. One file per test:
//!
//! - [`uniformity`]: 1-D χ² on equal bins;
//! - [`serial_pairs`]: 2-D χ² of non-overlapping consecutive pairs on a k × k grid;
//! - [`cube`]: 3-D χ² of non-overlapping consecutive triples on a k × k × k grid;
//! - [`lattice`]: RANDU's 15 planes, found exactly;
//! - [`discrepancy`]: the L2-star discrepancy of a 2-D point set by Warnock's formula;
//! - [`battery`]: all of the χ² tests and the planes for one generator, as the CLI prints them.
//!
//! The χ² tests follow Knuth (TAOCP vol. 2, 3.3.2: the equidistribution and serial tests) and
//! return [`drt_common::stats::ChiSquare`], whose p-value a test compares with its α.

pub mod battery;
pub mod cube;
pub mod discrepancy;
pub mod lattice;
pub mod serial_pairs;
pub mod uniformity;

pub use battery::{Battery, BatteryError, run_battery};
pub use cube::cube_test;
pub use discrepancy::{l2_star_discrepancy, random_l2_star_discrepancy};
pub use lattice::{PLANE_NORMAL, distinct_planes, edge_on_view, randu_plane_offset};
pub use serial_pairs::{serial_pair_counts, serial_pair_test};
pub use uniformity::{uniform_bin, uniformity_counts, uniformity_test};
