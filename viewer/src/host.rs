//! Loading the built FMUs through the FMI ABI with the `fmi` importer crate
//! (rust-fmi) — the viewer never links the model crate.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common, InstanceCS};
use fmi::traits::{FmiImport as _, FmiInstance};
use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

/// One imported FMU (keeps its extracted directory alive).
pub struct Fmu {
    import: Fmi2Import,
    /// Value reference and causality (as the XML writes it: "input",
    /// "output", …) of each variable.
    vars: HashMap<String, (u32, String)>,
    pub model: String,
}

/// A value to set before initialisation.
#[derive(Clone, Debug)]
pub enum Param {
    Real(f64),
    Bool(bool),
    Str(String),
}

/// Where `cargo run --release -p fmu` puts the FMUs: `$HYDROSERVO_FMU_DIR`,
/// else `target/fmu` under the working directory when it holds FMUs (so a
/// binary built from another checkout into a shared target directory still
/// uses this checkout's FMUs), else the one of the checkout this was built in.
pub fn fmu_dir() -> PathBuf {
    if let Ok(d) = std::env::var("HYDROSERVO_FMU_DIR") {
        return PathBuf::from(d);
    }
    let local = Path::new("target").join("fmu");
    if local.join("ServoValve.fmu").exists() {
        return local;
    }
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("target")
        .join("fmu")
}

/// Make sure the FMUs exist: when the default FMU directory (no
/// `HYDROSERVO_FMU_DIR`) lacks them, package them first with
/// `cargo run --release -p fmu -- --no-demo` in the checkout this viewer was
/// built from, so `cargo run --release -p viewer -- demo` works on its own.
pub fn ensure_fmus() -> Result<(), String> {
    let dir = fmu_dir();
    let have = [
        "ServoValve.fmu",
        "HydrostaticGuide.fmu",
        "FeedAxis.fmu",
        "NCAxis.ssp",
    ]
    .iter()
    .all(|f| dir.join(f).exists());
    if have || std::env::var_os("HYDROSERVO_FMU_DIR").is_some() {
        return Ok(());
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    eprintln!(
        "viewer: no FMUs in {}: packaging them first (cargo run --release -p fmu -- --no-demo)",
        dir.display()
    );
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = std::process::Command::new(cargo)
        .args(["run", "--release", "-p", "fmu", "--", "--no-demo"])
        .current_dir(&root)
        .status()
        .map_err(|e| format!("cannot run cargo to package the FMUs: {e}"))?;
    if !status.success() {
        return Err(format!(
            "packaging the FMUs failed ({status}); run `cargo run --release -p fmu` in {}",
            root.display()
        ));
    }
    Ok(())
}

fn e(x: impl std::fmt::Debug) -> String {
    format!("{x:?}")
}

impl Fmu {
    pub fn load(model: &str) -> Result<Fmu, String> {
        Self::load_path(&fmu_dir().join(format!("{model}.fmu")), model)
    }

    /// Import the FMU file at `path` (its model is `model`).
    pub fn load_path(path: &Path, model: &str) -> Result<Fmu, String> {
        if !path.exists() {
            return Err(format!(
                "{} not found: run `cargo run --release -p fmu` first",
                path.display()
            ));
        }
        let import: Fmi2Import = fmi::import::from_path(path).map_err(e)?;
        let vars = import
            .model_description()
            .get_model_variables()
            .map(|v| (v.name.clone(), (v.value_reference, v.causality.to_string())))
            .collect();
        Ok(Fmu {
            import,
            vars,
            model: model.to_string(),
        })
    }

    /// The causality of `name` ("input", "output", "parameter", …).
    pub fn causality(&self, name: &str) -> Option<&str> {
        self.vars.get(name).map(|(_, c)| c.as_str())
    }

    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.vars
            .get(name)
            .map(|(vr, _)| *vr)
            .ok_or_else(|| format!("{}: no variable {name}", self.model))
    }

    /// Instantiate, set the parameters/start values, initialise at t = 0.
    pub fn start(
        &self,
        name: &str,
        params: &[(&str, Param)],
        stop: f64,
    ) -> Result<Instance<'_>, String> {
        let mut inst = self.initializing(name, params, 0.0, stop)?;
        inst.exit_initialization()?;
        Ok(inst)
    }

    /// Instantiate, enter initialisation mode at `start` and set the
    /// parameters/start values; the host may exchange inputs before
    /// [`Instance::exit_initialization`].
    pub fn initializing(
        &self,
        name: &str,
        params: &[(&str, Param)],
        start: f64,
        stop: f64,
    ) -> Result<Instance<'_>, String> {
        let mut inst = self.import.instantiate_cs(name, false, false).map_err(e)?;
        FmiInstance::enter_initialization_mode(&mut inst, None, start, Some(stop)).map_err(e)?;
        for (k, v) in params {
            let vr = self.vr(k)?;
            let set = match v {
                Param::Real(x) => inst.set_real(&[vr], &[*x]).map(|_| ()),
                Param::Bool(b) => inst.set_boolean(&[vr], &[i32::from(*b)]).map(|_| ()),
                Param::Str(s) => {
                    let c = CString::new(s.as_str()).map_err(e)?;
                    inst.set_string(&[vr], &[c]).map(|_| ())
                }
            };
            set.map_err(|err| {
                format!(
                    "{} instance {name}: setting {k} = {v:?} failed ({err:?}; the FMU's log says why)",
                    self.model
                )
            })?;
        }
        Ok(Instance {
            fmu: self,
            inst,
            t0: start,
            steps: 0,
            h: 0.0,
        })
    }
}

/// A running co-simulation instance.
pub struct Instance<'a> {
    fmu: &'a Fmu,
    inst: InstanceCS,
    /// Start of the current run of equal steps and how many were taken, so
    /// that communication points are t0 + k·h (not a sum of k rounded steps).
    t0: f64,
    steps: u64,
    h: f64,
}

impl Instance<'_> {
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), String> {
        let vr = self.fmu.vr(name)?;
        self.inst.set_real(&[vr], &[value]).map_err(e)?;
        Ok(())
    }

    pub fn get(&mut self, name: &str) -> Result<f64, String> {
        let vr = self.fmu.vr(name)?;
        let mut v = [0.0];
        self.inst.get_real(&[vr], &mut v).map_err(e)?;
        Ok(v[0])
    }

    /// The current communication point.
    pub fn t(&self) -> f64 {
        self.t0 + self.steps as f64 * self.h
    }

    pub fn step(&mut self, h: f64) -> Result<(), String> {
        let t = self.t();
        self.inst.do_step(t, h, true).map_err(e)?;
        // t0 + k·h while the step stays the same (k·h from the last change)
        if h != self.h {
            self.t0 = t;
            self.steps = 0;
            self.h = h;
        }
        self.steps += 1;
        Ok(())
    }

    /// Leave initialisation mode (after [`Fmu::initializing`]).
    pub fn exit_initialization(&mut self) -> Result<(), String> {
        FmiInstance::exit_initialization_mode(&mut self.inst).map_err(e)?;
        Ok(())
    }

    /// Terminate (the FMU flushes and closes its recording) and free.
    pub fn finish(mut self) -> Result<(), String> {
        FmiInstance::terminate(&mut self.inst).map_err(e)?;
        Ok(())
    }
}
