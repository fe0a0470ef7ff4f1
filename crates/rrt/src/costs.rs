//! Costs-to-come beside a tree, with each vertex's children, so that a vertex given a cheaper
//! parent (RRT*'s rewiring, BIT*'s) lowers its whole subtree's costs with it.
//!
//! Design choice: children form linked lists through the vertices (first child, next sibling),
//! so growing the tree allocates nothing per vertex.

use crate::tree::with_root;

/// Costs and children beside the tree, so a rewired vertex's subtree can be updated. Children
/// form linked lists through the vertices (first child, next sibling), so growing the tree
/// allocates nothing per vertex.
pub(crate) struct Costs {
    /// Each vertex's cost-to-come (infinite for a point not in the tree).
    pub(crate) cost: Vec<f64>,
    first_child: Vec<u32>,
    next_sibling: Vec<u32>,
    /// The subtree walk's pending vertices, kept between walks.
    stack: Vec<u32>,
}

/// The end of a child list.
pub(crate) const NONE: u32 = u32::MAX;

impl Costs {
    /// The root alone, at cost 0, with room for `capacity` vertices before the lists grow.
    pub(crate) fn new(capacity: usize) -> Self {
        Self {
            cost: with_root(0.0, capacity),
            first_child: with_root(NONE, capacity),
            next_sibling: with_root(NONE, capacity),
            stack: Vec::new(),
        }
    }

    /// Adds the next vertex, a child of `parent` at cost `cost`.
    pub(crate) fn push(&mut self, parent: u32, cost: f64) {
        let v = self.cost.len() as u32;
        self.cost.push(cost);
        self.first_child.push(NONE);
        self.next_sibling.push(NONE);
        self.link(v, parent);
    }

    /// Adds the next point outside the tree: no parent, an infinite cost (BIT*'s samples).
    pub(crate) fn push_detached(&mut self) {
        self.cost.push(f64::INFINITY);
        self.first_child.push(NONE);
        self.next_sibling.push(NONE);
    }

    /// Puts the detached point `v` in the tree below `parent`, at cost `cost`.
    pub(crate) fn attach(&mut self, v: u32, parent: u32, cost: f64) {
        self.cost[v as usize] = cost;
        self.link(v, parent);
    }

    /// Cuts from the tree every vertex `keep` refuses, with its whole subtree (the root is
    /// kept): their costs become infinite and their links go. Returns the vertices cut.
    pub(crate) fn prune(&mut self, mut keep: impl FnMut(u32) -> bool) -> Vec<u32> {
        let mut stack = std::mem::take(&mut self.stack);
        stack.clear();
        stack.push(0);
        let mut cut = Vec::new();
        while let Some(u) = stack.pop() {
            let (mut child, mut kept_before) = (self.first_child[u as usize], NONE);
            while child != NONE {
                let after = self.next_sibling[child as usize];
                if keep(child) {
                    stack.push(child);
                    kept_before = child;
                } else {
                    match kept_before {
                        NONE => self.first_child[u as usize] = after,
                        k => self.next_sibling[k as usize] = after,
                    }
                    cut.push(child);
                }
                child = after;
            }
        }
        let mut i = 0;
        while let Some(&v) = cut.get(i) {
            let mut child = self.first_child[v as usize];
            while child != NONE {
                cut.push(child);
                child = self.next_sibling[child as usize];
            }
            i += 1;
        }
        for &v in &cut {
            self.cost[v as usize] = f64::INFINITY;
            self.first_child[v as usize] = NONE;
            self.next_sibling[v as usize] = NONE;
        }
        self.stack = stack;
        cut
    }

    fn link(&mut self, v: u32, parent: u32) {
        self.next_sibling[v as usize] = self.first_child[parent as usize];
        self.first_child[parent as usize] = v;
    }

    fn unlink(&mut self, v: u32, parent: u32) {
        let after = self.next_sibling[v as usize];
        if self.first_child[parent as usize] == v {
            self.first_child[parent as usize] = after;
            return;
        }
        let mut at = self.first_child[parent as usize];
        while self.next_sibling[at as usize] != v {
            at = self.next_sibling[at as usize];
        }
        self.next_sibling[at as usize] = after;
    }

    /// Moves `v` under `new_parent` at cost `cost`, lowering its subtree's costs by as much;
    /// `lowered` sees each vertex whose cost fell.
    pub(crate) fn reparent(
        &mut self,
        (v, old_parent, new_parent): (u32, u32, u32),
        cost: f64,
        mut lowered: impl FnMut(u32, f64),
    ) {
        self.unlink(v, old_parent);
        self.link(v, new_parent);
        let drop = self.cost[v as usize] - cost;
        self.stack.clear();
        self.stack.push(v);
        while let Some(u) = self.stack.pop() {
            self.cost[u as usize] -= drop;
            lowered(u, self.cost[u as usize]);
            let mut child = self.first_child[u as usize];
            while child != NONE {
                self.stack.push(child);
                child = self.next_sibling[child as usize];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tree 0 → 1 → 2 → 3 and 0 → 4, with 5 detached: cutting 1 takes 2 and 3 with it,
    /// leaves 4 and 5 alone; a later rewiring of 4 under the root still walks its subtree.
    #[test]
    fn pruning_cuts_whole_subtrees() {
        let mut costs = Costs::new(8);
        costs.push(0, 1.0);
        costs.push(1, 2.0);
        costs.push(2, 3.0);
        costs.push(0, 1.5);
        costs.push_detached();
        costs.attach(5, 4, 2.5);
        let mut cut = costs.prune(|v| v != 1);
        cut.sort_unstable();
        assert_eq!(cut, [1, 2, 3]);
        assert_eq!(
            costs.cost,
            [0.0, f64::INFINITY, f64::INFINITY, f64::INFINITY, 1.5, 2.5]
        );
        let mut lowered = Vec::new();
        costs.reparent((4, 0, 0), 1.0, |v, c| lowered.push((v, c)));
        assert_eq!(lowered, [(4, 1.0), (5, 2.0)]);
    }
}
