//! Scoring segmentations: the simulated careful user (seeds, and the clicks that correct a result), area accuracy, agreement between two
//! segmentations with their labels matched, a frame's temples opened otherwise, a frame turned, mirrored and scaled, one without its file's structure, and one cut into pieces at its labels.

mod accuracy;
mod click_session;
mod simulate_clicks;
mod class_iou;
mod matched_agreement;
mod pose_mesh;
mod simulate_correction;
mod simulate_seeds;
mod splay_temples;
mod split_at_labels;
mod without_structure;

pub use accuracy::area_accuracy;
pub use click_session::{click_session, ClickSession, Following};
pub use simulate_clicks::{correcting_click, first_clicks};
pub use class_iou::class_iou;
pub use matched_agreement::matched_agreement;
pub use pose_mesh::pose_mesh;
pub use simulate_correction::simulate_correction;
pub use simulate_seeds::simulate_seeds;
pub use splay_temples::splay_temples;
pub use split_at_labels::split_at_labels;
pub use without_structure::without_structure;
