//! Sine tests through the FMI ABI: drive one input, fit the response of the
//! outputs at the drive frequency by least squares.

use crate::host::{Fmu, Param};
use std::f64::consts::PI;

/// A phase in degrees continued from the previous one of a sequence (no
/// jump of more than 180° between neighbours); `prev` is then this one.
/// The one unwrapping of the scenarios and the reports.
pub fn unwrap_deg(prev: &mut Option<f64>, mut a: f64) -> f64 {
    if let Some(p) = *prev {
        while a - p > 180.0 {
            a -= 360.0;
        }
        while a - p < -180.0 {
            a += 360.0;
        }
    }
    *prev = Some(a);
    a
}

/// A complex number (amplitude and phase of a fitted sine).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct C {
    pub re: f64,
    pub im: f64,
}

impl C {
    pub fn new(re: f64, im: f64) -> C {
        C { re, im }
    }
    pub fn abs(self) -> f64 {
        self.re.hypot(self.im)
    }
    pub fn arg_deg(self) -> f64 {
        self.im.atan2(self.re).to_degrees()
    }
    pub fn db(self) -> f64 {
        20.0 * self.abs().log10()
    }
    pub fn mul(self, o: C) -> C {
        C::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    pub fn div(self, o: C) -> C {
        let d = o.re * o.re + o.im * o.im;
        C::new(
            (self.re * o.re + self.im * o.im) / d,
            (self.im * o.re - self.re * o.im) / d,
        )
    }
}

/// Drive `input` = bias + amp·sin(2πft) (sampled mid-step, held over it) and
/// return the phasor of each output relative to the input, after the first half.
pub fn sine_response(
    fmu: &Fmu,
    params: &[(&str, Param)],
    input: &str,
    bias: f64,
    amp: f64,
    f: f64,
    outputs: &[&str],
) -> Result<Vec<C>, String> {
    let h = (1.0 / f / 40.0).min(1e-3);
    let periods = (0.15 * f).clamp(6.0, 40.0);
    let n = (periods / f / h).round() as usize;
    let mut inst = fmu.start("sine", params, n as f64 * h + 1.0)?;
    let w = 2.0 * PI * f;
    let mut acc = vec![(0.0, 0.0, 0.0); outputs.len()];
    let mut means = vec![0.0; outputs.len()];
    let mut rows = Vec::with_capacity(n);
    for k in 0..n {
        let tm = (k as f64 + 0.5) * h;
        inst.set(input, bias + amp * (w * tm).sin())?;
        inst.step(h)?;
        let mut row = Vec::with_capacity(outputs.len());
        for o in outputs {
            row.push(inst.get(o)?);
        }
        rows.push((inst.t(), row));
    }
    inst.finish()?;
    let half = &rows[n / 2..];
    for (_, r) in half {
        for (m, v) in means.iter_mut().zip(r) {
            *m += v / half.len() as f64;
        }
    }
    for (t, r) in half {
        for (k, v) in r.iter().enumerate() {
            let x = v - means[k];
            acc[k].0 += x * (w * t).sin();
            acc[k].1 += x * (w * t).cos();
            acc[k].2 += 1.0;
        }
    }
    // the input is centred half a step late: remove that delay
    let delay = C::new((w * h / 2.0).cos(), (w * h / 2.0).sin());
    Ok(acc
        .into_iter()
        .map(|(s, c, m)| C::new(2.0 * s / m / amp, 2.0 * c / m / amp).mul(delay))
        .collect())
}
