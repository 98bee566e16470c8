use super::SegmentError;

/// How seeds become labels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Seeds grown over the faces clearly nearest them (crease-aware distance, scaled by how far
    /// apart each label's seeds are), a random walk from those on the crease-aware face graph
    /// (only concave bends separate), borders made short by a graph cut (the walk has already
    /// stopped them at creases), seedless islands merged away; then walk and cut again across
    /// a thin band around those borders. The best on human segmentations (see README).
    Default,
    /// The previous default: the crease-aware walk from the seeds, walked again from each
    /// label's most confident tenth. Borders that follow no crease (the generator's) come out
    /// better; human segmentations worse.
    CreaseWalk,
    /// The 2017 report: an MLP on |φ| features, each face labelled on its own.
    Report,
    /// Lai et al. 2008: a random walk on the face graph from the seeds.
    RandomWalk,
}

impl Method {
    pub const ALL: [Method; 4] = [Method::Default, Method::CreaseWalk, Method::Report, Method::RandomWalk];

    pub fn name(self) -> &'static str {
        match self {
            Method::Default => "default",
            Method::CreaseWalk => "crease-walk",
            Method::Report => "report",
            Method::RandomWalk => "random-walk",
        }
    }
}

impl std::str::FromStr for Method {
    type Err = SegmentError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Method::ALL.into_iter().find(|m| m.name() == s).ok_or_else(|| SegmentError::UnknownMethod(s.to_string()))
    }
}
