//! Dubins paths: the shortest curves between two poses for a vehicle that only drives forward and
//! turns no tighter than a radius ρ (Dubins 1957).
//!
//! Every shortest path is one of six words of at most three pieces: LSL, LSR, RSL, RSR, RLR, LRL
//! (L and R arcs of radius ρ, S a straight run). [`candidates`] computes all six in closed form
//! (the normalised formulas of Shkel and Lumelsky 2001, as in Walker's `dubins.c`): the poses are
//! moved so the start sits at the origin and the goal on the +x axis at distance d/ρ, and each
//! word's three lengths follow from the headings α and β relative to that axis. [`shortest`]
//! keeps the shortest; ties go to the earlier word in that order. Cost: a handful of sines,
//! arctangents and square roots, no iteration, no allocation.
//!
//! Robustness where rounding bites, each case tested:
//! - headings anywhere (negative, beyond 2π) are reduced first;
//! - an outer arc whose angle rounds to just below a full turn is taken as no turn at all
//!   ([`crate::arc::wrap_angle`]), so exact quarter and half circles never become loops;
//! - a squared straight length or an arc cosine rounded a hair past its domain is clamped onto it
//!   (the tangent cases where two words meet);
//! - coincident poses give the empty path, not a full circle.

use std::f64::consts::TAU;

use crate::arc::wrap_angle;
use crate::curve::{Curve, Motion, Piece, State};

/// The six Dubins words, in the order ties are broken.
pub const WORDS: [[Motion; 3]; 6] = {
    use Motion::{Left as L, Right as R, Straight as S};
    [[L, S, L], [L, S, R], [R, S, L], [R, S, R], [R, L, R], [L, R, L]]
};

/// How far past its domain a rounded quantity may be and still be taken as on its edge.
const DOMAIN_SLACK: f64 = 1e-10;

/// The three normalised lengths of every word that connects the poses (arcs in radians, the
/// straight run in units of ρ), in the order of [`WORDS`]; `None` for a word that cannot. With
/// `prune`, a word is also `None` when a cheap lower bound of its length (its middle piece)
/// already exceeds the shortest word found so far: it cannot be the shortest, and its
/// arctangents are not computed. LSL and RSR, which always exist, come first for that reason.
fn normalised(alpha: f64, beta: f64, d: f64, prune: bool) -> [Option<[f64; 3]>; 6] {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let c_ab = ca * cb + sa * sb;
    let d2 = d * d;
    let root = |square: f64| (square > -DOMAIN_SLACK).then(|| square.max(0.0).sqrt());
    // LSL and RSR always exist: their squared straight length is a sum of squares, so it is
    // computed as one (no rounding below zero).
    let lsl = {
        let (x, y) = (d + sa - sb, cb - ca);
        let turn = y.atan2(x);
        [
            wrap_angle(turn - alpha),
            (x * x + y * y).sqrt(),
            wrap_angle(beta - turn),
        ]
    };
    let rsr = {
        let (x, y) = (d - sa + sb, ca - cb);
        let turn = y.atan2(x);
        [
            wrap_angle(alpha - turn),
            (x * x + y * y).sqrt(),
            wrap_angle(turn - beta),
        ]
    };
    let total = |l: &[f64; 3]| l[0] + l[1] + l[2];
    let mut best = if prune {
        total(&lsl).min(total(&rsr))
    } else {
        f64::INFINITY
    };
    let note = |best: &mut f64, l: &Option<[f64; 3]>| {
        if let Some(l) = l {
            *best = best.min(total(l));
        }
    };
    // For LSR and RSL, the difference of the two arctangents is taken as one: the angle of one
    // vector less that of another is the angle of the first turned back by the second.
    let lsr = root(-2.0 + d2 + 2.0 * c_ab + 2.0 * d * (sa + sb))
        .filter(|&p| p <= best)
        .map(|p| {
            let (y, x) = (-ca - cb, d + sa + sb);
            let turn = (y * p + 2.0 * x).atan2(x * p - 2.0 * y);
            [wrap_angle(turn - alpha), p, wrap_angle(turn - beta)]
        });
    note(&mut best, &lsr);
    let rsl = root(-2.0 + d2 + 2.0 * c_ab - 2.0 * d * (sa + sb))
        .filter(|&p| p <= best)
        .map(|p| {
            let (y, x) = (ca + cb, d - sa - sb);
            let turn = (y * p - 2.0 * x).atan2(x * p + 2.0 * y);
            [wrap_angle(alpha - turn), p, wrap_angle(beta - turn)]
        });
    note(&mut best, &rsl);
    // The middle arc of a three-arc word turns between π and 2π; it is not wrapped, since a
    // full middle turn (when the poses nearly coincide) is what that word really is.
    let middle =
        |cosine: f64| (cosine.abs() <= 1.0 + DOMAIN_SLACK).then(|| TAU - cosine.clamp(-1.0, 1.0).acos());
    let rlr = middle((6.0 - d2 + 2.0 * c_ab + 2.0 * d * (sa - sb)) / 8.0)
        .filter(|&p| p <= best)
        .map(|p| {
            let phi = (ca - cb).atan2(d - sa + sb);
            let t = wrap_angle(alpha - phi + p / 2.0);
            [t, p, wrap_angle(alpha - beta - t + p)]
        });
    note(&mut best, &rlr);
    let lrl = middle((6.0 - d2 + 2.0 * c_ab + 2.0 * d * (sb - sa)) / 8.0)
        .filter(|&p| p <= best)
        .map(|p| {
            let phi = (ca - cb).atan2(d + sa - sb);
            let t = wrap_angle(-alpha - phi + p / 2.0);
            [t, p, wrap_angle(beta - alpha - t + p)]
        });
    note(&mut best, &lrl);
    [Some(lsl), lsr, rsl, Some(rsr), rlr, lrl]
}

/// The normalised problem of driving from `from` to `to` at radius `radius`: (α, β, d).
fn normalise(from: State, to: State, radius: f64) -> (f64, f64, f64) {
    let delta = to.position - from.position;
    let axis = if delta == glam::DVec2::ZERO {
        0.0
    } else {
        delta.y.atan2(delta.x)
    };
    (
        wrap_angle(from.heading - axis),
        wrap_angle(to.heading - axis),
        delta.length() / radius,
    )
}

/// Whether the poses coincide (same position, headings equal up to a full turn).
fn coincide(from: State, to: State) -> bool {
    from.position == to.position && wrap_angle(to.heading - from.heading) == 0.0
}

/// Every word's path from `from` to `to` at turning radius `radius` (positive), in the order of
/// [`WORDS`]; `None` for the words that cannot connect these poses.
pub fn candidates(from: State, to: State, radius: f64) -> [Option<Curve>; 6] {
    let lengths = lengths(from, to, radius, false);
    let mut out = [None; 6];
    for ((slot, word), lengths) in out.iter_mut().zip(WORDS).zip(lengths) {
        *slot = lengths.map(|l| curve(from, radius, word, l));
    }
    out
}

/// The normalised lengths of the words from `from` to `to` ([`normalised`]), all zero for
/// coincident poses.
fn lengths(from: State, to: State, radius: f64, prune: bool) -> [Option<[f64; 3]>; 6] {
    if coincide(from, to) {
        [Some([0.0; 3]); 6]
    } else {
        let (alpha, beta, d) = normalise(from, to, radius);
        normalised(alpha, beta, d, prune)
    }
}

/// The curve of `word` with normalised lengths `l`.
fn curve(from: State, radius: f64, word: [Motion; 3], l: [f64; 3]) -> Curve {
    let pieces = [0, 1, 2].map(|k| Piece {
        motion: word[k],
        length: l[k] * radius,
    });
    Curve::new(from, radius, &pieces)
}

/// The shortest path from `from` to `to` at turning radius `radius` (positive): the shortest of
/// [`candidates`], the earlier word on a tie, found without computing the words that cannot win.
pub fn shortest(from: State, to: State, radius: f64) -> Curve {
    let mut best: Option<(f64, usize, [f64; 3])> = None;
    for (k, l) in lengths(from, to, radius, true).into_iter().enumerate() {
        if let Some(l) = l {
            let total = l[0] + l[1] + l[2];
            if best.is_none_or(|(b, ..)| total < b) {
                best = Some((total, k, l));
            }
        }
    }
    // LSL and RSR exist for every pair of poses, so there is always a best.
    let (_, k, l) = best.expect("LSL and RSR always connect");
    curve(from, radius, WORDS[k], l)
}

/// The length of the shortest path from `from` to `to`: the Dubins distance. Not symmetric:
/// driving back from `to` to `from` may be longer or shorter.
pub fn distance(from: State, to: State, radius: f64) -> f64 {
    lengths(from, to, radius, true)
        .into_iter()
        .flatten()
        .map(|[t, p, q]| t + p + q)
        .fold(f64::INFINITY, f64::min)
        * radius
}
