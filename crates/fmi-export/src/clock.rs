//! The FMU's own time: drift-free, and the tolerance against the importer's time.
//!
//! Time is the start time plus the sum of the step sizes, summed with Neumaier's compensated
//! summation (Neumaier 1974, an improved Kahan summation): the running sum and the lost
//! low-order part are kept apart, so that after n steps the time is the correctly rounded
//! value of start + sum(h_i), not n roundings away from it. 10^7 steps of 1e-3 s end within
//! an ulp of 10^4 s.
//!
//! fmi2DoStep compares the importer's `currentCommunicationPoint` with this time (spec 4.2.2:
//! the communication point must be the end of the previous step). Importers compute their
//! time in floating point too, some as t0 + n*h, some by adding the steps naively; the
//! tolerance accepts both, and stays small against the step:
//!
//! `tolerance = min(REL_STEP * h + (ULPS + n / 2) * ulp(t), MAX_REL_STEP * h)`
//!
//! where n is the number of steps taken and ulp(t) the spacing of doubles at the larger of
//! the two times: n / 2 ulps is the worst-case drift of a naive sum of n steps.

use serde::{Deserialize, Serialize};

/// Relative part of the tolerance, against the step size: 1e-6 h.
pub const REL_STEP: f64 = 1e-6;
/// Ulps of the time always accepted (rounding of t0 + n*h and of the importer's additions).
pub const ULPS: f64 = 8.0;
/// The tolerance never exceeds this fraction of the step, however long the run: a naive sum
/// of 10^7 steps of 1 ms is 1.6e-3 h off, an importer's bug (a step too many or too few,
/// half a step) is 0.5 h or more.
pub const MAX_REL_STEP: f64 = 1e-2;

/// The spacing of doubles at `x` (the unit in the last place), for finite `x`.
pub fn ulp(x: f64) -> f64 {
    let x = x.abs();
    if x == 0.0 {
        return f64::from_bits(1); // smallest subnormal
    }
    if !x.is_finite() {
        return f64::NAN;
    }
    let next = f64::from_bits(x.to_bits() + 1);
    next - x
}

/// The FMU's time: start time plus a compensated sum of step sizes, and the step count.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Clock {
    /// The running sum, start time included, s.
    sum: f64,
    /// The low-order part the running sum lost, s (Neumaier's compensation term).
    compensation: f64,
    /// Steps taken since initialization.
    steps: u64,
}

impl Clock {
    pub fn new(start_time: f64) -> Self {
        Clock { sum: start_time, compensation: 0.0, steps: 0 }
    }

    /// The current time, s.
    #[inline]
    pub fn time(&self) -> f64 {
        self.sum + self.compensation
    }

    /// Steps taken since initialization (the index of the next step).
    #[inline]
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Moves the time on by one step of `step_size` s.
    #[inline]
    pub fn advance(&mut self, step_size: f64) {
        let sum = self.sum + step_size;
        // Neumaier: whichever operand is smaller lost its low-order bits.
        if self.sum.abs() >= step_size.abs() {
            self.compensation += (self.sum - sum) + step_size;
        } else {
            self.compensation += (step_size - sum) + self.sum;
        }
        self.sum = sum;
        self.steps += 1;
    }

    /// How far the importer's time `other` may be from this one for a step of `step_size`.
    #[inline]
    pub fn tolerance(&self, other: f64, step_size: f64) -> f64 {
        let scale = ulp(self.time().abs().max(other.abs()));
        let allowed = REL_STEP * step_size + (ULPS + self.steps as f64 / 2.0) * scale;
        allowed.min(MAX_REL_STEP * step_size)
    }

    /// Whether the importer's time `other` is this time, within [`Clock::tolerance`].
    #[inline]
    pub fn matches(&self, other: f64, step_size: f64) -> bool {
        // The tolerance is not negative: the same time matches without it.
        let difference = (other - self.time()).abs();
        difference == 0.0 || difference <= self.tolerance(other, step_size)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fixed-point scale for exact sums of the doubles used here: 2^90 (every test value is a
    /// multiple of 2^-90, and sums stay below 2^127 / 2^90).
    const SCALE: f64 = (1u128 << 90) as f64;

    /// The exact sum of `count` copies of each of `values`, correctly rounded to a double.
    fn exact_sum(start: f64, values: &[f64], count: u64) -> f64 {
        let fixed = |x: f64| {
            let scaled = x * SCALE; // exact: multiplying by a power of two
            assert_eq!(scaled.fract(), 0.0, "{x} is not a multiple of 2^-90");
            scaled as i128
        };
        let per_round: i128 = values.iter().map(|&x| fixed(x)).sum();
        let total = fixed(start) + per_round * count as i128;
        (total as f64) / SCALE // int-to-float rounds to nearest; the division is exact
    }

    #[test]
    fn ulp_of_one_is_machine_epsilon() {
        assert_eq!(ulp(1.0), f64::EPSILON);
        assert_eq!(ulp(-2.0), 2.0 * f64::EPSILON);
    }

    #[test]
    fn ten_million_millisecond_steps_do_not_drift() {
        let step = 1e-3;
        let n: u64 = 10_000_000;
        let mut clock = Clock::new(0.0);
        let mut naive = 0.0_f64;
        for _ in 0..n {
            clock.advance(step);
            naive += step;
        }
        // The exact sum of n copies of the double nearest 1e-3 is 1e4 + 2.1e-13, which rounds
        // to 1e4 (ulp(1e4) = 1.8e-12).
        let exact = exact_sum(0.0, &[step], n);
        assert_eq!(exact, 1e4);
        assert!(
            (clock.time() - exact).abs() <= 2.0 * ulp(exact),
            "compensated time {} drifted from {exact}",
            clock.time()
        );
        assert_eq!(clock.steps(), n);
        // The naive sum does drift (by far more than a few ulps): the test can fail.
        assert!((naive - exact).abs() > 100.0 * ulp(exact));
        // And the importer that sums naively is still accepted, within a small part of h.
        assert!(clock.matches(naive, step));
        assert!(clock.tolerance(naive, step) <= MAX_REL_STEP * step);
    }

    #[test]
    fn start_time_is_kept_exactly() {
        let mut clock = Clock::new(100.0);
        for _ in 0..1000 {
            clock.advance(0.1);
        }
        let exact = exact_sum(100.0, &[0.1], 1000);
        assert!((clock.time() - exact).abs() <= ulp(exact));
    }

    #[test]
    fn tolerance_is_small_against_the_step() {
        let clock = Clock::new(0.0);
        let step = 0.01;
        assert!(clock.matches(1e-9, step)); // 1e-9 < 1e-6 * 0.01 = 1e-8
        assert!(!clock.matches(1e-7, step));
        assert!(!clock.matches(step / 2.0, step));
    }

    #[test]
    fn variable_step_sizes_sum_exactly() {
        let mut clock = Clock::new(0.0);
        let steps = [0.1, 0.2, 0.3, 1e-9, 0.7];
        for _ in 0..100_000 {
            for h in steps {
                clock.advance(h);
            }
        }
        let exact = exact_sum(0.0, &steps, 100_000);
        assert!((clock.time() - exact).abs() <= ulp(exact));
    }
}
