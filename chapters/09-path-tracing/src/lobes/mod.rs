//! The smooth lobes, each sampled by its own density and evaluated for any direction: the
//! Lambertian surface's cosine lobe and the GGX metal's visible normals.

mod diffuse;
mod glossy;

pub use diffuse::{diffuse_density, sample_diffuse};
pub use glossy::{glossy_density, glossy_reflectance, sample_glossy};
