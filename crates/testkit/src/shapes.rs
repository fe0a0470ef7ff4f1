//! Small obstacles whose tangents, corners and edges are exact in `f64`, for the unit tests of
//! both sets of collision predicates (the planners' and the judge's).

use geometry::{DVec2, Obstacle, Polygon};

/// The point (x, y).
pub fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

/// The closed unit disk about the origin.
pub fn unit_circle() -> Obstacle {
    Obstacle::circle(v(0.0, 0.0), 1.0)
}

/// The closed square [0, 1]².
pub fn unit_square() -> Obstacle {
    Obstacle::rect(v(0.0, 0.0), v(1.0, 1.0))
}

/// A non-convex "L", clockwise, with a reflex corner at (1, 1): [0, 2] × [0, 1] and
/// [0, 1] × [1, 2].
pub fn ell() -> Obstacle {
    let points = vec![
        v(0.0, 0.0),
        v(0.0, 2.0),
        v(1.0, 2.0),
        v(1.0, 1.0),
        v(2.0, 1.0),
        v(2.0, 0.0),
    ];
    Obstacle::Polygon(Polygon::new(points).expect("the L is a simple polygon"))
}
