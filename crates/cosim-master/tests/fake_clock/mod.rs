//! A fake [`Clock`] for the pacing tests: time moves only when the code sleeps or spins on it,
//! or when the test advances it.
#![allow(dead_code)]

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use cosim_master::Clock;

/// A clock that only moves when slept on (by the asked duration plus `oversleep`), spun on
/// (by `spin_tick`) or advanced by the test (the computation of a step).
pub struct FakeClock {
    pub now: Duration,
    pub oversleep: Duration,
    pub spin_tick: Duration,
    pub sleeps: Vec<Duration>,
    pub spins: u64,
    /// How far each call of `now` moves the clock: the computation between two readings.
    pub now_cost: Duration,
    /// Sets this flag once the clock reaches the instant.
    pub cancel_at: Option<(Duration, Arc<AtomicBool>)>,
}

impl FakeClock {
    pub fn new() -> Self {
        FakeClock {
            now: Duration::ZERO,
            oversleep: Duration::ZERO,
            spin_tick: Duration::from_micros(10),
            sleeps: Vec::new(),
            spins: 0,
            now_cost: Duration::ZERO,
            cancel_at: None,
        }
    }

    pub fn advance(&mut self, by: Duration) {
        self.now += by;
        if let Some((at, flag)) = &self.cancel_at
            && self.now >= *at
        {
            flag.store(true, Ordering::Release);
        }
    }
}

impl Clock for FakeClock {
    fn now(&mut self) -> Duration {
        self.advance(self.now_cost);
        self.now
    }

    fn sleep(&mut self, duration: Duration) {
        self.sleeps.push(duration);
        self.advance(duration + self.oversleep);
    }

    fn spin(&mut self) {
        self.spins += 1;
        self.advance(self.spin_tick);
    }
}
