use super::SegmentError;

/// How seeds become labels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// A random walk on a crease-aware face graph (only concave bends separate), walked again
    /// from each label's most confident faces, then any seedless island merged away. The best
    /// of everything measured so far (see README).
    Default,
    /// The 2017 report: an MLP on |φ| features, each face labelled on its own.
    Report,
    /// Lai et al. 2008: a random walk on the face graph from the seeds.
    RandomWalk,
}

impl Method {
    pub const ALL: [Method; 3] = [Method::Default, Method::Report, Method::RandomWalk];

    pub fn name(self) -> &'static str {
        match self {
            Method::Default => "default",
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
