//! `save-state FILE` / `load-state FILE`: every FMU's serialised state
//! (fmi2SerializeFMUstate) with a header naming the system, the FMUs'
//! instantiation tokens and the time — a bug report that reproduces the
//! moment on another machine.
//!
//! Layout: text lines up to an empty line, then the states' bytes back to
//! back in component order.
//!
//! ```text
//! hydroservo-debug-state 1
//! system NCAxis.ssp
//! time 3.02 step 3020 h 0.001 start 0
//! component valve {guid} 5234
//! forced 0 12 0.005
//! ```

use crate::host::Checkpoint;
use crate::master::SystemCheckpoint;
use std::path::Path;

const MAGIC: &str = "hydroservo-debug-state 1";

/// What identifies the system a state belongs to.
pub struct Header {
    pub system: String,
    /// (component name, guid) in the master's order.
    pub components: Vec<(String, String)>,
    pub start: f64,
    pub h: f64,
}

/// Write `cp` to `path` (a temporary file renamed into place: never half a
/// file under the name).
pub fn write(path: &Path, head: &Header, cp: &SystemCheckpoint) -> Result<(), String> {
    let mut text = format!(
        "{MAGIC}\nsystem {}\ntime {} step {} h {} start {}\n",
        head.system,
        head.start + cp.k as f64 * head.h,
        cp.k,
        head.h,
        head.start
    );
    for ((name, guid), s) in head.components.iter().zip(&cp.fmus) {
        text += &format!("component {name} {guid} {}\n", s.state.len());
    }
    for (c, vr, v) in &cp.forced {
        text += &format!("forced {c} {vr} {v}\n");
    }
    text += "\n";
    let mut bytes = text.into_bytes();
    for s in &cp.fmus {
        bytes.extend_from_slice(&s.state);
    }
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, &bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

/// Read a state file written for the system `head`; a file of another
/// system, other FMUs or a cut-off file is refused, naming what differs.
pub fn read(path: &Path, head: &Header) -> Result<SystemCheckpoint, String> {
    let p = path.display();
    let bytes = std::fs::read(path).map_err(|e| format!("{p}: {e}"))?;
    let split = bytes
        .windows(2)
        .position(|w| w == b"\n\n")
        .ok_or_else(|| format!("{p}: not a debugger state file (no header)"))?;
    let text = std::str::from_utf8(&bytes[..split])
        .map_err(|_| format!("{p}: not a debugger state file"))?;
    let mut lines = text.lines();
    if lines.next() != Some(MAGIC) {
        return Err(format!(
            "{p}: not a debugger state file (first line is not '{MAGIC}')"
        ));
    }
    let bad = |what: &str| format!("{p}: bad header line '{what}'");
    let (mut k, mut comps, mut forced) = (None, Vec::new(), Vec::new());
    for l in lines {
        let w: Vec<&str> = l.split_whitespace().collect();
        match w.as_slice() {
            ["system", s] if *s != head.system => {
                return Err(format!(
                    "{p}: saved from system {s}, this session runs {}",
                    head.system
                ))
            }
            ["system", _] => {}
            ["time", _, "step", s, "h", h, "start", t0] => {
                let same = h.parse::<f64>().ok() == Some(head.h)
                    && t0.parse::<f64>().ok() == Some(head.start);
                if !same {
                    return Err(format!(
                        "{p}: saved with step {h} s from {t0} s; this session steps {} s from {} s",
                        head.h, head.start
                    ));
                }
                k = Some(s.parse::<u64>().map_err(|_| bad(l))?);
            }
            ["component", name, guid, n] => comps.push((
                name.to_string(),
                guid.to_string(),
                n.parse::<usize>().map_err(|_| bad(l))?,
            )),
            ["forced", c, vr, v] => forced.push((
                c.parse().map_err(|_| bad(l))?,
                vr.parse().map_err(|_| bad(l))?,
                v.parse().map_err(|_| bad(l))?,
            )),
            _ => return Err(bad(l)),
        }
    }
    let k = k.ok_or_else(|| format!("{p}: no time line"))?;
    if comps.len() != head.components.len() {
        return Err(format!(
            "{p}: {} components saved, this session has {}",
            comps.len(),
            head.components.len()
        ));
    }
    let mut at = split + 2;
    let mut fmus = Vec::new();
    for ((name, guid, n), (hn, hg)) in comps.iter().zip(&head.components) {
        if name != hn || guid != hg {
            return Err(format!(
                "{p}: component {name} (token {guid}) where this session has {hn} (token {hg}): another FMU"
            ));
        }
        let state = bytes
            .get(at..at + n)
            .ok_or_else(|| format!("{p}: cut off in the state of {name}"))?
            .to_vec();
        at += n;
        fmus.push(Checkpoint::from_parts(state, head.start, k, head.h));
    }
    Ok(SystemCheckpoint { k, forced, fmus })
}
