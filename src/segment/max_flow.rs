//! Minimum s–t cut by Dinic's algorithm, for the graph cut that snaps label borders.

/// A flow network over `n` nodes plus a source and a sink.
pub struct FlowNetwork {
    head: Vec<u32>,
    next: Vec<u32>,
    to: Vec<u32>,
    cap: Vec<f64>,
    /// Per node: net terminal capacity, from the source (> 0) or to the sink (< 0).
    terminal: Vec<f64>,
    source: usize,
    sink: usize,
}

const NONE: u32 = u32::MAX;

impl FlowNetwork {
    pub fn new(n: usize) -> Self {
        FlowNetwork { head: vec![NONE; n + 2], next: Vec::new(), to: Vec::new(), cap: Vec::new(), terminal: vec![0.0; n], source: n, sink: n + 1 }
    }

    /// Edge a→b of capacity `ab` and b→a of capacity `ba`.
    pub fn add_edge(&mut self, a: usize, b: usize, ab: f64, ba: f64) {
        for (from, to, c) in [(a, b, ab), (b, a, ba)] {
            self.to.push(to as u32);
            self.cap.push(c.max(0.0));
            self.next.push(self.head[from]);
            self.head[from] = (self.to.len() - 1) as u32;
        }
    }

    /// Capacity `from_source` from the source to `a` and `to_sink` from `a` to the sink. Only
    /// their difference matters to the cut, and one terminal edge per node keeps the flow short.
    pub fn add_terminal(&mut self, a: usize, from_source: f64, to_sink: f64) {
        self.terminal[a] += from_source - to_sink;
    }

    fn connect_terminals(&mut self) {
        let (s, t) = (self.source, self.sink);
        for a in 0..self.terminal.len() {
            let c = self.terminal[a];
            if c > 0.0 {
                self.add_edge(s, a, c, 0.0);
            } else if c < 0.0 {
                self.add_edge(a, t, -c, 0.0);
            }
        }
    }

    /// Runs the max flow; returns, per node, whether it is on the source side of the min cut.
    pub fn min_cut(mut self) -> Vec<bool> {
        self.connect_terminals();
        let n = self.head.len();
        let mut level = vec![u32::MAX; n];
        let mut current = vec![NONE; n];
        while self.levels(&mut level) {
            current.copy_from_slice(&self.head);
            while self.augment(&level, &mut current) > 0.0 {}
        }
        self.levels(&mut level);
        (0..n - 2).map(|v| level[v] != u32::MAX).collect()
    }

    /// BFS levels from the source over residual edges; true if the sink is reached.
    fn levels(&self, level: &mut [u32]) -> bool {
        level.fill(u32::MAX);
        level[self.source] = 0;
        let mut queue = std::collections::VecDeque::from([self.source]);
        while let Some(v) = queue.pop_front() {
            let mut e = self.head[v];
            while e != NONE {
                let w = self.to[e as usize] as usize;
                if self.cap[e as usize] > 1e-12 && level[w] == u32::MAX {
                    level[w] = level[v] + 1;
                    queue.push_back(w);
                }
                e = self.next[e as usize];
            }
        }
        level[self.sink] != u32::MAX
    }

    /// One augmenting path along increasing levels (iterative DFS); returns the flow pushed.
    fn augment(&mut self, level: &[u32], current: &mut [u32]) -> f64 {
        let mut path: Vec<u32> = Vec::new();
        let mut v = self.source;
        loop {
            if v == self.sink {
                let flow = path.iter().map(|&e| self.cap[e as usize]).fold(f64::INFINITY, f64::min);
                for &e in &path {
                    self.cap[e as usize] -= flow;
                    self.cap[(e ^ 1) as usize] += flow;
                }
                return flow;
            }
            let mut e = current[v];
            while e != NONE {
                let w = self.to[e as usize] as usize;
                if self.cap[e as usize] > 1e-12 && level[w] == level[v] + 1 {
                    break;
                }
                e = self.next[e as usize];
            }
            current[v] = e;
            if e == NONE {
                // Dead end: retreat and skip the edge that led here.
                let Some(back) = path.pop() else { return 0.0 };
                v = self.to[(back ^ 1) as usize] as usize;
                current[v] = self.next[current[v] as usize];
                continue;
            }
            path.push(e);
            v = self.to[e as usize] as usize;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::FlowNetwork;
    use rand_core::{Rng, SeedableRng};

    /// The cut found costs what the cheapest of all 2^n cuts costs, on small random networks.
    #[test]
    fn min_cut_matches_brute_force() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        let mut unit = move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        for _ in 0..50 {
            let n = 7;
            let edges: Vec<(usize, usize, f64, f64)> = (0..14)
                .map(|_| ((unit() * n as f64) as usize, (unit() * n as f64) as usize, unit(), unit()))
                .filter(|e| e.0 != e.1)
                .collect();
            let terminals: Vec<(f64, f64)> = (0..n).map(|_| (unit(), unit())).collect();
            let cost = |source_side: &dyn Fn(usize) -> bool| {
                let mut c = 0.0;
                for &(a, b, ab, ba) in &edges {
                    c += match (source_side(a), source_side(b)) { (true, false) => ab, (false, true) => ba, _ => 0.0 };
                }
                for (v, &(s, t)) in terminals.iter().enumerate() {
                    c += if source_side(v) { t } else { s };
                }
                c
            };
            let best = (0..1u32 << n).map(|m| cost(&|v| m >> v & 1 == 1)).fold(f64::INFINITY, f64::min);
            let mut net = FlowNetwork::new(n);
            edges.iter().for_each(|&(a, b, ab, ba)| net.add_edge(a, b, ab, ba));
            terminals.iter().enumerate().for_each(|(v, &(s, t))| net.add_terminal(v, s, t));
            let side = net.min_cut();
            assert!((cost(&|v| side[v]) - best).abs() < 1e-9, "{} vs {best}", cost(&|v| side[v]));
        }
    }
}
