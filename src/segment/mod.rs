//! From seeds to labelled faces: seeds, the face graph, random walks, the MLP methods,
//! clean-up, the cached pipeline, and the simulated user that `lunette eval` scores.

mod accuracy;
mod align;
mod border_band;
mod carried_seeds;
mod cleanup;
mod crease_distance;
mod error;
mod face_graph;
mod graph_cut;
mod matched_agreement;
mod max_flow;
mod method;
mod model;
mod nearest_seed_cores;
mod pipeline;
mod random_walk;
mod seeds;
mod simulate_seeds;
mod transfer;
mod transfer_confidence;
mod transfer_labels;
mod unreached;

pub use accuracy::area_accuracy;
pub use align::{align, Similarity};
pub use border_band::outside_border_band;
pub use carried_seeds::carried_seeds;
pub use cleanup::merge_seedless_regions;
pub use crease_distance::{crease_distance, CreaseSteps};
pub use error::SegmentError;
pub use face_graph::{face_graph, FaceEdge, FaceGraph, CREASE_CONVEX_FACTOR, LAI_CONVEX_FACTOR};
pub use graph_cut::shorten_borders;
pub use matched_agreement::matched_agreement;
pub use method::Method;
pub use model::{model_features, TrainedModel};
pub use crate::mesh::PointIndex;
pub use nearest_seed_cores::{core_steps, nearest_seed_cores};
pub use pipeline::Segmenter;
pub use random_walk::random_walk;
pub use seeds::{Seed, Seeds, MAX_LABELS};
pub use simulate_seeds::simulate_seeds;
pub use transfer::{transfer_seeds, TransferRule};
pub use transfer_confidence::transfer_confidence;
pub use unreached::label_unreached;
pub use transfer_labels::{transfer_labels, Template, Transferred};
