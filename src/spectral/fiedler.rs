use super::{cotmatrix, eigs, massmatrix, EigsOptions, SpectralError};
use crate::mesh::TriMesh;

/// The Fiedler vector of a connected mesh: #V values of the first non-constant eigenfunction of
/// its cotangent Laplacian against its lumped mass. Its level sets sweep the surface from one
/// end to the other, and the sweep passes a narrow neck in few steps (Cheeger's inequality).
/// On a mesh in several pieces the result is a piece's indicator, not a sweep.
pub fn fiedler(mesh: &TriMesh) -> Result<Vec<f64>, SpectralError> {
    let n = mesh.positions.len();
    if n < 3 {
        return Err(SpectralError::TooFewVertices { wanted: 2, vertices: n });
    }
    let options = EigsOptions { k: 2, ..EigsOptions::default() };
    let (eigen, _) = eigs(&cotmatrix(mesh), &massmatrix(mesh), &vec![0; n], 1, &options, &mut |_| true)?;
    Ok(eigen.vectors.column(1).iter().copied().collect())
}
