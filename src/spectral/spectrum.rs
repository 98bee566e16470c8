use super::{cotmatrix, eigs, massmatrix, Eigen, EigsOptions, Progress, SpectralError};
use crate::mesh::LoadedMesh;
use web_time::Instant;

/// Seconds spent in each stage of [`spectrum`].
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct SpectrumTimings {
    pub build: f64,
    pub factorise: f64,
    pub iterate: f64,
}

/// The `options.k` smallest eigenpairs of the welded mesh's cotangent Laplacian against its
/// lumped mass (eigenvectors #V×k over the welded vertices).
pub fn spectrum(
    mesh: &LoadedMesh,
    options: &EigsOptions,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<(Eigen, SpectrumTimings), SpectralError> {
    let start = Instant::now();
    let l = cotmatrix(&mesh.welded.mesh);
    let mass = massmatrix(&mesh.welded.mesh);
    let build = start.elapsed().as_secs_f64();
    let t = &mesh.topology;
    let (eigen, timings) = eigs(&l, &mass, &t.vertex_component, t.components, options, progress)?;
    Ok((eigen, SpectrumTimings { build, factorise: timings.factorise, iterate: timings.iterate }))
}
