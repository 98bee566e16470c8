use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpectralError {
    #[error("the eigensolver did not converge: {converged} of {wanted} eigenpairs after {restarts} restarts")]
    NotConverged { converged: usize, wanted: usize, restarts: usize },
    #[error("the shifted Laplacian could not be factorised ({0})")]
    Factorisation(String),
    #[error("asked for {wanted} eigenpairs of a mesh with {vertices} vertices")]
    TooFewVertices { wanted: usize, vertices: usize },
    #[error("cancelled")]
    Cancelled,
}
