//! Labels carried from labelled templates to a new frame: through the spectra (the default),
//! or after a rigid alignment; the carried seeds and each face's confidence.

mod align_fronts;
mod arm_parts;
mod arm_pieces;
mod carried_seeds;
mod carry_seeds;
mod frame_arms;
mod fuse_label_sums;
mod lens_holders;
mod neck_cut;
mod read_template_set;
mod neck_parts;
mod see_through_lens_labels;
mod small_parts_of_pieces;
mod small_piece_labels;
mod stray_regions;
mod symmetric_labels;
mod template_set;
mod transfer_confidence;
mod transfer_labels;
mod whole_lenses;
mod whole_pieces;
mod whole_piece_labels;
mod write_template_set;

pub use crate::correspond::Similarity;
pub use align_fronts::align_fronts;
pub use arm_parts::{arm_parts, merge_arm_parts, place_arms, ArmPart};
pub use arm_pieces::{arm_pieces, temple_piece_labels};
pub use carried_seeds::carried_seeds;
pub use frame_arms::place_frame_arms;
pub use fuse_label_sums::{drawn_labels, fuse_label_sums};
pub use carry_seeds::{transfer_seeds, TransferRule};
pub use lens_holders::lens_holders;
pub use neck_cut::{neck_cut, NeckCut};
pub use neck_parts::{merge_neck_parts, neck_parts, place_necks, NeckPart};
pub use see_through_lens_labels::see_through_lens_labels;
pub use small_parts_of_pieces::small_parts_of_pieces;
pub use small_piece_labels::{drop_small_piece_labels, small_piece_labels};
pub use stray_regions::{merge_stray_regions, one_region_labels};
pub use symmetric_labels::symmetric_labels;
pub use template_set::{TemplateFile, TemplateSet, TemplateSetError, TEMPLATE_SET_FORMAT, TEMPLATE_SET_VERSION};
pub use transfer_confidence::transfer_confidence;
pub use whole_lenses::whole_lenses;
pub use whole_pieces::whole_pieces;
pub use whole_piece_labels::{clear_whole_piece_labels, whole_piece_labels};
pub use transfer_labels::{transfer_labels, transfer_labels_with, Template, TransferTimings, Transferred};
