use super::{area_accuracy, correcting_click, first_clicks};
use crate::segment::{Method, SegmentError, Segmenter};

/// A simulated user's clicks on one frame and what the labels scored after each.
#[derive(Debug, Clone)]
pub struct ClickSession {
    /// The clicks (welded face, label) in the order given.
    pub clicks: Vec<(usize, u32)>,
    /// Area accuracy after the first clicks (one per true label, given at once) and after each
    /// corrective click: `accuracy[i]` with `first + i` clicks.
    pub accuracy: Vec<f64>,
    /// How many first clicks there were (the truth's labels).
    pub first: usize,
    /// Seconds each corrective click took to label.
    pub seconds: Vec<f64>,
}

impl ClickSession {
    /// The number of clicks after which the accuracy first reached `target`; None if it never
    /// did within the session.
    pub fn clicks_to(&self, target: f64) -> Option<usize> {
        self.accuracy.iter().position(|&a| a >= target).map(|i| self.first + i)
    }

    /// The largest drop in accuracy one corrective click caused (0 if none lowered it).
    pub fn largest_fall(&self) -> f64 {
        self.accuracy.windows(2).map(|w| w[0] - w[1]).fold(0.0, f64::max)
    }
}

/// How labels follow a click: segmented again from every click (`Full`), or the labels on
/// screen kept as the user's accepted state and changed only where the new click competes
/// (`Local`, as the page does).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Following {
    Full,
    Local,
}

/// Clicks on `segmenter`'s frame against `truth` (#F welded faces): one at the centre of each
/// true label's largest region, segmented at once by `method`; then, after each result, one at
/// the centre of the largest wrong region with its true label, until the accuracy reaches
/// `target` or `max_clicks` clicks were made.
pub fn click_session(segmenter: &Segmenter, truth: &[u32], method: Method, following: Following, target: f64, max_clicks: usize) -> Result<ClickSession, SegmentError> {
    let classes = truth.iter().copied().max().map_or(1, |m| m as usize + 1);
    let steps = segmenter.surface_steps();
    let (graph, areas) = (&segmenter.graph, &segmenter.areas);
    let mut clicks = first_clicks(graph, steps, areas, truth);
    let first = clicks.len();
    let mut labels = segmenter.segment(&clicks, classes, method)?;
    let mut accuracy = vec![area_accuracy(&labels, truth, areas)];
    let mut seconds = Vec::new();
    while accuracy.last().is_some_and(|&a| a < target) && clicks.len() < max_clicks {
        let Some(click) = correcting_click(graph, steps, areas, &labels, truth) else { break };
        let start = web_time::Instant::now();
        labels = match following {
            Following::Full => {
                clicks.push(click);
                segmenter.segment(&clicks, classes, method)?
            }
            Following::Local => {
                let before = clicks.clone();
                clicks.push(click);
                segmenter.follow_clicks(&labels, &before, &clicks, classes, method)?
            }
        };
        seconds.push(start.elapsed().as_secs_f64());
        accuracy.push(area_accuracy(&labels, truth, areas));
    }
    Ok(ClickSession { clicks, accuracy, first, seconds })
}

