//! Correspondence between two meshes through their Laplace–Beltrami spectra: descriptors,
//! functional maps (Ovsjanikov et al. 2012), point maps and labels carried along them; and
//! through space, for frames in pieces: a rigid fit with scale.

mod align;
mod functional_map;
mod label_distribution;
mod mirror_axis;
mod nearest_rows;
mod product;
mod same_spectrum;
mod spectral_basis;
mod spectral_point_map;
mod wks;

pub use align::{align_copy, align_frames, fit_distance, FitFrame, Similarity, MAX_SAMPLES};
pub use same_spectrum::same_spectrum;
pub use functional_map::{functional_maps, FmapOptions};
pub use label_distribution::{face_label_distribution, vertex_label_distribution};
pub use nearest_rows::nearest_rows;
pub use product::{product, symmetric_product};
pub use spectral_basis::SpectralBasis;
pub use spectral_point_map::{spectral_point_map, strided, PointMapOptions};
pub use wks::wks;
