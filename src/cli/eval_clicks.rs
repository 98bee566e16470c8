use super::eval::frames;
use super::Io;
use crate::evaluate::{click_session, ClickSession, Following};
use crate::segment::{FollowTuning, Method, Stages};

/// Clicks are counted up to this many (NoC@20 in interactive segmentation): a session that
/// never reaches a target counts as this many clicks.
pub const MAX_CLICKS: usize = 20;

pub struct ClickArgs<'a> {
    pub dir: &'a str,
    pub methods: &'a [Method],
    pub models: Option<&'a [String]>,
    pub one_part: bool,
    pub following: Following,
    pub stages: Stages,
    pub tuning: FollowTuning,
}

/// Scores the interactive protocol on every segmentation under `dir` (as `lunette eval`
/// finds them): clicks to 95 % and 98 % of the surface right and the largest fall one click
/// caused, per method. Prints a Markdown table (mean per model, then the mean of the models)
/// and one JSON line per segmentation on stderr.
pub fn run(args: &ClickArgs, io: &mut dyn Io) -> Result<(), String> {
    let mut rows = Vec::new();
    for frame in frames(args.dir, args.models, io)? {
        let (mut segmenter, segs, truths) = match frame.load(args.one_part, args.stages, io) {
            Ok(loaded) => loaded,
            Err(e) => {
                // One frame that does not open is named; the others are still scored.
                io.stderr(&format!("{}: not scored: {e}\n", frame.id));
                continue;
            }
        };
        segmenter.follow = args.tuning;
        let mut per_method = vec![Vec::new(); args.methods.len()];
        for (seg, truth) in segs.iter().zip(&truths) {
            let mut line = serde_json::json!({"model": frame.id, "segmentation": seg});
            for (m, &method) in args.methods.iter().enumerate() {
                let session = click_session(&segmenter, truth, method, args.following, 0.98, MAX_CLICKS).map_err(|e| format!("{seg}: {e}"))?;
                line[method.name()] = session_json(&session);
                per_method[m].push(session);
            }
            io.stderr(&format!("{line}\n"));
        }
        rows.push((frame.id.clone(), per_method));
    }
    io.stdout(&table(args.methods, &rows));
    Ok(())
}

fn session_json(s: &ClickSession) -> serde_json::Value {
    serde_json::json!({
        "parts": s.first, "to95": s.clicks_to(0.95), "to98": s.clicks_to(0.98),
        "fall": s.largest_fall(), "accuracy": s.accuracy.iter().map(|a| (a * 1e4).round() / 1e4).collect::<Vec<_>>(),
        "ms": s.seconds.iter().map(|t| (t * 1e4).round() / 10.0).collect::<Vec<_>>(),
    })
}

/// The scores of a set of sessions: parts, clicks to 95 %, to 98 %, the mean and the largest
/// fall, the longest a click took to label (ms).
fn summary(sessions: &[ClickSession]) -> [f64; 6] {
    let n = sessions.len().max(1) as f64;
    let mean = |f: &dyn Fn(&ClickSession) -> f64| sessions.iter().map(f).sum::<f64>() / n;
    let capped = |t: f64| move |s: &ClickSession| s.clicks_to(t).unwrap_or(MAX_CLICKS) as f64;
    [
        mean(&|s| s.first as f64),
        mean(&capped(0.95)),
        mean(&capped(0.98)),
        mean(&|s| s.largest_fall()),
        sessions.iter().map(|s| s.largest_fall()).fold(0.0, f64::max),
        1e3 * sessions.iter().flat_map(|s| s.seconds.iter().copied()).fold(0.0, f64::max),
    ]
}

fn table(methods: &[Method], rows: &[(String, Vec<Vec<ClickSession>>)]) -> String {
    let mut out = String::from("Clicks (one per true part, then one in the largest wrong region each time; 20 if never)\n\n| model | method | parts | to 95 % | to 98 % | mean fall | largest fall | slowest click ms |\n|---|---|---:|---:|---:|---:|---:|---:|\n");
    let cell = |s: [f64; 6]| format!("{:.1} | {:.2} | {:.2} | {:.3} | {:.3} | {:.0}", s[0], s[1], s[2], s[3], s[4], s[5]);
    for (id, per_method) in rows {
        for (m, sessions) in per_method.iter().enumerate() {
            out.push_str(&format!("| {id} | {} | {} |\n", methods[m].name(), cell(summary(sessions))));
        }
    }
    for (m, method) in methods.iter().enumerate() {
        let models: Vec<[f64; 6]> = rows.iter().map(|(_, p)| summary(&p[m])).collect();
        let n = models.len().max(1) as f64;
        let mut mean: [f64; 6] = std::array::from_fn(|k| models.iter().map(|s| s[k]).sum::<f64>() / n);
        mean[4] = models.iter().map(|s| s[4]).fold(0.0, f64::max);
        mean[5] = models.iter().map(|s| s[5]).fold(0.0, f64::max);
        let beyond = models.iter().filter(|s| s[2] - s[0] <= 2.0).count();
        out.push_str(&format!("| **mean** | {} | {} |\n", method.name(), cell(mean)));
        out.push_str(&format!("\n{}: to 98 % within 2 clicks beyond one per part on {beyond} of {} models; clicks beyond one per part to 98 %: {:.2} on average.\n", method.name(), models.len(), mean[2] - mean[0]));
    }
    out
}
