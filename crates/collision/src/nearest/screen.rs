//! Exact nearest and radius queries over a small point set, screened in single precision.
//!
//! Design choice: a plain scan is the fastest search while a tree is small, and its cost is the
//! arithmetic on every point. In `f32` a 128-bit vector holds four distances instead of two, so
//! the screen computes every squared distance in `f32`, from copies of the points kept column by
//! column relative to an origin, and proves which points it cannot rule out: the `f32` squared
//! distance of a point is within [`Screen::tolerance`] of the exact one. Only those few (almost
//! always one) are measured again in `f64`, so every answer is the exact scan's, ties to the
//! smaller index included.
//!
//! The bound: let u = 2⁻²⁴ be `f32`'s unit roundoff and S the points' largest |coordinate − origin|
//! plus the query's two |coordinate − origin| (their sum bounds their larger, and is cheaper, and
//! a NaN passes through it). Rounding the offsets to `f32` errs by at most u·S each, their
//! difference by u·2S more, so a computed dx is within δ = 2.01·u·S of the exact one. Squaring and
//! adding, |dx̃² − dx²| ≤ δ(|dx̃| + |dx|) ≤ 4.05·u·S² per axis, and the two products and the sum
//! round by at most 4.09·u·S², so in all the `f32` squared distance is within 12.2·u·S² < 2⁻²⁰S²
//! of the exact one. The screen allows twice that, 2⁻¹⁹S², and never less than 2⁻¹⁰⁰ (what
//! underflow can cost); past S = 10¹⁵ the squares could overflow, and the exact scan is used.

use glam::{DVec2, Vec4};

/// Up to this many points nearest and radius queries scan them all: cheaper than walking rings
/// of mostly empty cells while a tree is small (measured: 55 against 80 µs for RRT on
/// forest-12), and than filing the points in cells at all (for radius queries, which read only
/// the cells the disk spans: 66.6 against 71.5 µs for RRT* to its first solution there).
pub(super) const LINEAR_LIMIT: usize = 256;

/// Points per block of the screen: two vectors of four on the baseline x86-64 target, so that the
/// running minima form two independent chains.
const LANES: usize = 8;

/// No point: the index a query returns when there is none (and, in the grid, the end of a
/// cell's list).
pub(super) const NONE: u32 = u32::MAX;

/// Below this many points the exact scan alone is faster.
const SCREEN_FROM: usize = 64;

/// Past this S (the bound on the offsets above) the screen is not used.
const LARGEST_REACH: f64 = 1e15;

/// `f32` copies of the points, column by column, relative to an origin.
#[derive(Clone, Debug)]
pub(super) struct Screen {
    origin: DVec2,
    /// The points' offsets from `origin` in `f32`, padded with infinities to whole blocks of
    /// [`LANES`]; a padding offset's squared distance is infinite, so it is never a candidate.
    xs: Vec<f32>,
    ys: Vec<f32>,
    /// How many points the columns hold (before the padding).
    len: usize,
    /// The largest |offset| of any point, on either axis.
    reach: f64,
    /// Each point's `f32` squared distance from the last query screened.
    squared: Vec<f32>,
    /// That query and how many points there were, while `squared` holds its distances.
    screened: Option<(DVec2, usize)>,
}

impl Screen {
    /// An empty screen with offsets taken from `origin`. It allocates nothing until first used.
    pub(super) fn new(origin: DVec2) -> Self {
        Self {
            origin,
            xs: Vec::new(),
            ys: Vec::new(),
            len: 0,
            reach: 0.0,
            squared: Vec::new(),
            screened: None,
        }
    }

    /// Copies the points of `points` past the ones already screened (the screen's points are
    /// always the first of the caller's): a tree that stays small never pays for the columns.
    #[inline]
    fn catch_up(&mut self, points: &[DVec2]) {
        if self.len == points.len() {
            return;
        }
        if points.len() > self.xs.len() {
            // Room for as many points as the grid scans, so the columns are allocated once;
            // entries past `len` stay infinite.
            let room = points.len().next_multiple_of(LANES).max(LINEAR_LIMIT);
            self.xs.resize(room, f32::INFINITY);
            self.ys.resize(room, f32::INFINITY);
            self.squared.resize(room, 0.0);
        }
        for (i, p) in points.iter().enumerate().skip(self.len) {
            let offset = *p - self.origin;
            self.xs[i] = offset.x as f32;
            self.ys[i] = offset.y as f32;
            self.reach = self.reach.max(offset.x.abs()).max(offset.y.abs());
        }
        self.len = points.len();
    }

    /// How far an `f32` squared distance from `q` can be from the exact one (module docs), or
    /// `None` when the offsets are too large for the screen (or `q` is not finite).
    fn tolerance(&self, q: DVec2) -> Option<f64> {
        let offset = q - self.origin;
        // The query's two offsets summed: at least their larger, and NaN passes through.
        let s = self.reach + offset.x.abs() + offset.y.abs();
        (s < LARGEST_REACH).then(|| (s * s * 2f64.powi(-19)).max(2f64.powi(-100)))
    }

    /// Writes every point's `f32` squared distance from `q` to `squared` and returns the smallest
    /// and the second smallest of them (equal on a tie; infinite when missing).
    ///
    /// Each lane of the two vectors keeps its best and its runner-up, bounded by the larger of
    /// each distance and the lane's best before it; lanes merge as the smaller best and the
    /// smallest of both runners-up and the larger best. Nothing here is NaN, the query being
    /// finite, so the vector minima's NaN rules do not matter.
    #[inline]
    fn screen(&mut self, q: DVec2) -> (f32, f32) {
        let offset = q - self.origin;
        let (qx, qy) = (Vec4::splat(offset.x as f32), Vec4::splat(offset.y as f32));
        let mut best = [Vec4::INFINITY; 2];
        let mut second = [Vec4::INFINITY; 2];
        self.screened = Some((q, self.len));
        let end = self.len.next_multiple_of(LANES);
        let blocks = self.xs[..end]
            .chunks_exact(LANES)
            .zip(self.ys[..end].chunks_exact(LANES))
            .zip(self.squared[..end].chunks_exact_mut(LANES));
        for ((xs, ys), out) in blocks {
            for half in 0..2 {
                let part = 4 * half..4 * half + 4;
                let dx = Vec4::from_slice(&xs[part.clone()]) - qx;
                let dy = Vec4::from_slice(&ys[part.clone()]) - qy;
                let d = dx * dx + dy * dy;
                d.write_to_slice(&mut out[part]);
                second[half] = d.max(best[half]).min(second[half]);
                best[half] = d.min(best[half]);
            }
        }
        let runner_up = second[0].min(second[1]).min(best[0].max(best[1]));
        let best = best[0].min(best[1]);
        let (best, runner_up) = (best.to_array(), runner_up.to_array());
        let (mut smallest, mut second) = (best[0], runner_up[0]);
        for lane in 1..4 {
            second = less(less(second, runner_up[lane]), more(smallest, best[lane]));
            smallest = less(smallest, best[lane]);
        }
        (smallest, second)
    }

    /// The nearest of `points` (the exact coordinates of the screened points) to `q` as
    /// (squared distance, index), ties to the earliest, and a lower bound on every other point's
    /// squared distance: the exact runner-up's, or less by at most twice the tolerance.
    /// `NONE` and infinities when there are no points.
    #[inline]
    pub(super) fn nearest(&mut self, points: &[DVec2], q: DVec2) -> (f64, u32, f64) {
        self.catch_up(points);
        let Some(tolerance) = self.tolerance(q) else {
            return exact_nearest(points, q);
        };
        let (smallest, runner_up) = self.screen(q);
        if smallest == f32::INFINITY {
            return (f64::INFINITY, NONE, f64::INFINITY);
        }
        // Every point is within `tolerance` of its screened distance, so none screened beyond
        // `limit` can be as near as the one screened nearest.
        let limit = f64::from(smallest) + 2.0 * tolerance;
        let squared = &self.squared[..self.len.next_multiple_of(LANES)];
        if f64::from(runner_up) > limit {
            // One candidate: the first screened at the smallest.
            let at = first_equal(squared, smallest);
            let clearance = (f64::from(runner_up) - tolerance).max(0.0);
            return ((points[at] - q).length_squared(), at as u32, clearance);
        }
        // Several: measure each exactly; those left out are all beyond `limit - tolerance`.
        let (mut best, mut at, mut second) = (f64::INFINITY, NONE, limit - tolerance);
        for_each_below(squared, self.len, limit, |i| {
            let d = (points[i] - q).length_squared();
            if d < best {
                second = second.min(best);
                (best, at) = (d, i as u32);
            } else {
                second = second.min(d);
            }
        });
        (best, at, second)
    }

    /// [`Self::nearest`] without the bound on the others, as (squared distance, index).
    #[inline]
    pub(super) fn nearest_alone(&mut self, points: &[DVec2], q: DVec2) -> (f64, u32) {
        if points.len() < SCREEN_FROM {
            return exact_nearest_alone(points, q);
        }
        let (d2, i, _) = self.nearest(points, q);
        (d2, i)
    }

    /// Visits, in index order, every one of `points` (the exact coordinates of the screened
    /// points) within squared distance `r2` of `q`, with its squared distance.
    pub(super) fn within(
        &mut self,
        points: &[DVec2],
        q: DVec2,
        r2: f64,
        mut visit: impl FnMut(u32, f64),
    ) {
        self.catch_up(points);
        let offer = |i: usize| {
            let d = (points[i] - q).length_squared();
            if d <= r2 {
                visit(i as u32, d);
            }
        };
        match self.tolerance(q) {
            Some(tolerance) => {
                self.screen(q);
                let end = self.len.next_multiple_of(LANES);
                for_each_below(
                    &self.squared[..end],
                    self.len,
                    widened(r2) + tolerance,
                    offer,
                );
            }
            None => (0..points.len()).for_each(offer),
        }
    }

    /// [`Self::within`] for the disk of radius `r` (the radius itself, where `within` takes its
    /// square) around `p`, knowing that the last query screened was at `q`: while the points
    /// are unchanged since, its distances say which points can lie in the disk
    /// (|v − q| ≤ |v − p| + |p − q|), and only those are measured again. Otherwise a fresh
    /// [`Self::within`].
    pub(super) fn within_after(
        &mut self,
        points: &[DVec2],
        q: DVec2,
        p: DVec2,
        r: f64,
        mut visit: impl FnMut(u32, f64),
    ) {
        let r2 = r * r;
        if self.screened != Some((q, points.len())) {
            return self.within(points, p, r2, visit);
        }
        let Some(tolerance) = self.tolerance(q) else {
            return self.within(points, p, r2, visit);
        };
        // A point the exact test keeps is at most r (to rounding) from p, so at most
        // r + |p − q| from q; widened for the rounding of both. (Often p is q itself.)
        let apart = if p == q { 0.0 } else { (p - q).length() };
        let reach = widened(widened(r) + apart);
        let end = self.len.next_multiple_of(LANES);
        for_each_below(
            &self.squared[..end],
            self.len,
            widened(reach * reach) + tolerance,
            |i| {
                let d = (points[i] - p).length_squared();
                if d <= r2 {
                    visit(i as u32, d);
                }
            },
        );
    }
}

/// `x` enlarged by a relative 2⁻⁴⁰, far more than the few roundings of an `f64` it covers.
#[inline]
fn widened(x: f64) -> f64 {
    x * (1.0 + 2f64.powi(-40))
}

/// Calls `f` with the index of every one of the first `len` entries of `squared` (whole blocks
/// of [`LANES`], each compared at once) at most `limit`, in order.
#[inline]
fn for_each_below(squared: &[f32], len: usize, limit: f64, mut f: impl FnMut(usize)) {
    // Rounded up, so every `f32` at most `limit` passes (an infinite limit lets everything pass).
    let limit = Vec4::splat((limit as f32).next_up());
    for (k, block) in squared.chunks_exact(LANES).enumerate() {
        let mut hits = Vec4::from_slice(&block[..4]).cmple(limit).bitmask()
            | Vec4::from_slice(&block[4..]).cmple(limit).bitmask() << 4;
        // Past `len`, the padding: left out even where an infinite limit would let it pass.
        let left = len - k * LANES;
        if left < LANES {
            hits &= (1 << left) - 1;
        }
        while hits != 0 {
            f(k * LANES + hits.trailing_zeros() as usize);
            hits &= hits - 1;
        }
    }
}

/// The index of the first entry of `squared` equal to `value` (which must occur), a block of
/// [`LANES`] compared at once; `squared` is whole blocks (its padding is infinite, and `value`
/// finite).
#[inline]
fn first_equal(squared: &[f32], value: f32) -> usize {
    let value = Vec4::splat(value);
    for (k, block) in squared.chunks_exact(LANES).enumerate() {
        let hits = Vec4::from_slice(&block[..4]).cmpeq(value).bitmask()
            | Vec4::from_slice(&block[4..]).cmpeq(value).bitmask() << 4;
        if hits != 0 {
            return k * LANES + hits.trailing_zeros() as usize;
        }
    }
    0
}

/// The nearest of `points` to `q` in `f64` as (squared distance, index), for sets too small to
/// be worth screening: in two interleaved chains (even and odd indices), so that no point waits
/// on the comparison before it. Strict `<` in index order keeps each chain's earliest of equals,
/// and the chains merge by distance, then index.
#[inline]
fn exact_nearest_alone(points: &[DVec2], q: DVec2) -> (f64, u32) {
    let offer = |best: &mut (f64, u32), p: DVec2, i: usize| {
        let d = (p - q).length_squared();
        if d < best.0 {
            *best = (d, i as u32);
        }
    };
    let (mut even, mut odd) = ((f64::INFINITY, NONE), (f64::INFINITY, NONE));
    let pairs = points.chunks_exact(2);
    let rest = pairs.remainder();
    for (k, pair) in pairs.enumerate() {
        offer(&mut even, pair[0], 2 * k);
        offer(&mut odd, pair[1], 2 * k + 1);
    }
    // An odd count leaves the last point, at an even index, offered after every other one.
    if let [last] = rest {
        offer(&mut even, *last, points.len() - 1);
    }
    if odd.0 < even.0 || (odd.0 == even.0 && odd.1 < even.1) {
        odd
    } else {
        even
    }
}

/// The nearest of `points` to `q` in `f64` throughout, as [`Screen::nearest`] gives it (the
/// runner-up's squared distance exactly), for offsets too large to screen.
fn exact_nearest(points: &[DVec2], q: DVec2) -> (f64, u32, f64) {
    let (mut best, mut at, mut second) = (f64::INFINITY, NONE, f64::INFINITY);
    for (i, p) in points.iter().enumerate() {
        let d = (*p - q).length_squared();
        if d < best {
            second = best;
            (best, at) = (d, i as u32);
        } else if d < second {
            second = d;
        }
    }
    (best, at, second)
}

/// The smaller of two `f32` as a select (no NaN occurs where it is used).
#[inline(always)]
fn less(a: f32, b: f32) -> f32 {
    if a < b { a } else { b }
}

/// The larger of two `f32` as a select.
#[inline(always)]
fn more(a: f32, b: f32) -> f32 {
    if a > b { a } else { b }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The exact scan's answers: the nearest (squared distance, index, earliest of equals), the
    /// runner-up's squared distance, and the indices within squared distance `r2` of `p`.
    fn brute(points: &[DVec2], q: DVec2) -> (f64, u32, f64) {
        let mut all: Vec<(f64, u32)> = (0..points.len() as u32)
            .map(|i| ((points[i as usize] - q).length_squared(), i))
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let first = all.first().copied().unwrap_or((f64::INFINITY, NONE));
        (first.0, first.1, all.get(1).map_or(f64::INFINITY, |c| c.0))
    }

    fn brute_within(points: &[DVec2], p: DVec2, r2: f64) -> Vec<(u32, f64)> {
        (0..points.len() as u32)
            .map(|i| (i, (points[i as usize] - p).length_squared()))
            .filter(|&(_, d)| d <= r2)
            .collect()
    }

    /// Checks every query of a screen over `points` at `q` (a nearest query, then radius
    /// queries at `q` and beside it, fresh and after the nearest) against the exact scan.
    fn check(points: &[DVec2], q: DVec2, r: f64, beside: DVec2) {
        let r2 = r * r;
        let mut screen = Screen::new(DVec2::new(0.5, -0.25));
        let (d, at, runner_up) = brute(points, q);
        let (got_d, got_at, clearance) = screen.nearest(points, q);
        assert_eq!(
            (got_d.to_bits(), got_at),
            (d.to_bits(), at),
            "nearest to {q}"
        );
        if let Some(tolerance) = screen.tolerance(q) {
            assert!(
                clearance <= runner_up && clearance >= runner_up - 2.0 * tolerance,
                "clearance {clearance}, runner-up {runner_up}, tolerance {tolerance}"
            );
        } else {
            assert_eq!(clearance.to_bits(), runner_up.to_bits());
        }
        for p in [beside, q] {
            let want = brute_within(points, p, r2);
            let mut found = Vec::new();
            screen.within_after(points, q, p, r, |i, d| found.push((i, d)));
            assert_eq!(found, want, "after the nearest to {q}, within {r2} of {p}");
            found.clear();
            screen.within(points, p, r2, |i, d| found.push((i, d)));
            assert_eq!(found, want, "within {r2} of {p}");
        }
    }

    /// Points whose distances from the query differ far below what `f32` resolves: on circles
    /// around it, moved radially by multiples of 10⁻⁹ and some repeated exactly, so the screen
    /// cannot tell them apart and the exact measure must decide; at scales from 10⁻³⁰ (where
    /// `f32` underflows) through 10⁶ from the origin, to 10¹⁶ (past the screen, exact scan).
    #[test]
    fn agrees_with_the_exact_scan_where_f32_cannot_tell() {
        let mut rng = ChaCha8Rng::seed_from_u64(17);
        for scale in [1e-30, 1e-22, 1e-20, 1e-3, 1.0, 100.0, 1e6, 1e16] {
            for count in [0, 1, 2, 7, 8, 9, 64, 200] {
                let centre =
                    DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)) * scale;
                let radius = scale * rng.random_range(0.01..0.5);
                let mut points: Vec<DVec2> = (0..count)
                    .map(|_| {
                        let angle: f64 = rng.random_range(0.0..std::f64::consts::TAU);
                        let nudge = 1.0 + 1e-9 * f64::from(rng.random_range(-3..=3));
                        centre + DVec2::from_angle(angle) * radius * nudge
                    })
                    .collect();
                for k in 0..count / 4 {
                    points[count - 1 - k] = points[k];
                }
                let beside = centre + DVec2::new(radius * 0.3, 0.0);
                for r in [
                    0.0,
                    radius * 0.999_999_999,
                    radius,
                    2.0 * radius,
                    // Every point, and none of the padding.
                    f64::INFINITY,
                ] {
                    check(&points, centre, r, beside);
                }
                // Anywhere about, and far away.
                let q = centre
                    + DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)) * scale;
                check(&points, q, radius, beside);
                check(&points, q + DVec2::splat(1e9 * scale), radius, beside);
            }
        }
    }

    /// Where `f32` squares fall below its normal range, they round to multiples of 2⁻¹⁴⁹ and can
    /// swap two points' order: here a (x = y = 3.13·10⁻²³) is nearer the origin than b
    /// (x = 4.5·10⁻²³), yet each square of a rounds up to 2⁻¹⁴⁹ and b's down to it, so a's
    /// screened distance is twice b's. The tolerance's floor keeps both candidates.
    #[test]
    fn underflow_does_not_hide_the_nearest() {
        let points = [DVec2::new(4.5e-23, 0.0), DVec2::splat(3.13e-23)];
        let mut screen = Screen::new(DVec2::ZERO);
        let (d, at, _) = brute(&points, DVec2::ZERO);
        assert_eq!(at, 1, "a is the nearer");
        let (got_d, got_at, _) = screen.nearest(&points, DVec2::ZERO);
        assert_eq!((got_d.to_bits(), got_at), (d.to_bits(), at));
    }

    /// A query that is not finite finds nothing, as the exact scan does.
    #[test]
    fn a_query_not_finite_finds_nothing() {
        let points = [DVec2::new(1.0, 2.0), DVec2::new(-3.0, 0.5)];
        let mut screen = Screen::new(DVec2::ZERO);
        for q in [
            DVec2::NAN,
            DVec2::INFINITY,
            DVec2::new(0.0, f64::NEG_INFINITY),
        ] {
            assert_eq!(screen.nearest(&points, q).1, NONE);
            let mut found = 0;
            screen.within(&points, q, 4.0, |_, _| found += 1);
            assert_eq!(found, 0);
        }
    }
}
