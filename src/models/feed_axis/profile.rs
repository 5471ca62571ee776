//! The built-in move generator: a trapezoidal velocity profile (constant
//! acceleration, cruise at the feed rate, constant deceleration) from the
//! initial position to the target, the classic NC point-to-point move.

use serde::{Deserialize, Serialize};

/// One reference sample: position [m], velocity [m/s], acceleration [m/s²].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    pub x: f64,
    pub v: f64,
    pub a: f64,
}

/// A trapezoidal (or, for a short move, triangular) move.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trapezoid {
    /// Start and end position [m], start time [s].
    pub x_start: f64,
    pub x_target: f64,
    pub t_start: f64,
    /// +1 or −1: the direction of the move (0 for no move).
    pub dir: f64,
    /// Peak speed reached [m/s]: the feed rate, or √(d·a) if the move is too
    /// short to reach it (triangle).
    pub v_peak: f64,
    pub accel: f64,
    /// Duration of the acceleration (= deceleration) phase, v_peak/a [s].
    pub t_acc: f64,
    /// Duration of the cruise phase (d − v_peak²/a)/v_peak [s].
    pub t_cruise: f64,
}

impl Trapezoid {
    /// The move from `x_start` to `x_target` starting at `t_start`, with the
    /// cruise speed `feed_rate` > 0 and acceleration `accel` > 0.
    pub fn new(x_start: f64, x_target: f64, t_start: f64, feed_rate: f64, accel: f64) -> Self {
        let d = (x_target - x_start).abs();
        let dir = if d > 0.0 {
            (x_target - x_start).signum()
        } else {
            0.0
        };
        // a trapezoid needs d ≥ v²/a (accelerate to v and brake again)
        let v_peak = feed_rate.min((d * accel).sqrt());
        let (t_acc, t_cruise) = if v_peak > 0.0 {
            (
                v_peak / accel,
                (d - v_peak * v_peak / accel).max(0.0) / v_peak,
            )
        } else {
            (0.0, 0.0)
        };
        Trapezoid {
            x_start,
            x_target,
            t_start,
            dir,
            v_peak,
            accel,
            t_acc,
            t_cruise,
        }
    }

    /// Length of the move |x_target − x_start| [m].
    pub fn distance(&self) -> f64 {
        (self.x_target - self.x_start).abs()
    }

    /// Time the reference arrives at the target [s].
    pub fn t_end(&self) -> f64 {
        self.t_start + 2.0 * self.t_acc + self.t_cruise
    }

    /// The reference at time `t`: at rest at x_start before t_start, then
    /// s(τ) = a·τ²/2 (accelerating), v·(τ − t_a/2) (cruise), and the mirror
    /// image while braking; at rest at the target after t_end.
    pub fn sample(&self, t: f64) -> Sample {
        let (ta, tc, a, v) = (self.t_acc, self.t_cruise, self.accel, self.v_peak);
        let tau = t - self.t_start;
        let d = self.distance();
        if self.dir != 0.0 && tau >= 2.0 * ta + tc {
            return Sample {
                x: self.x_target,
                v: 0.0,
                a: 0.0,
            };
        }
        let (s, ds, dds) = if self.dir == 0.0 || tau <= 0.0 {
            (0.0, 0.0, 0.0)
        } else if tau < ta {
            (0.5 * a * tau * tau, a * tau, a)
        } else if tau < ta + tc {
            (v * (tau - 0.5 * ta), v, 0.0)
        } else {
            let r = 2.0 * ta + tc - tau;
            (d - 0.5 * a * r * r, a * r, -a)
        };
        Sample {
            x: self.x_start + self.dir * s,
            v: self.dir * ds,
            a: self.dir * dds,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_is_continuous_and_lands_on_the_target() {
        for (x0, x1, v, a) in [
            (0.25, 0.30, 0.01, 0.1),
            (0.30, 0.10, 0.05, 0.2),
            (0.0, 1e-4, 0.01, 0.1),
        ] {
            let m = Trapezoid::new(x0, x1, 0.5, v, a);
            assert!((m.v_peak * (m.t_acc + m.t_cruise) - m.distance()).abs() < 1e-15);
            let end = m.sample(m.t_end() + 1.0);
            assert_eq!((end.x, end.v), (x1, 0.0));
            assert_eq!(m.sample(0.0).x, x0);
            let n = 20_000;
            let mut prev = m.sample(0.5);
            for k in 1..=n {
                let t = 0.5 + m.t_end() * k as f64 / n as f64;
                let s = m.sample(t);
                let dt = m.t_end() / n as f64;
                assert!((s.x - prev.x).abs() <= m.v_peak * dt * (1.0 + 1e-9));
                assert!((s.v - prev.v).abs() <= a * dt * (1.0 + 1e-9));
                assert!(s.v.abs() <= v * (1.0 + 1e-12));
                prev = s;
            }
        }
    }
}
