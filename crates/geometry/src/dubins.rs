//! Dubins paths: the shortest curves between two poses for a vehicle that only drives forward and
//! turns no tighter than a radius ρ (Dubins 1957).
//!
//! Every shortest path is one of six words of at most three pieces: LSL, LSR, RSL, RSR, RLR, LRL
//! (L and R arcs of radius ρ, S a straight run). [`candidates`] computes all six in closed form
//! (the normalised formulas of Shkel and Lumelsky 2001, as in Walker's `dubins.c`): the poses are
//! moved so the start sits at the origin and the goal on the +x axis at distance d/ρ, and each
//! word's three lengths follow from the headings α and β relative to that axis. [`shortest`]
//! keeps the shortest; ties go to the earlier word in that order. Cost: two sines and cosines, a
//! few square roots and, on random poses, two or three arctangents for the curve, fewer than
//! one for the distance alone; no iteration, no allocation.
//!
//! Robustness where rounding bites, each case tested:
//! - headings anywhere (negative, beyond 2π) are reduced first;
//! - an outer arc whose angle rounds to just below a full turn is taken as no turn at all
//!   ([`crate::arc::wrap_angle`]), so exact quarter and half circles never become loops;
//! - a squared straight length or an arc cosine rounded a hair past its domain is clamped onto it
//!   (the tangent cases where two words meet);
//! - there, the square root magnifies rounding to about 1e-8 in the arcs: an outer arc within a
//!   millionth of a radian of a full turn is taken as none, and circles that coincide (a straight
//!   run below 1e-9 ρ) are left at once, so a pose on a shortest path, which is where words meet,
//!   never gets a spurious loop (a test steps along shortest paths);
//! - coincident poses give the empty path, not a full circle.
//!
//! Speed: α and β are used only through their sines and cosines (see `Setup`), the headings'
//! own sines and cosines can come prepared ([`distance_oriented`], [`shortest_oriented`]), and
//! the shortest word is found by branch and bound over cheap lower bounds, so the words that
//! cannot win cost no arctangent. The distance, which a nearest-vertex search asks for far
//! more often than a curve, goes further: LSL's and RSR's outer arcs add up to the heading
//! change or a full turn more, which signs of cross products decide (arc by arc where rounding
//! could), LSR and RSL are pruned by the quarter turn their first arc lies in (signs again)
//! before their arctangent, and no three-arc word is tried beyond 6.5 radii; on random poses
//! that leaves two thirds of an arctangent a query (0.66, against 2.14 before). The sines,
//! cosines and arctangents are [`crate::trig`]'s.

use std::f64::consts::TAU;

use crate::arc::wrap_angle;
use crate::curve::{Curve, Motion, Oriented, Piece, State};
use crate::trig;

/// The six Dubins words, in the order ties are broken.
pub const WORDS: [[Motion; 3]; 6] = {
    use Motion::{Left as L, Right as R, Straight as S};
    [
        [L, S, L],
        [L, S, R],
        [R, S, L],
        [R, S, R],
        [R, L, R],
        [L, R, L],
    ]
};

/// How far past its domain a rounded quantity may be and still be taken as on its edge.
const DOMAIN_SLACK: f64 = 1e-10;

/// How close to a full turn an outer arc may come and still be taken as no turn at all. Where
/// two words meet (a straight run of nearly zero length) the square root magnifies rounding in
/// the run to about 1e-8 in the arcs, enough to turn an arc of zero into a spurious full loop;
/// no shortest path turns a full loop less a millionth of a radian.
const LOOP_SLACK: f64 = 1e-6;

/// A straight run below this (in units of ρ) joins circles that coincide: their tangent's
/// direction is rounding alone, so the run is taken to leave at once.
const COINCIDENT_RUN: f64 = 1e-9;

/// An outer arc in [0, 2π), a spurious near-full loop taken as none ([`LOOP_SLACK`]).
fn outer(angle: f64) -> f64 {
    let arc = wrap_angle(angle);
    if arc > TAU - LOOP_SLACK { 0.0 } else { arc }
}

/// How far from its heading a tangent must point, and a heading change from no turn, for
/// [`Setup::outer_arcs_in_all`] to tell the arcs apart by signs alone (and how far from a full
/// turn [`Setup::first_arc_bound`] wants a first arc before trusting its last quarter): far
/// above the rounding in those directions (about 1e-8 rad where it is worst) and above
/// [`LOOP_SLACK`], so no arc it adds up could have been snapped; rare enough on random poses
/// (about 1e-4 of them) that the arc-by-arc way costs nothing on average.
const CLEAR_ANGLE: f64 = 1e-4;

/// How long a straight run must be, relative to 1 + d, for its direction to be known well
/// enough for [`Setup::outer_arcs_in_all`].
const CLEAR_RUN: f64 = 1e-6;

/// Beyond this distance (in units of ρ) neither three-arc word exists: the arc cosine of their
/// middle arc, (6 − d² + 2cos(α − β) ± 2d(sin α − sin β))/8, is at most (8 + 4d − d²)/8, below
/// −1 by far more than [`DOMAIN_SLACK`] once d passes 2 + √20 ≈ 6.47.
const CCC_REACH: f64 = 6.5;

/// How much a word's lower bound is lowered before it is compared with the best length found, so
/// rounding in the exact lengths can never make a pruned word the true shortest.
const BOUND_SLACK: f64 = 1e-9;

/// The normalised problem of driving from `from` to `to` at radius `radius`: the goal on the +x
/// axis at distance `d` (in units of ρ), the headings α and β relative to that axis by their
/// sines and cosines, and `delta` = β − α in [0, 2π). α and β are never needed as angles: every
/// arc is found as the angle of a vector turned by one of them, one arctangent each, and the
/// other arc of an outer word follows from `delta`.
struct Setup {
    d: f64,
    sa: f64,
    ca: f64,
    sb: f64,
    cb: f64,
    delta: f64,
}

impl Setup {
    fn new(from: &Oriented, to: &Oriented, radius: f64) -> Self {
        let (s0, c0) = (from.direction().y, from.direction().x);
        let (s1, c1) = (to.direction().y, to.direction().x);
        let (from, to) = (from.state(), to.state());
        let delta_p = to.position - from.position;
        let length = delta_p.length();
        // The axis's direction; any will do for coincident positions.
        let (ux, uy) = if length == 0.0 {
            (1.0, 0.0)
        } else {
            (delta_p.x / length, delta_p.y / length)
        };
        Self {
            d: length / radius,
            sa: s0 * ux - c0 * uy,
            ca: c0 * ux + s0 * uy,
            sb: s1 * ux - c1 * uy,
            cb: c1 * ux + s1 * uy,
            delta: wrap_angle(to.heading - from.heading),
        }
    }

    /// LSR's (`k` = 1) or RSL's (2) first arc as a direction, given the word's straight run `p`:
    /// (sin, cos) times a positive factor of an angle θ, the arc LSR turns left being θ and the
    /// arc RSL turns right −θ, each wrapped into [0, 2π).
    fn first_arc_direction(&self, k: usize, p: f64) -> (f64, f64) {
        let (d, sa, ca, sb, cb) = (self.d, self.sa, self.ca, self.sb, self.cb);
        let (x, y) = if k == 1 {
            let (y, x) = (-ca - cb, d + sa + sb);
            (x * p - 2.0 * y, y * p + 2.0 * x)
        } else {
            let (y, x) = (ca + cb, d - sa - sb);
            (x * p + 2.0 * y, y * p - 2.0 * x)
        };
        self.turned_less_alpha(x, y)
    }

    /// A lower bound on LSR's (`k` = 1) or RSL's (2) length from the quarter turn its first arc
    /// t lies in, found from signs alone, without an arctangent: the outer arcs differ by
    /// `delta`, so t fixes both, and the word's length 2t − `way` + p (a full turn more if t
    /// falls short of `way`) is least at the start of that quarter. Where that cannot be told
    /// (t near no turn, where a near-full loop is snapped to none, or `way` inside the
    /// quarter), the bound is only the straight run.
    fn first_arc_bound(&self, k: usize, p: f64, way: f64) -> f64 {
        use std::f64::consts::{FRAC_PI_2, PI};
        let (sin, cos) = self.first_arc_direction(k, p);
        let (y, x) = (if k == 1 { sin } else { -sin }, cos);
        // The last quarter only when clear of a full turn (there t is snapped to none).
        let quarter = match (y >= 0.0, x >= 0.0) {
            (true, true) => 0.0,
            (true, false) => FRAC_PI_2,
            (false, false) => PI,
            (false, true) if -y > CLEAR_ANGLE * (x - y) => 3.0 * FRAC_PI_2,
            (false, true) => return p,
        };
        if quarter >= way {
            p + 2.0 * quarter - way
        } else if quarter + FRAC_PI_2 < way - LOOP_SLACK {
            p + 2.0 * quarter - way + TAU
        } else {
            p
        }
    }

    /// (x, y) turned by −α, as (y, x) for an arctangent.
    fn turned_less_alpha(&self, x: f64, y: f64) -> (f64, f64) {
        (y * self.ca - x * self.sa, x * self.ca + y * self.sa)
    }

    /// The angle of (x, y) less α, in (−π, π].
    fn less_alpha(&self, x: f64, y: f64) -> f64 {
        let (y, x) = self.turned_less_alpha(x, y);
        trig::atan2(y, x)
    }

    /// The angle of (x, y) plus α, in (−π, π].
    fn plus_alpha(&self, x: f64, y: f64) -> f64 {
        trig::atan2(y * self.ca + x * self.sa, x * self.ca - y * self.sa)
    }

    fn c_ab(&self) -> f64 {
        self.ca * self.cb + self.sa * self.sb
    }

    /// The straight run of word `k` (0-3, in units of ρ), or the middle arc of a three-arc word
    /// (4, 5), if the word connects the poses. Every word's length is at least this.
    fn middle(&self, k: usize) -> Option<f64> {
        let (d, sa, ca, sb, cb) = (self.d, self.sa, self.ca, self.sb, self.cb);
        let d2 = d * d;
        let root = |square: f64| (square > -DOMAIN_SLACK).then(|| square.max(0.0).sqrt());
        // The middle arc of a three-arc word turns between π and 2π; it is not wrapped, since a
        // full middle turn (when the poses nearly coincide) is what that word really is.
        let arc = |cosine: f64| {
            (cosine.abs() <= 1.0 + DOMAIN_SLACK).then(|| TAU - cosine.clamp(-1.0, 1.0).acos())
        };
        match k {
            // LSL and RSR always exist: their squared straight length is a sum of squares.
            0 => Some((d + sa - sb).hypot_fast(cb - ca)),
            1 => root(-2.0 + d2 + 2.0 * self.c_ab() + 2.0 * d * (sa + sb)),
            2 => root(-2.0 + d2 + 2.0 * self.c_ab() - 2.0 * d * (sa + sb)),
            3 => Some((d - sa + sb).hypot_fast(ca - cb)),
            4 => arc((6.0 - d2 + 2.0 * self.c_ab() + 2.0 * d * (sa - sb)) / 8.0),
            _ => arc((6.0 - d2 + 2.0 * self.c_ab() + 2.0 * d * (sb - sa)) / 8.0),
        }
    }

    /// The three normalised lengths of word `k` (arcs in radians, the straight run in units of
    /// ρ), `None` if it cannot connect the poses.
    fn word(&self, k: usize) -> Option<[f64; 3]> {
        self.middle(k).map(|p| self.word_with(k, p))
    }

    /// Word `k`'s lengths given its middle piece `p` ([`Self::middle`]).
    fn word_with(&self, k: usize, p: f64) -> [f64; 3] {
        let (d, sa, ca, sb, cb, delta) = (self.d, self.sa, self.ca, self.sb, self.cb, self.delta);
        match k {
            0 => {
                let t = if p < COINCIDENT_RUN {
                    0.0
                } else {
                    outer(self.less_alpha(d + sa - sb, cb - ca))
                };
                [t, p, outer(delta - t)]
            }
            1 => {
                let (sin, cos) = self.first_arc_direction(1, p);
                let t = outer(trig::atan2(sin, cos));
                [t, p, outer(t - delta)]
            }
            2 => {
                let (sin, cos) = self.first_arc_direction(2, p);
                let t = outer(-trig::atan2(sin, cos));
                [t, p, outer(delta + t)]
            }
            3 => {
                let t = if p < COINCIDENT_RUN {
                    0.0
                } else {
                    outer(-self.less_alpha(d - sa + sb, ca - cb))
                };
                [t, p, outer(-delta - t)]
            }
            4 => {
                let t = outer(p / 2.0 - self.less_alpha(d - sa + sb, ca - cb));
                [t, p, outer(p - delta - t)]
            }
            _ => {
                let t = outer(p / 2.0 - self.plus_alpha(d + sa - sb, ca - cb));
                [t, p, outer(p + delta - t)]
            }
        }
    }

    /// LSL's (`turn` = 1, `p` its straight run) or RSR's (`turn` = −1) two
    /// outer arcs in all, without an arctangent: they turn the heading change `way` (LSL's
    /// `delta`, RSR's the other way round) or, when the first arc t alone turns past it, a full
    /// turn more. Whether t > `way` follows from which half-turn from α each lies in, and within
    /// one half-turn from the sign of a cross product. `None` where rounding could decide it
    /// (the tangent within [`CLEAR_ANGLE`] of either heading, `way` within it of no turn, or the
    /// run too short for its direction to be known); the arcs are then computed one by one.
    fn outer_arcs_in_all(&self, turn: f64, p: f64, way: f64) -> Option<f64> {
        let (d, sa, ca, sb, cb) = (self.d, self.sa, self.ca, self.sb, self.cb);
        // The tangent v = (d ± (sin α − sin β), ±(cos β − cos α)) against the headings, its
        // products expanded: cos(α − β) − 1 and sin(α − β) are shared by both words.
        let (cos_less_one, sin_ab) = (self.c_ab() - 1.0, sa * cb - ca * sb);
        // Within CLEAR_ANGLE of a heading, the tangent's cosine with it exceeds this.
        let near = p * (1.0 - CLEAR_ANGLE * CLEAR_ANGLE / 2.0);
        let clear = p > CLEAR_RUN * (1.0 + d)
            && d * ca + turn * sin_ab < near
            && d * cb + turn * sin_ab < near
            && way > CLEAR_ANGLE
            && way < TAU - CLEAR_ANGLE;
        if !clear {
            return None;
        }
        // p·sin t and p·sin(way − t), t the first arc.
        let sin_t = cos_less_one - turn * d * sa;
        let sin_rest = cos_less_one + turn * d * sb;
        let (t_past_half, way_past_half) = (sin_t < 0.0, way >= std::f64::consts::PI);
        let t_past_way = if t_past_half == way_past_half {
            sin_rest < 0.0
        } else {
            t_past_half
        };
        Some(if t_past_way { way + TAU } else { way })
    }

    /// The length of the shortest word (in units of ρ): [`Self::shortest`]'s, with LSL's and
    /// RSR's outer arcs found in all ([`Self::outer_arcs_in_all`]) rather than one by one, so
    /// that only LSR, RSL and the three-arc words cost an arctangent, and only those whose
    /// bound does not rule them out. Equal to the sum of [`Self::shortest`]'s lengths but for
    /// rounding.
    fn shortest_length(&self) -> f64 {
        let outer_total = |k: usize, p: f64| {
            let l = self.word_with(k, p);
            l[0] + l[1] + l[2]
        };
        let (lsl, rsr) = (
            self.middle(0).expect("LSL always exists"),
            self.middle(3).expect("RSR always exists"),
        );
        let lsl_total = self
            .outer_arcs_in_all(1.0, lsl, self.delta)
            .map_or_else(|| outer_total(0, lsl), |arcs| lsl + arcs);
        let other_way = wrap_angle(-self.delta);
        let rsr_total = self
            .outer_arcs_in_all(-1.0, rsr, other_way)
            .map_or_else(|| outer_total(3, rsr), |arcs| rsr + arcs);
        let mut best = lsl_total.min(rsr_total);
        let least_way = (self.delta.min(other_way) - LOOP_SLACK).max(0.0);
        for k in [1, 2] {
            if let Some(p) = self
                .middle(k)
                .filter(|&p| p + least_way - BOUND_SLACK <= best)
                .filter(|&p| {
                    let way = if k == 1 { self.delta } else { other_way };
                    self.first_arc_bound(k, p, way) - BOUND_SLACK <= best
                })
            {
                best = best.min(outer_total(k, p));
            }
        }
        if self.d < CCC_REACH && std::f64::consts::PI - BOUND_SLACK <= best {
            for k in [4, 5] {
                if let Some(p) = self.middle(k).filter(|&p| p - BOUND_SLACK <= best) {
                    best = best.min(outer_total(k, p));
                }
            }
        }
        best
    }

    /// The shortest word: its index and lengths, the earlier word on a tie.
    ///
    /// Branch and bound: each word's length is at least its middle piece plus what its outer
    /// arcs must turn. LSL's outer arcs turn β − α in all (or a full turn more), RSR's α − β;
    /// those of LSR and RSL differ by β − α, so they add up to at least the smaller way round; a
    /// three-arc word's middle arc alone turns at least π. The two-arc-and-straight word with
    /// the least bound is computed first, and a word whose bound exceeds the best length found
    /// costs no arctangent (nor, for a three-arc word, its arc cosine).
    fn shortest(&self) -> (usize, [f64; 3]) {
        // The bounds allow for the outer arcs' snapping of near-full loops (`outer`).
        let (one_way, other_way) = (outer(self.delta), outer(-self.delta));
        let least_way = (self.delta.min(wrap_angle(-self.delta)) - LOOP_SLACK).max(0.0);
        let straight = [0, 1, 2, 3].map(|k| self.middle(k));
        let turns = [one_way, least_way, least_way, other_way];
        let bounds: [f64; 4] =
            std::array::from_fn(|k| straight[k].map_or(f64::INFINITY, |p| p + turns[k]));
        let first = (1..4).fold(0, |m, k| if bounds[k] < bounds[m] { k } else { m });
        let mut best = (f64::INFINITY, usize::MAX, [0.0; 3]);
        let consider = |k: usize, p: f64, best: &mut (f64, usize, [f64; 3])| {
            let l = self.word_with(k, p);
            let total = l[0] + l[1] + l[2];
            if total < best.0 || (total == best.0 && k < best.1) {
                *best = (total, k, l);
            }
        };
        // LSL and RSR exist for every pair of poses, so the first word always does.
        consider(
            first,
            straight[first].expect("the least bound is finite"),
            &mut best,
        );
        for k in (0..4).filter(|&k| k != first) {
            if let Some(p) = straight[k].filter(|_| bounds[k] - BOUND_SLACK <= best.0) {
                consider(k, p, &mut best);
            }
        }
        if self.d < CCC_REACH && std::f64::consts::PI - BOUND_SLACK <= best.0 {
            for k in [4, 5] {
                if let Some(p) = self.middle(k).filter(|&p| p - BOUND_SLACK <= best.0) {
                    consider(k, p, &mut best);
                }
            }
        }
        (best.1, best.2)
    }
}

/// `hypot` by its definition: the arguments here are small, so neither overflow nor underflow
/// needs the library's scaling.
trait HypotFast {
    fn hypot_fast(self, y: f64) -> f64;
}

impl HypotFast for f64 {
    fn hypot_fast(self, y: f64) -> f64 {
        (self * self + y * y).sqrt()
    }
}

/// Whether the poses coincide (same position, headings equal up to a full turn).
fn coincide(from: State, to: State) -> bool {
    from.position == to.position && wrap_angle(to.heading - from.heading) == 0.0
}

/// Every word's path from `from` to `to` at turning radius `radius` (positive), in the order of
/// [`WORDS`]; `None` for the words that cannot connect these poses.
pub fn candidates(from: State, to: State, radius: f64) -> [Option<Curve>; 6] {
    if coincide(from, to) {
        return WORDS.map(|word| Some(curve(from, radius, word, [0.0; 3])));
    }
    let from = Oriented::of(from.wrapped());
    let setup = Setup::new(&from, &Oriented::of(to), radius);
    let mut out = [None; 6];
    for (k, (slot, word)) in out.iter_mut().zip(WORDS).enumerate() {
        *slot = setup
            .word(k)
            .map(|l| Curve::from_oriented(from, radius, &pieces(radius, word, l)));
    }
    out
}

/// The index and normalised lengths of the shortest word, all zero for coincident poses.
fn shortest_word(from: &Oriented, to: &Oriented, radius: f64) -> (usize, [f64; 3]) {
    if coincide(from.state(), to.state()) {
        (0, [0.0; 3])
    } else {
        Setup::new(from, to, radius).shortest()
    }
}

/// The curve of `word` with normalised lengths `l`.
fn curve(from: State, radius: f64, word: [Motion; 3], l: [f64; 3]) -> Curve {
    Curve::new(from, radius, &pieces(radius, word, l))
}

fn pieces(radius: f64, word: [Motion; 3], l: [f64; 3]) -> [Piece; 3] {
    [0, 1, 2].map(|k| Piece {
        motion: word[k],
        length: l[k] * radius,
    })
}

/// The shortest path from `from` to `to` at turning radius `radius` (positive): the shortest of
/// [`candidates`], the earlier word on a tie, found without computing the words that cannot win.
pub fn shortest(from: State, to: State, radius: f64) -> Curve {
    shortest_oriented(&Oriented::of(from.wrapped()), &Oriented::of(to), radius)
}

/// [`shortest`] from states whose headings' sines and cosines are at hand; `from`'s heading in
/// [0, 2π).
pub fn shortest_oriented(from: &Oriented, to: &Oriented, radius: f64) -> Curve {
    let (k, l) = shortest_word(from, to, radius);
    Curve::from_oriented(*from, radius, &pieces(radius, WORDS[k], l))
}

/// The length of the shortest path from `from` to `to`: the Dubins distance. Not symmetric:
/// driving back from `to` to `from` may be longer or shorter.
pub fn distance(from: State, to: State, radius: f64) -> f64 {
    distance_oriented(&Oriented::of(from), &Oriented::of(to), radius)
}

/// [`distance`] of states whose headings' sines and cosines are at hand, bit for bit.
pub fn distance_oriented(from: &Oriented, to: &Oriented, radius: f64) -> f64 {
    if coincide(from.state(), to.state()) {
        0.0
    } else {
        Setup::new(from, to, radius).shortest_length() * radius
    }
}
