//! Triangle meshes: reading every supported format from bytes, welding, topology.

mod error;
mod external;
mod front_view;
mod gltf;
mod lens_faces;
mod load;
mod mirror_pieces;
mod obj;
mod off;
mod parts;
mod ply;
mod point_index;
mod read;
mod stl;
mod text;
mod topology;
pub(crate) mod trimesh;
mod weld;
mod write_glb;
mod write_off;
mod write_zip;

pub use error::MeshError;
pub use external::{ExternalFiles, FileMap, NoFiles};
pub use front_view::front_view;
pub use lens_faces::lens_faces;
pub use load::{load_mesh, LoadedMesh, MeshSummary};
pub use mirror_pieces::{mirror_pieces, mirror_plane};
pub use parts::{part_of_faces, see_through_faces, Part};
pub use point_index::PointIndex;
pub use read::{read_mesh, MeshFormat, ReadOptions};
pub use topology::{topology, Topology, NO_FACE};
pub use trimesh::{BoundingBox, TriMesh};
pub use weld::{weld, Welded};
pub use write_glb::{write_glb, ExportLabel};
pub use write_off::write_off;
pub use write_zip::{write_zip, ZipError};
