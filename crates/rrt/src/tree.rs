//! The tree both RRT variants grow: vertex positions and parent links, and the path back to the
//! root.

use planner_core::{DVec2, Edge, EdgeKind, Graph, Pose};

/// Vertices with parent indices; vertex 0 is the root.
#[derive(Debug, Default)]
pub(crate) struct Tree {
    pub(crate) points: Vec<DVec2>,
    parents: Vec<u32>,
}

/// Vertices a tree has room for before it first grows its storage: a typical first solution's.
pub(crate) const INITIAL_CAPACITY: usize = 256;

impl Tree {
    pub(crate) fn new(root: DVec2) -> Self {
        let mut tree = Self {
            points: Vec::with_capacity(INITIAL_CAPACITY),
            parents: Vec::with_capacity(INITIAL_CAPACITY),
        };
        tree.points.push(root);
        tree.parents.push(0);
        tree
    }

    pub(crate) fn len(&self) -> usize {
        self.points.len()
    }

    pub(crate) fn add(&mut self, p: DVec2, parent: u32) -> u32 {
        self.points.push(p);
        self.parents.push(parent);
        self.points.len() as u32 - 1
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
