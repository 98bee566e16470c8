//! Scoring segmentations: the simulated careful user (seeds, and the clicks that correct a result), area accuracy, and agreement between two
//! segmentations with their labels matched.

mod accuracy;
mod class_iou;
mod matched_agreement;
mod simulate_correction;
mod simulate_seeds;

pub use accuracy::area_accuracy;
pub use class_iou::class_iou;
pub use matched_agreement::matched_agreement;
pub use simulate_correction::simulate_correction;
pub use simulate_seeds::simulate_seeds;
