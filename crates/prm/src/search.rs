//! A* shortest path over an undirected roadmap given as adjacency lists.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use planner_core::DVec2;

/// A heap entry ordered by smallest estimated total cost, ties by smallest vertex index, so the
/// search is deterministic.
#[derive(PartialEq)]
struct Entry {
    estimate: f64,
    vertex: u32,
}

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .estimate
            .total_cmp(&self.estimate)
            .then_with(|| other.vertex.cmp(&self.vertex))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// The shortest path (by Euclidean edge length) from `start` to `goal` as vertex indices, or
/// `None` when they are not connected. `neighbours(v)` lists `v`'s neighbours; self-loops and
/// repeated edges are harmless.
///
/// A* with the straight-line distance to the goal as heuristic, which is admissible and
/// consistent for Euclidean edge costs, so the first time the goal is settled its cost is optimal.
/// O((V + E) log V).
pub fn shortest_path<'a>(
    points: &[DVec2],
    neighbours: impl Fn(usize) -> &'a [u32],
    start: u32,
    goal: u32,
) -> Option<Vec<u32>> {
    let target = points[goal as usize];
    shortest_path_by(
        points.len(),
        |v, edge| {
            for &u in neighbours(v) {
                edge(u, (points[u as usize] - points[v]).length());
            }
        },
        |u| (points[u as usize] - target).length(),
        start,
        goal,
    )
}

/// The cheapest path from `start` to `goal` over `n` vertices whose directed edges out of `v`
/// `edges(v, visit)` reports as `visit(to, cost)` (non-negative costs), with `estimate(u)` a lower
/// bound of the cost from `u` to the goal (A*; zero everywhere is Dijkstra). Ties go to the
/// smaller vertex index, so the search is deterministic.
pub fn shortest_path_by(
    n: usize,
    edges: impl Fn(usize, &mut dyn FnMut(u32, f64)),
    estimate: impl Fn(u32) -> f64,
    start: u32,
    goal: u32,
) -> Option<Vec<u32>> {
    let mut cost = vec![f64::INFINITY; n];
    let mut parent = vec![u32::MAX; n];
    let mut settled = vec![false; n];
    let mut heap = BinaryHeap::new();
    cost[start as usize] = 0.0;
    heap.push(Entry {
        estimate: estimate(start),
        vertex: start,
    });
    while let Some(Entry { vertex, .. }) = heap.pop() {
        let v = vertex as usize;
        if settled[v] {
            continue;
        }
        settled[v] = true;
        if vertex == goal {
            let mut path = vec![goal];
            while *path.last().unwrap() != start {
                path.push(parent[*path.last().unwrap() as usize]);
            }
            path.reverse();
            return Some(path);
        }
        edges(v, &mut |u, length| {
            let c = cost[v] + length;
            if c < cost[u as usize] {
                cost[u as usize] = c;
                parent[u as usize] = vertex;
                heap.push(Entry {
                    estimate: c + estimate(u),
                    vertex: u,
                });
            }
        });
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_shorter_of_two_routes() {
        // 0 → 1 → 3 costs 2 + 2 = 4; 0 → 2 → 3 costs √2 + √2 ≈ 2.83.
        let points = [
            DVec2::new(0.0, 0.0),
            DVec2::new(0.0, 2.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(2.0, 2.0),
        ];
        let adjacency = [vec![1, 2], vec![0, 3], vec![0, 3], vec![1, 2]];
        assert_eq!(
            shortest_path(&points, |v| &adjacency[v], 0, 3),
            Some(vec![0, 2, 3])
        );
    }

    #[test]
    fn disconnected_and_trivial_queries() {
        let points = [DVec2::ZERO, DVec2::ONE, DVec2::new(5.0, 5.0)];
        let adjacency = [vec![0, 1], vec![0], vec![2]];
        assert_eq!(shortest_path(&points, |v| &adjacency[v], 0, 2), None);
        assert_eq!(
            shortest_path(&points, |v| &adjacency[v], 0, 0),
            Some(vec![0])
        );
    }
}
