use crate::segment::{SegmentError, Segmenter};
use crate::transfer::{carry_part, CarriedPart, transfer_labels, transfer_labels_carried, Template, TransferRule, Transferred};
use web_time::Instant;

/// `transfer_labels` with the templates' fits or maps shared among `threads` threads (each
/// template's is most of a transfer's time): the same labels, sooner for a library onto one
/// frame. One thread, one template or wasm: `transfer_labels` itself.
pub(super) fn transfer_on_threads(templates: &[Template], classes: usize, target: &Segmenter, rule: TransferRule, threads: usize) -> Result<Transferred, SegmentError> {
    if threads < 2 || templates.len() < 2 || cfg!(target_arch = "wasm32") {
        return transfer_labels(templates, classes, target, rule);
    }
    let start = Instant::now();
    let rule = rule.resolve(templates, target);
    let share = templates.len().div_ceil(threads);
    let parts = std::thread::scope(|scope| {
        let running: Vec<_> = templates.chunks(share).enumerate().map(|(i, chunk)| scope.spawn(move || carry_part(chunk, i * share, classes, target, rule, &mut |_| {}))).collect();
        running.into_iter().map(|t| t.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic))).collect::<Result<Vec<_>, _>>()
    })?;
    let carrying = start.elapsed().as_secs_f64();
    let carried = CarriedPart::join_all(parts).ok_or(SegmentError::CarriedPart { carried: 0..0, templates: templates.len() })?;
    let mut out = transfer_labels_carried(templates, classes, target, carried)?;
    out.timings.carry += carrying;
    Ok(out)
}
