//! The reports' sine tests through the FMI ABI: one input driven by a sine
//! (sampled at each step's middle, held over the step by the FMU), the
//! fundamentals of some outputs fitted over whole periods.

use super::bench::Bench;
use super::charact::sine_fit;
use crate::host::Param;
use crate::measure::C;
use std::f64::consts::PI;

/// How a sine test is sampled: the longest step (and ≥ 40 steps per
/// period), the settling and the measuring windows (each at least the given
/// number of whole periods).
#[derive(Clone, Copy)]
pub struct SineTest {
    pub h_max: f64,
    pub t_settle: f64,
    pub n_settle: f64,
    pub t_meas: f64,
    pub n_meas: f64,
}

/// `input = amp·sin(2πft)` from the start of a fresh instance with
/// `params`; each output's fundamental over the measuring window as a
/// complex ratio to the sine (divided by sinc(f·h): the held samples'
/// fundamental is that much smaller than the sine's).
pub fn sine_response(
    b: &mut Bench,
    params: &[(&str, Param)],
    input: &str,
    outputs: &[&str],
    amp: f64,
    f: f64,
    s: SineTest,
) -> Result<Vec<C>, String> {
    let ppp = 40usize.max((1.0 / (f * s.h_max)).ceil() as usize);
    let h = 1.0 / (f * ppp as f64);
    let n1 = (s.t_settle * f).max(s.n_settle).ceil() as usize * ppp;
    let n2 = (s.t_meas * f).max(s.n_meas).ceil() as usize * ppp;
    let mut inst = b.start("sine", params, (n1 + n2) as f64 * h + 1.0, false)?;
    let w = 2.0 * PI * f;
    let mut t = Vec::with_capacity(n2);
    let mut x = vec![Vec::with_capacity(n2); outputs.len()];
    for k in 0..n1 + n2 {
        inst.set(input, amp * (w * (k as f64 + 0.5) * h).sin())?;
        inst.step(h)?;
        if k >= n1 {
            t.push((k + 1) as f64 * h);
            for (xo, o) in x.iter_mut().zip(outputs) {
                xo.push(inst.get(o)?);
            }
        }
    }
    inst.finish()?;
    let sinc = (PI * f * h).sin() / (PI * f * h);
    x.iter()
        .map(|xo| {
            let (a, ph, _) = sine_fit(&t, xo, f).ok_or("sine fit failed")?;
            let r = a / (amp * sinc);
            Ok(C::new(r * ph.cos(), r * ph.sin()))
        })
        .collect()
}
