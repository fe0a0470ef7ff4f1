//! Running moments of a metric over trials, and the two-sample check that a reproduced mean
//! agrees with a published one.
//!
//! Design choice: Welford's update, so a mean and standard deviation over millions of trials
//! need no stored values and lose no precision to cancellation.

/// Count, mean and sum of squared deviations of the values seen so far.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Moments {
    n: u64,
    mean: f64,
    m2: f64,
}

/// A published mean with its own sampling error and printed precision.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    /// The published mean.
    pub mean: f64,
    /// Its standard error (its sd over the square root of its number of runs).
    pub standard_error: f64,
    /// Half a unit of its last printed digit (0.05 for a value printed as 38.5).
    pub half_digit: f64,
}

impl Moments {
    /// Adds one value.
    pub fn push(&mut self, x: f64) {
        self.n += 1;
        let delta = x - self.mean;
        self.mean += delta / self.n as f64;
        self.m2 += delta * (x - self.mean);
    }

    /// Number of values.
    pub fn count(&self) -> u64 {
        self.n
    }

    /// Arithmetic mean (NaN when empty).
    pub fn mean(&self) -> f64 {
        if self.n == 0 { f64::NAN } else { self.mean }
    }

    /// Sample standard deviation, with n − 1 (NaN below two values).
    pub fn sd(&self) -> f64 {
        if self.n < 2 {
            f64::NAN
        } else {
            (self.m2 / (self.n - 1) as f64).sqrt()
        }
    }

    /// Standard error of the mean.
    pub fn standard_error(&self) -> f64 {
        self.sd() / (self.n as f64).sqrt()
    }

    /// The largest difference from `reference` that a two-sided two-sample z test at critical
    /// value `z` accepts: `z · √(se² + se_ref²) + half_digit`.
    pub fn agreement_bound(&self, reference: &Reference, z: f64) -> f64 {
        z * (self.standard_error().powi(2) + reference.standard_error.powi(2)).sqrt()
            + reference.half_digit
    }

    /// `Ok` when the mean agrees with `reference` at critical value `z`, else a message with
    /// both means and the bound.
    pub fn check_agrees(&self, what: &str, reference: &Reference, z: f64) -> Result<(), String> {
        let bound = self.agreement_bound(reference, z);
        let diff = (self.mean() - reference.mean).abs();
        if diff <= bound {
            Ok(())
        } else {
            Err(format!(
                "{what}: mean {:.4} (se {:.4}, n {}) vs reference {} (se {}): |difference| \
                    {diff:.4} > bound {bound:.4}",
                self.mean(),
                self.standard_error(),
                self.n,
                reference.mean,
                reference.standard_error
            ))
        }
    }
}

/// The two-sided 99.9 % critical value of the standard normal distribution.
pub const Z_999: f64 = 3.2905;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moments_of_a_small_sample() {
        // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sum of squared deviations 32, sample sd √(32/7).
        let mut m = Moments::default();
        [2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]
            .iter()
            .for_each(|&x| m.push(x));
        assert_eq!(m.count(), 8);
        assert_eq!(m.mean(), 5.0);
        assert!((m.sd() - (32.0f64 / 7.0).sqrt()).abs() < 1e-12);
        assert!(Moments::default().mean().is_nan());
    }

    #[test]
    fn agreement_bound_combines_both_errors() {
        let mut m = Moments::default();
        for x in [9.0, 11.0, 9.0, 11.0] {
            m.push(x);
        }
        // sd = √(4/3), se = sd / 2 = √(1/3); with a reference se of √(2/3): √1 = 1.
        let r = Reference {
            mean: 12.5,
            standard_error: (2.0f64 / 3.0).sqrt(),
            half_digit: 0.5,
        };
        assert!((m.agreement_bound(&r, 2.0) - 2.5).abs() < 1e-12);
        assert!(m.check_agrees("x", &r, 2.0).is_ok());
        assert!(
            m.check_agrees("x", &Reference { mean: 12.6, ..r }, 2.0)
                .is_err()
        );
    }
}
