use super::arm_parts::{median, ArmSweep, Reach, SMOOTHING};
use super::arm_pieces::most;
use super::neck_cut::{neck_cut, NeckCut};
use super::neck_parts::give;
use crate::segment::{argmax, Segmenter};
use nalgebra::DMatrix;

/// The front's width: the median level-set length over the middle of the sweep (from this
/// share of the area to its complement), past the temples and away from the bridge's dip.
const FRONT_SPAN: f64 = 0.25;
/// From each end of the sweep, the arm runs while its level sets stay under this share of the
/// front's width (the PSB temples: 0.1–0.4, their hinges 0.5–0.9).
const ARM_UNDER: f64 = 0.5;
/// An arm holds at least this share of the surface (the PSB temples: 0.07 and more); less is
/// the cap at the end of a front without temples.
const MIN_ARM_SHARE: f64 = 0.04;
/// The front is at least this many times wider than an arm.
const WIDER: f64 = 2.0;

/// Places the temples of a frame in one piece from its own shape, where the templates' fit
/// cannot (a template in pieces has no arm to carry; temples opened flat are fitted onto its
/// front): the frame's Fiedler sweep runs tip to tip, and each end that stays narrow against
/// the front is an arm, ended where the sweep widens (`ArmSweep::reaches`). Its faces take the
/// temple label (of `temples`) carried most onto them, or the first; faces past where it widens
/// lose any temple label to the other label carried most there. `p`: #F×K over `target`'s
/// welded faces, changed in place. The sweep covers the frame's largest piece (at least 0.9 of
/// its area, `neck_cut`); a frame without such a piece, or without two narrow ends, is left.
pub fn place_frame_arms(target: &Segmenter, p: &mut DMatrix<f64>, temples: &[u32]) {
    let Some(&first) = temples.first() else { return };
    let all = vec![true; target.areas.len()];
    let Some(cut) = neck_cut(&target.mesh.welded.mesh, &target.graph, &target.areas, &all).ok().flatten() else { return };
    let smooth = cut.smoothed_lengths(SMOOTHING);
    let Some(front) = median((0..smooth.len()).filter(|&i| (cut.position[i] - 0.5).abs() <= 0.5 - FRONT_SPAN).map(|i| smooth[i]).collect()) else { return };
    let Some(ends) = [false, true].map(|high| end_arm(&cut, &smooth, front, high)).into_iter().collect::<Option<Vec<_>>>() else { return };
    let labels = argmax(p);
    for sweep in &ends {
        let half: Vec<usize> = (0..cut.faces.len()).filter(|&i| (cut.position[i] >= 0.5) == sweep.arm_high).collect();
        let reaches = sweep.reaches();
        let faces_at = |reach: Reach| -> Vec<usize> { half.iter().filter(|&&i| reaches[i] == reach).map(|&i| cut.faces[i]).collect() };
        let (arm, join) = (faces_at(Reach::Arm), faces_at(Reach::Join));
        let label = most_carried(target, &labels, &arm, &|l| temples.contains(&l)).unwrap_or(first);
        arm.iter().for_each(|&f| give(p, f, label as usize, label as usize, 1.0));
        let Some(front_label) = most_carried(target, &labels, &join, &|l| !temples.contains(&l)) else { continue };
        for &f in join.iter().filter(|&&f| temples.contains(&labels[f])) {
            give(p, f, labels[f] as usize, front_label as usize, 0.0);
        }
    }
}

/// The arm at the high (or low) end of the frame's sweep `cut` (`smooth`: its smoothed
/// level-set lengths), if that end is narrow against the `front`'s width.
fn end_arm(cut: &NeckCut, smooth: &[f64], front: f64, high: bool) -> Option<ArmSweep> {
    let from_end: Vec<usize> = if high { (0..smooth.len()).rev().collect() } else { (0..smooth.len()).collect() };
    let run: Vec<usize> = from_end.into_iter().take_while(|&i| smooth[i] <= ARM_UNDER * front).collect();
    let share = |i: usize| if high { 1.0 - cut.position[i] } else { cut.position[i] };
    let reach = share(*run.last()?);
    let width = median(run.iter().filter(|&&i| share(i) <= reach / 2.0).map(|&i| smooth[i]).collect())?;
    let middle = cut.position[run[run.len() / 2]];
    let arm = reach >= MIN_ARM_SHARE && front >= WIDER * width && width > 0.0;
    arm.then(|| ArmSweep::along(cut.clone(), smooth.to_vec(), high, middle, width, front))
}

/// The label `keep` allows that holds most of the area of `faces` (#F `labels`), if any.
fn most_carried(target: &Segmenter, labels: &[u32], faces: &[usize], keep: &dyn Fn(u32) -> bool) -> Option<u32> {
    let mut held = vec![0.0; labels.iter().max().map_or(0, |&l| l as usize + 1)];
    faces.iter().for_each(|&f| held[labels[f] as usize] += target.areas[f]);
    most(&held, keep)
}
