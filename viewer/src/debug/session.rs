//! A debugging session over a running co-simulation: the master, its
//! breakpoints, displays, checkpoints (named and automatic) and the
//! commands that act on them. Every command writes what it has to say into
//! a string and returns an error text when it fails; the session goes on.

use super::command::{closest, event_of, regime_changes, untagged, Command, Condition, HELP};
use super::recording::DebugRecording;
use super::state_file;
use crate::host::{Fmu, Value};
use crate::master::{Master, SystemCheckpoint};
use crate::model_description::{VarType, Variable};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// A resolved `component.variable`.
#[derive(Clone)]
struct Target {
    ci: usize,
    var: Variable,
    text: String,
}

enum Kind {
    On {
        event: &'static str,
        ci: Option<usize>,
    },
    When {
        t: Box<Target>,
        cond: Condition,
        threshold: f64,
    },
    At(f64),
}

struct Breakpoint {
    id: usize,
    kind: Kind,
    enabled: bool,
    /// (value, held) at the last communication point looked at.
    prev: Option<(f64, bool)>,
    hits: usize,
}

pub struct Session<'f> {
    m: Master<'f>,
    fmus: &'f [Fmu],
    breaks: Vec<Breakpoint>,
    next_break: usize,
    displays: Vec<Target>,
    checkpoints: Vec<(String, SystemCheckpoint)>,
    /// Automatic checkpoints by step count (every `auto_every` steps; k = 0 always).
    auto: BTreeMap<u64, SystemCheckpoint>,
    pub auto_every: u64,
    /// Step counts of breakpoint hits, for reverse-continue.
    hit_steps: Vec<u64>,
    pub quit: bool,
    /// Names the system in state files (the SSP's or FMU's file name).
    pub system: String,
    rec: Option<DebugRecording>,
    /// Set by Ctrl-C: a running `continue`/`step` stops at the last
    /// completed communication point.
    pub interrupt: Option<Arc<AtomicBool>>,
    /// `--realtime FACTOR`: simulated seconds per wall second while running.
    pub realtime: Option<f64>,
    /// The branch the run is on, and every branch: (name, step it left
    /// from, its state when last left).
    branch: String,
    branches: Vec<(String, u64, Option<SystemCheckpoint>)>,
}

/// The value of `t` as a number (Integers and Booleans too).
fn number(m: &mut Master, t: &Target) -> Result<f64, String> {
    match m.insts[t.ci].value(&t.var)? {
        Value::Real(x) => Ok(x),
        Value::Int(i) => Ok(i as f64),
        Value::Bool(b) => Ok(f64::from(u8::from(b))),
        Value::Str(_) => Err(format!("{} is a String, not a number", t.text)),
    }
}

/// A time for people: nine decimals at most, no float noise (3.01, not
/// 3.0100000000000002).
fn secs(t: f64) -> String {
    let s = format!("{t:.9}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// What a command asks the caller to do besides printing.
#[derive(Debug)]
pub enum Flow {
    Done,
    Source(String),
}

impl<'f> Session<'f> {
    pub fn new(mut m: Master<'f>, fmus: &'f [Fmu]) -> Result<Session<'f>, String> {
        for inst in &mut m.insts {
            inst.log_events()?;
        }
        let initial = m.save()?;
        let mut auto = BTreeMap::new();
        auto.insert(0, initial);
        Ok(Session {
            m,
            fmus,
            breaks: Vec::new(),
            next_break: 1,
            displays: Vec::new(),
            checkpoints: Vec::new(),
            auto,
            auto_every: 100,
            hit_steps: Vec::new(),
            quit: false,
            system: String::new(),
            rec: None,
            interrupt: None,
            realtime: None,
            branch: "main".into(),
            branches: vec![("main".into(), 0, None)],
        })
    }

    /// Record to `rec` from now on (the current point is its first sample).
    pub fn record_to(&mut self, mut rec: DebugRecording) -> Result<(), String> {
        rec.sample(&mut self.m, &self.branch)?;
        self.rec = Some(rec);
        Ok(())
    }

    /// What the prompt completes: every component.variable and component.
    pub fn completion_names(&self) -> super::prompt::Names {
        let mut variables = Vec::new();
        for (ci, f) in self.fmus.iter().enumerate() {
            for v in &f.md.variables {
                variables.push(format!("{}.{}", self.m.names[ci], v.name));
            }
        }
        super::prompt::Names {
            variables,
            components: self.m.names.clone(),
        }
    }

    /// Put a command and its output in the recording, and send what waits.
    pub fn log_command(&mut self, line: &str, output: &str, failed: bool) -> Result<(), String> {
        if let Some(r) = &mut self.rec {
            r.command(self.m.t(), line, output, failed);
            r.flush()?;
        }
        Ok(())
    }

    fn mark(&mut self, text: String) {
        if let Some(r) = &mut self.rec {
            r.mark(self.m.t(), text);
        }
    }

    /// End: the FMUs terminate; returns the debugger recording's file.
    pub fn finish(self) -> Result<Option<PathBuf>, String> {
        let file = self.rec.map(|r| r.finish()).transpose()?;
        self.m.finish()?;
        Ok(file)
    }

    fn component(&self, name: &str) -> Result<usize, String> {
        self.m.index(name).ok_or_else(|| {
            let names: Vec<&str> = self.m.names.iter().map(String::as_str).collect();
            format!(
                "no component '{name}'{}; the components are {}",
                closest(name, &names)
                    .map(|c| format!(" (did you mean {c}?)"))
                    .unwrap_or_default(),
                names.join(", ")
            )
        })
    }

    fn target(&self, text: &str) -> Result<Target, String> {
        let (comp, var) = match text.split_once('.') {
            Some((c, v)) if self.m.index(c).is_some() => (c, v),
            _ if self.m.names.len() == 1 => (self.m.names[0].as_str(), text),
            Some((c, _)) => return Err(self.component(c).err().unwrap_or_default()),
            None => {
                return Err(format!(
                    "'{text}': name a variable as component.variable (components: {})",
                    self.m.names.join(", ")
                ))
            }
        };
        let ci = self.component(comp)?;
        let md = &self.fmus[ci].md;
        let v = md.variable(var).ok_or_else(|| {
            let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
            format!(
                "{comp} has no variable '{var}'{}",
                closest(var, &names)
                    .map(|c| format!("; closest: {c}"))
                    .unwrap_or_else(|| format!(" (`info {comp}` lists them)"))
            )
        })?;
        Ok(Target {
            ci,
            var: v.clone(),
            text: format!("{comp}.{var}"),
        })
    }

    fn real(&mut self, t: &Target) -> Result<f64, String> {
        number(&mut self.m, t)
    }

    /// "name = 12.3456 um [1.23456e-5 m]" (the SI value exact).
    fn show(&mut self, t: &Target, unit: Option<&str>) -> Result<String, String> {
        let md = &self.fmus[t.ci].md;
        let value = self.m.insts[t.ci].value(&t.var)?;
        Ok(match value {
            Value::Real(si) => {
                let (d, u) = md.in_unit(&t.var, si, unit);
                let own = t.var.unit.clone().unwrap_or_default();
                if u == own {
                    format!("{} = {si} {own}", t.text).trim_end().to_string()
                } else {
                    format!("{} = {d:.6} {u} [{si} {own}]", t.text)
                }
            }
            Value::Int(i) => format!("{} = {i}", t.text),
            Value::Bool(b) => format!("{} = {b}", t.text),
            Value::Str(s) => format!("{} = {s:?}", t.text),
        })
    }

    fn threshold(&self, t: &Target, c: &Condition) -> Result<f64, String> {
        if t.var.ty == VarType::String {
            return Err(format!("{} is a String: it cannot be compared", t.text));
        }
        self.fmus[t.ci]
            .md
            .to_own_unit(&t.var, c.value, c.unit.as_deref())
    }

    fn stop_time(&self) -> f64 {
        self.m.stop
    }

    /// Forget automatic checkpoints and hits after the current point: the
    /// run from here may differ from the one they belonged to.
    fn diverged(&mut self) {
        let k = self.m.k;
        self.auto.retain(|&ak, _| ak <= k);
        self.hit_steps.retain(|&hk| hk < k);
        for b in &mut self.breaks {
            b.prev = None;
        }
    }

    /// The event messages of the step just taken, by component; regime
    /// changes go to the recording.
    fn take_events(&mut self) -> Vec<Vec<String>> {
        let events: Vec<Vec<String>> = self.m.insts.iter_mut().map(|i| i.events()).collect();
        if let Some(r) = &mut self.rec {
            let t = self.m.t();
            for (c, list) in events.iter().enumerate() {
                for m in list {
                    for (regime, on) in regime_changes(m) {
                        r.regime(t, &self.m.names[c], regime, on, &self.branch);
                    }
                }
            }
        }
        events
    }

    /// Look at every breakpoint at the current point; the hits' reports.
    fn check_breaks(&mut self, prev_t: f64, events: &[Vec<String>]) -> Result<Vec<String>, String> {
        let t_now = self.m.t();
        let (mut hits, mut seen) = (Vec::new(), Vec::new());
        for i in 0..self.breaks.len() {
            if !self.breaks[i].enabled {
                continue;
            }
            match &self.breaks[i].kind {
                Kind::On { event, ci } => {
                    let (event, only) = (*event, *ci);
                    for (c, list) in events.iter().enumerate() {
                        if only.is_some_and(|o| o != c) {
                            continue;
                        }
                        if let Some(m) = list.iter().find(|m| event_of(m) == Some(event)) {
                            hits.push((
                                i,
                                format!("{event} in {}: {}", self.m.names[c], untagged(m)),
                            ));
                            break;
                        }
                    }
                }
                Kind::At(t) => {
                    let t = *t;
                    if prev_t < t - 1e-12 && t_now >= t - 1e-12 {
                        hits.push((i, format!("t = {} s (break at {t} s)", secs(t_now))));
                    }
                }
                Kind::When { t, cond, threshold } => {
                    // borrowed, not copied: this runs after every step
                    let (v, thr) = (number(&mut self.m, t)?, *threshold);
                    let held = cond.op.holds(v, thr);
                    let b = &self.breaks[i];
                    if let (true, Some((pv, false))) = (held, b.prev) {
                        let md = &self.fmus[t.ci].md;
                        let (d, u) = md.in_unit(&t.var, v, cond.unit.as_deref());
                        let cross = if v != pv {
                            prev_t + (t_now - prev_t) * ((thr - pv) / (v - pv)).clamp(0.0, 1.0)
                        } else {
                            t_now
                        };
                        hits.push((
                            i,
                            format!(
                                "{} {} {} {}: {d:.6} {u} at t = {} s (crossed at t = {cross:.6} s)",
                                t.text,
                                cond.op.symbol(),
                                cond.value,
                                cond.unit.as_deref().unwrap_or("").trim(),
                                secs(t_now)
                            ),
                        ));
                    }
                    seen.push((i, v, held));
                }
            }
        }
        for (i, v, held) in seen {
            self.breaks[i].prev = Some((v, held));
        }
        let mut out = Vec::new();
        for (i, text) in hits {
            self.breaks[i].hits += 1;
            out.push(format!("Breakpoint {}: {text}", self.breaks[i].id));
        }
        Ok(out)
    }

    /// Seed the condition breakpoints' previous values at the current point.
    fn seed_breaks(&mut self) -> Result<(), String> {
        for i in 0..self.breaks.len() {
            if let Kind::When { t, cond, threshold } = &self.breaks[i].kind {
                let v = number(&mut self.m, t)?;
                let held = cond.op.holds(v, *threshold);
                self.breaks[i].prev = Some((v, held));
            }
        }
        Ok(())
    }

    /// Step up to `n` times, stopping at a breakpoint hit (when `breaks`),
    /// at `until` or at the stop time. Returns the hit reports.
    fn advance(&mut self, n: u64, until: Option<f64>, breaks: bool) -> Result<Vec<String>, String> {
        if breaks {
            self.seed_breaks()?;
        }
        let h = self.m.h;
        let end = until.unwrap_or(f64::INFINITY).min(self.stop_time());
        if let Some(i) = &self.interrupt {
            i.store(false, Ordering::SeqCst);
        }
        let (wall0, t0) = (std::time::Instant::now(), self.m.t());
        for _ in 0..n {
            if self.m.t() + 0.5 * h > end {
                break;
            }
            if self
                .interrupt
                .as_ref()
                .is_some_and(|i| i.swap(false, Ordering::SeqCst))
            {
                return Ok(vec![format!(
                    "interrupted (Ctrl-C) at t = {} s",
                    secs(self.m.t())
                )]);
            }
            if self.m.k.is_multiple_of(self.auto_every) && !self.auto.contains_key(&self.m.k) {
                let cp = self.m.save()?;
                self.auto.insert(self.m.k, cp);
            }
            let prev_t = self.m.t();
            if let Err(e) = self.m.step() {
                // some FMUs may have stepped: put the whole system back at
                // the last good point (automatic checkpoint + replay)
                let k = self.m.k;
                let back = self.go_back_to(k);
                return Err(match back {
                    Ok(()) => format!(
                        "{e}\nstopped at the last good point t = {} s (step {k}); `set`, `restore` or `reverse-step` go on from here",
                        secs(self.m.t())
                    ),
                    Err(b) => format!("{e}\nand the system could not be put back ({b}): `restore` a checkpoint"),
                });
            }
            if let Some(r) = &mut self.rec {
                r.sample(&mut self.m, &self.branch)?;
            }
            if let Some(f) = self.realtime {
                // paced so that motion can be watched
                let due = std::time::Duration::from_secs_f64((self.m.t() - t0) / f);
                if let Some(wait) = due.checked_sub(wall0.elapsed()) {
                    std::thread::sleep(wait);
                }
            }
            let events = self.take_events();
            if breaks {
                let hits = self.check_breaks(prev_t, &events)?;
                if !hits.is_empty() {
                    self.hit_steps.push(self.m.k);
                    for h in &hits {
                        self.mark(h.clone());
                    }
                    return Ok(hits);
                }
            }
        }
        Ok(Vec::new())
    }

    /// Back to step count `k` (≤ now): the latest automatic checkpoint at or
    /// before it, then deterministic re-simulation.
    fn go_back_to(&mut self, k: u64) -> Result<(), String> {
        let (&ak, cp) = self
            .auto
            .range(..=k)
            .next_back()
            .ok_or("no checkpoint to go back from")?;
        let cp = cp.clone();
        self.m.restore(&cp)?;
        debug_assert_eq!(self.m.k, ak);
        while self.m.k < k {
            self.m.step()?;
            // a replay's events were seen the first time
            for inst in &mut self.m.insts {
                inst.events();
            }
        }
        for b in &mut self.breaks {
            b.prev = None;
        }
        Ok(())
    }

    /// The stop line: time and the displays.
    fn stopped(&mut self, out: &mut String) -> Result<(), String> {
        let _ = writeln!(out, "t = {} s (step {})", secs(self.m.t()), self.m.k);
        for (n, t) in self.displays.clone().iter().enumerate() {
            let _ = writeln!(out, "{}: {}", n + 1, self.show(t, None)?);
        }
        Ok(())
    }

    pub fn execute(&mut self, c: Command, out: &mut String) -> Result<Flow, String> {
        match c {
            Command::Step(n) => {
                for h in self.advance(n, None, true)? {
                    let _ = writeln!(out, "{h}");
                }
                self.stopped(out)?;
            }
            Command::Continue(until) => {
                if self.m.t() + 0.5 * self.m.h > self.stop_time() {
                    return Err(format!(
                        "at the stop time {} s: `run` starts again",
                        self.stop_time()
                    ));
                }
                let hits = self.advance(u64::MAX, until, true)?;
                for h in &hits {
                    let _ = writeln!(out, "{h}");
                }
                if hits.is_empty() && until.is_none() {
                    let _ = writeln!(out, "reached the stop time");
                }
                self.stopped(out)?;
            }
            Command::Run => {
                self.go_back_to(0)?;
                self.diverged();
                let _ = writeln!(out, "restarted at t = {} s", secs(self.m.t()));
                return self.execute(Command::Continue(None), out);
            }
            Command::BreakWhen(cond) => {
                let t = self.target(&cond.target)?;
                let threshold = self.threshold(&t, &cond)?;
                let id = self.next_break;
                self.next_break += 1;
                let _ = writeln!(
                    out,
                    "Breakpoint {id}: when {} {} {} {}",
                    t.text,
                    cond.op.symbol(),
                    cond.value,
                    cond.unit.as_deref().unwrap_or("")
                );
                self.breaks.push(Breakpoint {
                    id,
                    kind: Kind::When {
                        t: Box::new(t),
                        cond,
                        threshold,
                    },
                    enabled: true,
                    prev: None,
                    hits: 0,
                });
            }
            Command::BreakAt(t) => {
                let id = self.next_break;
                self.next_break += 1;
                let _ = writeln!(out, "Breakpoint {id}: at t = {t} s");
                self.breaks.push(Breakpoint {
                    id,
                    kind: Kind::At(t),
                    enabled: true,
                    prev: None,
                    hits: 0,
                });
            }
            Command::BreakOn(event, comp) => {
                let ci = comp.as_deref().map(|c| self.component(c)).transpose()?;
                let id = self.next_break;
                self.next_break += 1;
                let _ = writeln!(
                    out,
                    "Breakpoint {id}: on {event}{}",
                    comp.map(|c| format!(" in {c}")).unwrap_or_default()
                );
                self.breaks.push(Breakpoint {
                    id,
                    kind: Kind::On { event, ci },
                    enabled: true,
                    prev: None,
                    hits: 0,
                });
            }
            Command::InfoBreakpoints => {
                if self.breaks.is_empty() {
                    let _ = writeln!(out, "no breakpoints");
                }
                for b in &self.breaks {
                    let what = match &b.kind {
                        Kind::When { t, cond, .. } => format!(
                            "when {} {} {} {}",
                            t.text,
                            cond.op.symbol(),
                            cond.value,
                            cond.unit.as_deref().unwrap_or("")
                        ),
                        Kind::At(t) => format!("at t = {t} s"),
                        Kind::On { event, ci } => format!(
                            "on {event}{}",
                            ci.map(|c| format!(" in {}", self.m.names[c]))
                                .unwrap_or_default()
                        ),
                    };
                    let _ = writeln!(
                        out,
                        "{:<3} {:<8} {} (hit {} times)",
                        b.id,
                        if b.enabled { "enabled" } else { "disabled" },
                        what.trim_end(),
                        b.hits
                    );
                }
            }
            Command::Delete(id) => {
                let n = self.breaks.len();
                self.breaks.retain(|b| b.id != id);
                if self.breaks.len() == n {
                    return Err(format!("no breakpoint {id} (see `info breakpoints`)"));
                }
                let _ = writeln!(out, "deleted breakpoint {id}");
            }
            Command::Enable(id, on) => {
                let b = self
                    .breaks
                    .iter_mut()
                    .find(|b| b.id == id)
                    .ok_or_else(|| format!("no breakpoint {id} (see `info breakpoints`)"))?;
                b.enabled = on;
                b.prev = None;
                let _ = writeln!(
                    out,
                    "breakpoint {id} {}",
                    if on { "enabled" } else { "disabled" }
                );
            }
            Command::Print(names) => {
                for n in names {
                    let t = self.target(&n)?;
                    let _ = writeln!(out, "{}", self.show(&t, None)?);
                }
            }
            Command::InfoComponent(name) => {
                let ci = self.component(&name)?;
                let fmu: &Fmu = &self.fmus[ci];
                let _ = writeln!(
                    out,
                    "{name}: {} ({} variables) at t = {} s",
                    fmu.md.model_name,
                    fmu.md.variables.len(),
                    secs(self.m.t())
                );
                for v in fmu.md.variables.clone() {
                    let t = Target {
                        ci,
                        text: v.name.clone(),
                        var: v.clone(),
                    };
                    let shown = self.show(&t, None)?;
                    let _ = writeln!(
                        out,
                        "  {:<44} {:<10} {:<10} {}",
                        shown, v.causality, v.variability, v.description
                    );
                }
            }
            Command::Display(n) => {
                let t = self.target(&n)?;
                let _ = writeln!(out, "{}: {}", self.displays.len() + 1, self.show(&t, None)?);
                self.displays.push(t);
            }
            Command::Undisplay(n) => {
                if n == 0 || n > self.displays.len() {
                    return Err(format!("no display {n}"));
                }
                self.displays.remove(n - 1);
            }
            Command::Set(name, text, unit) => {
                let t = self.target(&name)?;
                let value = self.parse_value(&t, &text, unit.as_deref())?;
                self.m.insts[t.ci].set_value(&t.var, &value)?;
                self.diverged();
                let driven = self.m.links.iter().any(|l| l.to == (t.ci, t.var.vr));
                let _ = writeln!(out, "{}", self.show(&t, unit.as_deref())?);
                if driven {
                    let _ = writeln!(
                        out,
                        "note: a connection drives {}: the next step sets it again (`force` holds it)",
                        t.text
                    );
                }
            }
            Command::Force(name, x, unit) => {
                let t = self.target(&name)?;
                if t.var.ty != VarType::Real || t.var.causality != "input" {
                    return Err(format!(
                        "{} is not a Real input: only inputs can be forced",
                        t.text
                    ));
                }
                let si = self.fmus[t.ci].md.to_own_unit(&t.var, x, unit.as_deref())?;
                self.m.insts[t.ci].set_vr(t.var.vr, si)?;
                self.m
                    .forced
                    .retain(|&(c, vr, _)| (c, vr) != (t.ci, t.var.vr));
                self.m.forced.push((t.ci, t.var.vr, si));
                self.diverged();
                let _ = writeln!(out, "forced {}", self.show(&t, unit.as_deref())?);
            }
            Command::Release(name) => {
                let t = self.target(&name)?;
                let n = self.m.forced.len();
                self.m
                    .forced
                    .retain(|&(c, vr, _)| (c, vr) != (t.ci, t.var.vr));
                if self.m.forced.len() == n {
                    return Err(format!("{} is not forced", t.text));
                }
                self.diverged();
                let _ = writeln!(
                    out,
                    "released {} (its connection drives it from the next step)",
                    t.text
                );
            }
            Command::Checkpoint(name) => {
                let name = name.unwrap_or_else(|| format!("cp{}", self.checkpoints.len() + 1));
                let cp = self.m.save()?;
                self.checkpoints.retain(|(n, _)| *n != name);
                self.checkpoints.push((name.clone(), cp));
                self.mark(format!("checkpoint {name}"));
                let _ = writeln!(out, "checkpoint {name} at t = {} s", secs(self.m.t()));
            }
            Command::Restore(name) => {
                let cp = self
                    .checkpoints
                    .iter()
                    .find(|(n, _)| *n == name)
                    .map(|(_, c)| c.clone())
                    .ok_or_else(|| format!("no checkpoint '{name}' (see `info checkpoints`)"))?;
                self.m.restore(&cp)?;
                self.diverged();
                let _ = writeln!(out, "restored {name}");
                self.stopped(out)?;
            }
            Command::InfoCheckpoints => {
                if self.checkpoints.is_empty() {
                    let _ = writeln!(out, "no checkpoints");
                }
                for (n, cp) in &self.checkpoints {
                    let _ = writeln!(
                        out,
                        "{n:<16} t = {} s (step {})",
                        self.m.start + cp.k as f64 * self.m.h,
                        cp.k
                    );
                }
                let _ = writeln!(
                    out,
                    "automatic: {} (every {} steps)",
                    self.auto.len(),
                    self.auto_every
                );
            }
            Command::ReverseStep(n) => {
                let k = self.m.k.saturating_sub(n);
                self.go_back_to(k)?;
                self.stopped(out)?;
            }
            Command::ReverseContinue => {
                let k = self
                    .hit_steps
                    .iter()
                    .rev()
                    .find(|&&hk| hk < self.m.k)
                    .copied()
                    .ok_or("no breakpoint was hit before this point")?;
                self.go_back_to(k)?;
                let _ = writeln!(out, "back at the breakpoint hit of step {k}");
                self.stopped(out)?;
            }
            Command::Expect(cond) => {
                let t = self.target(&cond.target)?;
                let thr = self.threshold(&t, &cond)?;
                let v = self.real(&t)?;
                let shown = self.show(&t, cond.unit.as_deref())?;
                if !cond.op.holds(v, thr) {
                    return Err(format!(
                        "expect failed at t = {} s: {shown}, not {} {} {}",
                        secs(self.m.t()),
                        cond.op.symbol(),
                        cond.value,
                        cond.unit.as_deref().unwrap_or("")
                    ));
                }
                let _ = writeln!(out, "ok: {shown}");
            }
            Command::Branch(name) => {
                if self.branches.iter().any(|b| b.0 == name) {
                    return Err(format!(
                        "a branch '{name}' exists (`switch {name}` goes there)"
                    ));
                }
                let here = self.m.save()?;
                let cur = self.branch.clone();
                if let Some(b) = self.branches.iter_mut().find(|b| b.0 == cur) {
                    b.2 = Some(here);
                }
                self.branches.push((name.clone(), self.m.k, None));
                self.branch = name.clone();
                self.mark(format!("branch {name} from {cur}"));
                // the new branch's plots start where it leaves the old one
                if let Some(r) = &mut self.rec {
                    r.sample(&mut self.m, &self.branch)?;
                }
                let _ = writeln!(
                    out,
                    "on branch {name} from {cur} at t = {} s",
                    secs(self.m.t())
                );
            }
            Command::Switch(name) => {
                let target = self
                    .branches
                    .iter()
                    .find(|b| b.0 == name)
                    .ok_or_else(|| format!("no branch '{name}' (see `info branches`)"))?;
                let cp = target
                    .2
                    .clone()
                    .ok_or_else(|| format!("already on branch {name}"))?;
                let here = self.m.save()?;
                let cur = self.branch.clone();
                if let Some(b) = self.branches.iter_mut().find(|b| b.0 == cur) {
                    b.2 = Some(here);
                }
                self.m.restore(&cp)?;
                self.auto.retain(|&k, _| k == 0);
                self.hit_steps.clear();
                self.diverged();
                self.branch = name.clone();
                let _ = writeln!(out, "on branch {name}");
                self.stopped(out)?;
            }
            Command::InfoBranches => {
                for (n, k, _) in &self.branches {
                    let _ = writeln!(
                        out,
                        "{} {n:<16} from t = {} s",
                        if *n == self.branch { "*" } else { " " },
                        secs(self.m.start + *k as f64 * self.m.h)
                    );
                }
            }
            Command::SaveState(f) => {
                let cp = self.m.save()?;
                state_file::write(Path::new(&f), &self.header(), &cp)?;
                let _ = writeln!(out, "saved the state at t = {} s to {f}", secs(self.m.t()));
            }
            Command::LoadState(f) => {
                let cp = state_file::read(Path::new(&f), &self.header())?;
                self.m.restore(&cp)?;
                // its past is not this session's: only the start stays
                self.auto.retain(|&k, _| k == 0);
                self.hit_steps.clear();
                self.diverged();
                let _ = writeln!(out, "loaded {f}");
                self.stopped(out)?;
            }
            Command::Source(f) => return Ok(Flow::Source(f)),
            Command::Help(None) => {
                for (_, synopsis, _) in HELP {
                    let _ = writeln!(out, "  {synopsis}");
                }
            }
            Command::Help(Some(c)) => {
                let (_, s, e) = HELP
                    .iter()
                    .find(|(n, _, _)| *n == c)
                    .ok_or_else(|| format!("no command '{c}'; `help` lists them"))?;
                let _ = writeln!(out, "  {s}\n  example: {e}");
            }
            Command::Quit => self.quit = true,
        }
        Ok(Flow::Done)
    }

    fn header(&self) -> state_file::Header {
        state_file::Header {
            system: self.system.clone(),
            components: self
                .m
                .names
                .iter()
                .zip(self.fmus)
                .map(|(n, f)| (n.clone(), f.md.guid.clone()))
                .collect(),
            start: self.m.start,
            h: self.m.h,
        }
    }

    fn parse_value(&self, t: &Target, text: &str, unit: Option<&str>) -> Result<Value, String> {
        let bad = |what: &str| format!("{}: '{text}' is not {what}", t.text);
        Ok(match t.var.ty {
            VarType::Real => {
                let x: f64 = text.parse().map_err(|_| bad("a number"))?;
                Value::Real(self.fmus[t.ci].md.to_own_unit(&t.var, x, unit)?)
            }
            VarType::Integer | VarType::Enumeration => {
                Value::Int(text.parse().map_err(|_| bad("an integer"))?)
            }
            VarType::Boolean => match text {
                "true" | "1" => Value::Bool(true),
                "false" | "0" => Value::Bool(false),
                _ => return Err(bad("true or false")),
            },
            VarType::String => Value::Str(text.trim_matches('"').to_string()),
        })
    }
}

#[cfg(test)]
#[path = "session_tests.rs"]
mod tests;
