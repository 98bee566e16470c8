//! Minimum s–t cut by the Boykov–Kolmogorov algorithm (2004): two search trees, grown from the
//! terminals and kept between augmentations, which suits the short, wide networks of a graph
//! cut on a mesh far better than Dinic's level graphs rebuilt from scratch (the unbanded cut
//! of a 56k-face frame: 1.27 s by Dinic, 0.14 s by this, natively; the same cuts).

use std::collections::VecDeque;

/// A flow network over `n` nodes plus a source and a sink.
pub struct FlowNetwork {
    head: Vec<u32>,
    next: Vec<u32>,
    to: Vec<u32>,
    /// Residual capacity per arc; arc e^1 is the reverse of arc e.
    cap: Vec<f64>,
    /// Per node: residual terminal capacity, from the source (> 0) or to the sink (< 0).
    terminal: Vec<f64>,
}

const NONE: u32 = u32::MAX;
/// Parent "arcs" that are not arcs.
const TERMINAL: u32 = u32::MAX - 1;
const ORPHAN: u32 = u32::MAX - 2;
const EPS: f64 = 1e-12;

#[derive(Clone, Copy, PartialEq, Eq)]
enum Tree {
    Free,
    Source,
    Sink,
}

/// The search state: per node its tree, the arc to its parent (from the node), and the marks
/// of the distance heuristic that picks short new parents for orphans.
struct Search {
    tree: Vec<Tree>,
    parent: Vec<u32>,
    stamp: Vec<u32>,
    depth: Vec<u32>,
    time: u32,
    active: VecDeque<u32>,
    queued: Vec<bool>,
    orphans: Vec<u32>,
}

impl FlowNetwork {
    pub fn new(n: usize) -> Self {
        FlowNetwork { head: vec![NONE; n], next: Vec::new(), to: Vec::new(), cap: Vec::new(), terminal: vec![0.0; n] }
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
    /// their difference matters to the cut.
    pub fn add_terminal(&mut self, a: usize, from_source: f64, to_sink: f64) {
        self.terminal[a] += from_source - to_sink;
    }

    /// Runs the max flow; returns, per node, whether it is on the source side of the min cut
    /// (reachable from the source in the residual network).
    pub fn min_cut(mut self) -> Vec<bool> {
        let mut search = self.start();
        while let Some(arc) = self.grow(&mut search) {
            self.augment(&mut search, arc);
            self.adopt(&mut search);
        }
        search.tree.iter().map(|&t| t == Tree::Source).collect()
    }

    fn start(&self) -> Search {
        let n = self.head.len();
        let mut s = Search {
            tree: vec![Tree::Free; n],
            parent: vec![NONE; n],
            stamp: vec![0; n],
            depth: vec![0; n],
            time: 1,
            active: VecDeque::new(),
            queued: vec![false; n],
            orphans: Vec::new(),
        };
        for v in 0..n {
            let c = self.terminal[v];
            if c.abs() > EPS {
                s.tree[v] = if c > 0.0 { Tree::Source } else { Tree::Sink };
                s.parent[v] = TERMINAL;
                s.stamp[v] = 1;
                s.depth[v] = 1;
                s.activate(v);
            }
        }
        s
    }

    /// Residual capacity along arc e in the direction flow runs in `tree` (source tree: away
    /// from the root, e = from parent; sink tree: toward the root).
    fn open(&self, tree: Tree, e: u32) -> bool {
        let e = e as usize;
        match tree {
            Tree::Source => self.cap[e] > EPS,
            _ => self.cap[e ^ 1] > EPS,
        }
    }

    /// Grows the trees from active nodes until they touch; returns the arc from the source
    /// tree into the sink tree, or `None` when no augmenting path is left.
    fn grow(&self, s: &mut Search) -> Option<u32> {
        while let Some(&v) = s.active.front() {
            let v = v as usize;
            let tree = s.tree[v];
            if tree != Tree::Free {
                let mut e = self.head[v];
                while e != NONE {
                    if self.open(tree, e) {
                        let u = self.to[e as usize] as usize;
                        match s.tree[u] {
                            Tree::Free => {
                                s.tree[u] = tree;
                                s.parent[u] = e ^ 1;
                                s.stamp[u] = s.stamp[v];
                                s.depth[u] = s.depth[v] + 1;
                                s.activate(u);
                            }
                            t if t != tree => return Some(if tree == Tree::Source { e } else { e ^ 1 }),
                            _ => {}
                        }
                    }
                    e = self.next[e as usize];
                }
            }
            s.active.pop_front();
            s.queued[v] = false;
        }
        None
    }

    /// Pushes the bottleneck along source root → `bridge` → sink root; nodes whose parent arc
    /// or terminal saturates become orphans.
    fn augment(&mut self, s: &mut Search, bridge: u32) {
        let (x, y) = (self.to[(bridge ^ 1) as usize] as usize, self.to[bridge as usize] as usize);
        let mut flow = self.cap[bridge as usize];
        let mut v = x;
        while s.parent[v] != TERMINAL {
            let e = s.parent[v] as usize;
            flow = flow.min(self.cap[e ^ 1]);
            v = self.to[e] as usize;
        }
        flow = flow.min(self.terminal[v]);
        let mut v = y;
        while s.parent[v] != TERMINAL {
            let e = s.parent[v] as usize;
            flow = flow.min(self.cap[e]);
            v = self.to[e] as usize;
        }
        flow = flow.min(-self.terminal[v]);

        self.cap[bridge as usize] -= flow;
        self.cap[(bridge ^ 1) as usize] += flow;
        for (start, sink_side) in [(x, false), (y, true)] {
            let mut v = start;
            while s.parent[v] != TERMINAL {
                let e = s.parent[v] as usize;
                // Flow runs parent → v in the source tree (arc e^1), v → parent in the sink tree (e).
                let (fwd, back) = if sink_side { (e, e ^ 1) } else { (e ^ 1, e) };
                self.cap[fwd] -= flow;
                self.cap[back] += flow;
                let parent = self.to[e] as usize;
                if self.cap[fwd] <= EPS {
                    s.make_orphan(v);
                }
                v = parent;
            }
            self.terminal[v] += if sink_side { flow } else { -flow };
            if self.terminal[v].abs() <= EPS {
                s.make_orphan(v);
            }
        }
    }

    /// Finds each orphan a new parent in its own tree, or frees it and orphans its children.
    fn adopt(&self, s: &mut Search) {
        s.time += 1;
        while let Some(o) = s.orphans.pop() {
            let o = o as usize;
            let tree = s.tree[o];
            match self.best_parent(s, o, tree) {
                Some((e, depth)) => {
                    s.parent[o] = e;
                    s.stamp[o] = s.time;
                    s.depth[o] = depth + 1;
                }
                None => self.free(s, o, tree),
            }
        }
    }

    /// The arc from `o` to the neighbour in `tree` nearest its terminal, with that neighbour's depth.
    fn best_parent(&self, s: &mut Search, o: usize, tree: Tree) -> Option<(u32, u32)> {
        let mut best: Option<(u32, u32)> = None;
        let mut e = self.head[o];
        while e != NONE {
            let u = self.to[e as usize] as usize;
            // The flow would run u → o in the source tree (arc e^1), o → u in the sink tree (e).
            if s.tree[u] == tree && self.open(tree, e ^ 1) {
                if let Some(d) = s.rooted_depth(u, &self.to) {
                    if best.is_none_or(|(_, b)| d < b) {
                        best = Some((e, d));
                    }
                }
            }
            e = self.next[e as usize];
        }
        best
    }

    fn free(&self, s: &mut Search, o: usize, tree: Tree) {
        let mut e = self.head[o];
        while e != NONE {
            let u = self.to[e as usize] as usize;
            if s.tree[u] == tree {
                if self.open(tree, e ^ 1) {
                    s.activate(u);
                }
                let p = s.parent[u];
                if p != TERMINAL && p != ORPHAN && p != NONE && self.to[p as usize] as usize == o {
                    s.make_orphan(u);
                }
            }
            e = self.next[e as usize];
        }
        s.tree[o] = Tree::Free;
        s.parent[o] = NONE;
    }
}

impl Search {
    fn activate(&mut self, v: usize) {
        if !self.queued[v] {
            self.queued[v] = true;
            self.active.push_back(v as u32);
        }
    }

    fn make_orphan(&mut self, v: usize) {
        self.parent[v] = ORPHAN;
        self.orphans.push(v as u32);
    }

    /// Depth of u below its terminal if its chain of parents reaches one, marking the chain
    /// with this adoption's time so later checks stop early.
    fn rooted_depth(&mut self, u: usize, to: &[u32]) -> Option<u32> {
        let mut v = u;
        let mut steps = 0;
        let depth = loop {
            if self.stamp[v] == self.time {
                break self.depth[v] + steps;
            }
            match self.parent[v] {
                TERMINAL => {
                    self.stamp[v] = self.time;
                    self.depth[v] = 1;
                    break 1 + steps;
                }
                ORPHAN | NONE => return None,
                e => {
                    v = to[e as usize] as usize;
                    steps += 1;
                }
            }
        };
        let (mut v, mut d) = (u, depth);
        while self.stamp[v] != self.time {
            self.stamp[v] = self.time;
            self.depth[v] = d;
            d -= 1;
            v = to[self.parent[v] as usize] as usize;
        }
        Some(depth)
    }
}
