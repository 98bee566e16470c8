//! From seeds to labelled faces: seeds, the face graph, crease distances and cores, random
//! walks, the graph cut, clean-up, and the cached pipeline (`Segmenter`).

mod argmax;
mod border_band;
mod changes_near_seeds;
mod cleanup;
mod crease_distance;
mod error;
mod face_graph;
mod face_parts;
mod graph_cut;
mod label_regions;
mod max_flow;
mod method;
mod mirrored_seeds;
mod nearest_seed_cores;
mod part_fragments;
mod part_labels;
mod part_owners;
mod pipeline;
mod random_walk;
mod seeds;
mod unreached;
mod user_seeds_first;

pub use argmax::argmax;
pub use border_band::outside_border_band;
pub use changes_near_seeds::changes_near_seeds;
pub use cleanup::merge_seedless_regions;
pub use crease_distance::{crease_distance, crease_distance_within, CreaseSteps};
pub use error::SegmentError;
pub use face_parts::{face_parts, file_parts};
pub use face_graph::{face_graph, FaceEdge, FaceGraph, CREASE_CONVEX_FACTOR, LAI_CONVEX_FACTOR};
pub use graph_cut::shorten_borders;
pub use label_regions::{label_regions, part_label_regions};
pub use max_flow::FlowNetwork;
pub use method::Method;
pub use mirrored_seeds::{with_mirrored_seeds, Reflection};
pub use nearest_seed_cores::{core_steps, nearest_seed_cores};
pub use part_fragments::label_part_fragments;
pub use part_labels::confine_part_labels;
pub use part_owners::keep_parts_to_their_label;
pub use pipeline::Segmenter;
pub use random_walk::random_walk;
pub use seeds::{Seed, Seeds, MAX_LABELS};
pub use unreached::{label_unreached, PieceStructure};
pub use user_seeds_first::{user_seeds_first, USER_SEED_RADIUS};
