//! A cost ordered totally, for a planner's priority queues.
//!
//! Design choice: `f64::total_cmp` gives costs a total order (every cost a planner queues is
//! finite or infinite, never NaN, so it is the numeric order), and wrapping it once here saves
//! each planner its own `Ord` impl.

use std::cmp::Ordering;

/// A cost in a heap: ordered by [`f64::total_cmp`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cost(pub f64);

impl Eq for Cost {}

impl PartialOrd for Cost {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Cost {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn costs_sort_numerically_with_infinity_last() {
        let mut costs = [Cost(2.5), Cost(f64::INFINITY), Cost(-1.0), Cost(0.0)];
        costs.sort();
        assert_eq!(costs.map(|c| c.0), [-1.0, 0.0, 2.5, f64::INFINITY]);
    }
}
