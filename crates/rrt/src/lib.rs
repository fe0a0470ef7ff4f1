//! RRT, the rapidly-exploring random tree, and its family:
//!
//! - [`RrtCode`] (`rrt-code`): exactly what the paper's original RRT script does, defects included.
//! - [`Rrt`] (`rrt`): standard RRT with exact edge checks, a goal test and a budget.
//! - [`SteeredRrt`] (`rrt-dubins`): the same for a car-like vehicle, through a
//!   [`planner_core::Steering`].
//! - [`RrtConnect`] (`rrt-connect`, `rrt-connect-dubins`): two trees that grow toward each other.
//! - [`RrtStar`] (`rrt-star`, `rrt-star-dubins`): RRT* with rewiring, improving its solution
//!   until its budget ends; [`InformedRrtStar`] (`informed-rrt-star`,
//!   `informed-rrt-star-dubins`) the same, sampling only where a shorter path can pass once it
//!   has one ([`informed`]).
//! - [`BitStar`] (`bit-star`): BIT*, batches of informed samples searched in order of the
//!   solutions their edges could give, each edge checked only when it is the most promising.
//! - [`RrtSpaceTime`] (`rrt-st`): RRT over (x, y, t) among moving obstacles.
//!
//! `rrt-code` and `rrt` grow a tree from the start: draw a sample (the goal itself with
//! probability `goal_bias`, else uniform over the bounds, x then y), find the nearest vertex,
//! [`steer`] from it toward the sample by at most `step`, and add the new point if it passes the
//! collision test. They keep their own straight-line arithmetic (interpolation), which the
//! paper's committed results were produced with. The others do the same through a
//! [`planner_core::Steering`] (a point robot's segments or a car's Dubins curves) on the tree of
//! the `steered` module, whose nearest vertex is exact under the steering's distance.

mod bit;
mod code;
mod connect;
mod costs;
mod fair;
pub mod informed;
mod spacetime;
mod star;
mod steered;
mod steered_rrt;
mod tree;

pub use bit::BitStar;
pub use code::RrtCode;
pub use connect::RrtConnect;
pub use fair::Rrt;
pub use spacetime::RrtSpaceTime;
pub use star::{Informed, InformedRrtStar, RrtStar, Sampling, Uniform};
pub use steered_rrt::SteeredRrt;

use planner_core::DVec2;

/// The share of the map's longest side a step of `"auto"` is, for every fair planner of the
/// family: OMPL's default range (0.2 of the space's maximum extent), taken of the longest side.
pub const STEP_SHARE: f64 = 0.2;

/// The point at most `step` from `from` toward `toward`: `toward` itself when it is closer than
/// `step`, else the point `step` along the segment.
pub fn steer(from: DVec2, toward: DVec2, step: f64) -> DVec2 {
    let delta = toward - from;
    let d = delta.length();
    if d < step {
        toward
    } else {
        from + delta * (step / d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steer_cases() {
        // Far sample: a 0.5 step along (3, 4)/5.
        assert_eq!(
            steer(DVec2::new(1.0, 1.0), DVec2::new(4.0, 5.0), 0.5),
            DVec2::new(1.3, 1.4)
        );
        // Near sample: the sample itself.
        assert_eq!(
            steer(DVec2::new(1.0, 1.0), DVec2::new(1.2, 1.0), 0.5),
            DVec2::new(1.2, 1.0)
        );
        // Exactly one step away: the original code's test is `d < step`, so it steps, landing on
        // the sample up to rounding.
        let p = steer(DVec2::new(0.0, 0.0), DVec2::new(0.3, 0.4), 0.5);
        assert!((p - DVec2::new(0.3, 0.4)).length() < 1e-15);
        // Coincident points.
        assert_eq!(steer(DVec2::ONE, DVec2::ONE, 0.5), DVec2::ONE);
    }
}
