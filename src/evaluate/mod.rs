//! Scoring segmentations: the simulated careful user, area accuracy, and agreement between two
//! segmentations with their labels matched.

mod accuracy;
mod class_iou;
mod matched_agreement;
mod simulate_seeds;

pub use accuracy::area_accuracy;
pub use class_iou::class_iou;
pub use matched_agreement::matched_agreement;
pub use simulate_seeds::simulate_seeds;
