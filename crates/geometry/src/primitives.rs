//! Plane geometry on `glam::DVec2`: poses and axis-aligned boxes.
//!
//! Design choice: these are data with their measures (a box's size, whether it holds a point,
//! the box around points); the planners' segment tests are `collision::segments`', the judge's
//! its own, so neither can borrow the other's.

use glam::DVec2;

/// A position with an optional heading (radians, counter-clockwise from the +x axis).
///
/// Point robots ignore the heading; curvature-constrained planners require it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Position in world units.
    pub position: DVec2,
    /// Heading in radians, if the pose has one.
    pub heading: Option<f64>,
}

impl Pose {
    /// A pose without heading.
    pub const fn point(position: DVec2) -> Self {
        Self {
            position,
            heading: None,
        }
    }

    /// A pose with a heading in radians.
    pub const fn with_heading(position: DVec2, heading: f64) -> Self {
        Self {
            position,
            heading: Some(heading),
        }
    }
}

/// A closed axis-aligned box `[min.x, max.x] × [min.y, max.y]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// Lower-left corner.
    pub min: DVec2,
    /// Upper-right corner.
    pub max: DVec2,
}

impl Aabb {
    /// The box with the given corners; callers guarantee `min <= max` component-wise.
    pub const fn new(min: DVec2, max: DVec2) -> Self {
        Self { min, max }
    }

    /// The smallest box holding every point (an empty slice gives an inverted, empty box).
    pub fn around(points: &[DVec2]) -> Self {
        points.iter().fold(
            Self::new(DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |b, &p| Self::new(b.min.min(p), b.max.max(p)),
        )
    }

    /// Whether the closed box holds `p` (points on its edges included).
    pub fn contains(&self, p: DVec2) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }

    /// Whether two closed boxes share at least one point.
    pub fn overlaps(&self, other: &Aabb) -> bool {
        self.min.x <= other.max.x
            && other.min.x <= self.max.x
            && self.min.y <= other.max.y
            && other.min.y <= self.max.y
    }

    /// The smallest box holding both boxes.
    pub fn union(&self, other: &Aabb) -> Self {
        Self::new(self.min.min(other.min), self.max.max(other.max))
    }

    /// Width and height.
    pub fn size(&self) -> DVec2 {
        self.max - self.min
    }

    /// Centre point.
    pub fn center(&self) -> DVec2 {
        (self.min + self.max) * 0.5
    }

    /// The four corners, counter-clockwise from `min`.
    pub fn corners(&self) -> [DVec2; 4] {
        [
            self.min,
            DVec2::new(self.max.x, self.min.y),
            self.max,
            DVec2::new(self.min.x, self.max.y),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    #[test]
    fn aabb_around_points() {
        let b = Aabb::around(&[v(1.0, 5.0), v(-2.0, 3.0), v(0.0, 7.0)]);
        assert_eq!(b, Aabb::new(v(-2.0, 3.0), v(1.0, 7.0)));
        assert!(b.overlaps(&Aabb::new(v(1.0, 7.0), v(2.0, 8.0))));
        assert!(!b.overlaps(&Aabb::new(v(1.1, 7.0), v(2.0, 8.0))));
    }
}
