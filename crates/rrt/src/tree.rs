//! The tree both RRT variants grow: vertex positions and parent links, and the path back to the
//! root.

use planner_core::{DVec2, Edge, EdgeKind, Graph, Pose, Probe};

/// Vertices with parent indices; vertex 0 is the root.
#[derive(Debug, Default)]
pub(crate) struct Tree {
    pub(crate) points: Vec<DVec2>,
    parents: Vec<u32>,
}

/// Vertices a tree has room for before it first grows its storage: more than a typical first
/// solution's tree (RRT* on forest-12 reaches about 150), so growing it rarely reallocates (RRT*
/// to its first solution there: 52.1 against 51.0 µs with room for 128).
pub(crate) const INITIAL_CAPACITY: usize = 256;

/// A vector holding `first`, with room for `capacity` elements: a tree's lists start at its root.
pub(crate) fn with_root<T>(first: T, capacity: usize) -> Vec<T> {
    let mut v = Vec::with_capacity(capacity);
    v.push(first);
    v
}

impl Tree {
    /// A tree of its root, recorded as vertex 0 in `probe`'s trace.
    pub(crate) fn new(root: DVec2, probe: &Probe) -> Self {
        probe.vertex(0, root);
        Self {
            points: with_root(root, INITIAL_CAPACITY),
            parents: with_root(0, INITIAL_CAPACITY),
        }
    }

    pub(crate) fn len(&self) -> usize {
        self.points.len()
    }

    /// Adds vertex `p` below `parent`, recording the vertex and its edge in `probe`'s trace.
    pub(crate) fn add(&mut self, p: DVec2, parent: u32, probe: &Probe) -> u32 {
        self.points.push(p);
        self.parents.push(parent);
        let v = self.points.len() as u32 - 1;
        probe.vertex(v, p);
        probe.edge(parent, v, EdgeKind::Connection);
        v
    }

    /// The path from the root to vertex `end`.
    pub(crate) fn path_to(&self, end: u32) -> Vec<Pose> {
        // Room for the longest path the tree can hold, so it is allocated once, in one pass.
        let mut path = Vec::with_capacity(self.points.len());
        path.push(Pose::point(self.points[end as usize]));
        let mut v = end;
        while v != 0 {
            v = self.parents[v as usize];
            path.push(Pose::point(self.points[v as usize]));
        }
        path.reverse();
        path
    }

    pub(crate) fn graph(&self) -> Graph {
        Graph {
            vertices: self.points.clone(),
            edges: (1..self.points.len() as u32)
                .map(|v| Edge {
                    from: self.parents[v as usize],
                    to: v,
                    kind: EdgeKind::Connection,
                })
                .collect(),
        }
    }
}
