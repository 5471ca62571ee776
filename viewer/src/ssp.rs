//! The coupled system of an SSP archive (`target/fmu/NCAxis.ssp`): its
//! components with their parameter bindings, connections and default
//! experiment, read from `SystemStructure.ssd` — the file the fmpy and
//! libcosim runs load — so the Rust demo runs exactly the shipped system.
//!
//! Checked here: every connection joins declared connectors of named
//! components, output to input, in the same unit; every input connector is
//! driven by exactly one connection; units are defined in `<Units>`;
//! connectors name FMU variables of the declared causality. (`scripts/
//! ssp_system.py` also checks units against the FMUs' own and the schema.)
//! Elements are matched by namespace, so an SSD written with other prefixes
//! or a default namespace reads the same. Parameter bindings may be inline
//! or `.ssv` files of the archive (`source`, with `prefix`).

use crate::host::Param;
use roxmltree::Node;
use std::io::Read;
use std::path::{Path, PathBuf};

/// The SSP 1.0 namespaces. Elements are matched by namespace and local
/// name, so any prefixes (or a default namespace) read the same.
const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// The child elements of `n` named `{ns}local`.
fn kids<'a, 'i>(
    n: Node<'a, 'i>,
    ns: &'a str,
    local: &'a str,
) -> impl Iterator<Item = Node<'a, 'i>> {
    n.children().filter(move |c| {
        c.is_element() && c.tag_name().name() == local && c.tag_name().namespace() == Some(ns)
    })
}

fn kid<'a, 'i>(n: Node<'a, 'i>, ns: &'a str, local: &'a str) -> Option<Node<'a, 'i>> {
    kids(n, ns, local).next()
}

/// Line of `n` in its file, for messages.
fn line(n: Node) -> u32 {
    n.document().text_pos_at(n.range().start).row
}

fn attr<'a>(n: Node<'a, '_>, name: &str, file: &str) -> Result<&'a str, String> {
    n.attribute(name).ok_or_else(|| {
        format!(
            "{file} line {}: <{}> has no attribute '{name}'",
            line(n),
            n.tag_name().name()
        )
    })
}

fn number(n: Node, name: &str, file: &str) -> Result<Option<f64>, String> {
    n.attribute(name)
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| format!("{file} line {}: {name}=\"{v}\" is not a number", line(n)))
        })
        .transpose()
}

/// A parameter of a binding: name, value, unit (of a Real).
struct ParamValue {
    name: String,
    value: Param,
    unit: Option<String>,
}

/// The `<ssv:Parameter>`s of one `<ssv:ParameterSet>`, names prefixed.
fn parameter_set(
    set: Node,
    prefix: &str,
    comp: &str,
    file: &str,
) -> Result<Vec<ParamValue>, String> {
    let mut out = Vec::new();
    for ps in kids(set, SSV, "Parameters") {
        for p in kids(ps, SSV, "Parameter") {
            let name = format!("{prefix}{}", attr(p, "name", file)?);
            let bad = || {
                format!(
                    "{file} line {}: parameter {comp}.{name}: no Real, Integer, Boolean or String value it can read",
                    line(p)
                )
            };
            let value_of = |el: Node| -> Result<String, String> {
                el.attribute("value")
                    .map(|v| v.trim().to_string())
                    .ok_or_else(bad)
            };
            let (value, unit) = if let Some(v) = kid(p, SSV, "Real") {
                let x = value_of(v)?.parse::<f64>().map_err(|_| bad())?;
                (Param::Real(x), v.attribute("unit").map(str::to_string))
            } else if let Some(v) = kid(p, SSV, "Integer") {
                let x = value_of(v)?.parse::<i64>().map_err(|_| bad())?;
                (Param::Real(x as f64), None)
            } else if let Some(v) = kid(p, SSV, "Boolean") {
                (
                    Param::Bool(matches!(value_of(v)?.as_str(), "true" | "1")),
                    None,
                )
            } else if let Some(v) = kid(p, SSV, "String") {
                (Param::Str(value_of(v)?), None)
            } else {
                return Err(bad());
            };
            out.push(ParamValue { name, value, unit });
        }
    }
    Ok(out)
}

/// An entry of the archive as text.
fn archive_text(
    zip: &mut zip::ZipArchive<std::fs::File>,
    ssp: &Path,
    name: &str,
) -> Result<String, String> {
    let mut text = String::new();
    zip.by_name(name)
        .map_err(|e| format!("{}: {name}: {e}", ssp.display()))?
        .read_to_string(&mut text)
        .map_err(|e| format!("{}: {name}: {e}", ssp.display()))?;
    Ok(text)
}

/// Every parameter bound to component `c`: inline `<ssd:ParameterValues>`
/// or an `.ssv` file of the archive named by `source`.
fn bindings(
    c: Node,
    comp: &str,
    file: &str,
    zip: &mut zip::ZipArchive<std::fs::File>,
    ssp: &Path,
) -> Result<Vec<ParamValue>, String> {
    let mut out = Vec::new();
    for pb in kids(c, SSD, "ParameterBindings").flat_map(|b| kids(b, SSD, "ParameterBinding")) {
        let prefix = pb.attribute("prefix").unwrap_or("");
        if let Some(src) = pb.attribute("source") {
            let name = src.trim_start_matches("./");
            let text = archive_text(zip, ssp, name)?;
            let doc = roxmltree::Document::parse(&text).map_err(|e| format!("{name}: {e}"))?;
            let root = doc.root_element();
            if root.tag_name().name() != "ParameterSet" || root.tag_name().namespace() != Some(SSV)
            {
                return Err(format!(
                    "{name}: the root element is not an ssv:ParameterSet"
                ));
            }
            out.extend(parameter_set(root, prefix, comp, name)?);
        }
        for set in kids(pb, SSD, "ParameterValues").flat_map(|v| kids(v, SSV, "ParameterSet")) {
            out.extend(parameter_set(set, prefix, comp, file)?);
        }
    }
    Ok(out)
}

/// One FMU of the system.
pub struct Component {
    pub name: String,
    /// Its `source` in the SSD (`resources/FeedAxis.fmu`), for messages.
    pub source: String,
    /// The extracted `.fmu` file.
    pub fmu: PathBuf,
    /// Its model name (the file stem: `resources/ServoValve.fmu` → ServoValve).
    pub model: String,
    pub params: Vec<(String, Param)>,
    /// Declared connectors: (name, kind).
    pub connectors: Vec<(String, String)>,
}

/// `from.1` of component `from.0` drives input `to.1` of component `to.0`.
pub struct Connection {
    pub from: (usize, String),
    pub to: (usize, String),
}

/// The system as the engines run it.
pub struct System {
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub start: f64,
    pub stop: f64,
    pub step: Option<f64>,
}

impl System {
    /// Each connector against the FMU's own variables: present, and an
    /// input or output as declared.
    pub fn check_against(&self, fmus: &[crate::host::Fmu]) -> Result<(), String> {
        for (c, fmu) in self.components.iter().zip(fmus) {
            for (name, kind) in &c.connectors {
                match fmu.causality(name) {
                    None => {
                        return Err(format!(
                            "connector {}.{name}: {}.fmu has no variable '{name}'",
                            c.name, c.model
                        ))
                    }
                    Some(k) if (kind == "input" || kind == "output") && k != kind => {
                        return Err(format!(
                            "connector {}.{name}: declared {kind} but {name} is {k} in {}.fmu",
                            c.name, c.model
                        ))
                    }
                    _ => {}
                }
            }
        }
        Ok(())
    }

    pub fn index(&self, name: &str) -> Result<usize, String> {
        self.components
            .iter()
            .position(|c| c.name == name)
            .ok_or_else(|| format!("the SSP has no component '{name}'"))
    }
}

/// Read `ssp`, import its FMUs (unpacked by the host, the extracted archives
/// removed) and check the connectors against the FMUs' own variables.
pub fn load_with_fmus(ssp: &Path) -> Result<(System, Vec<crate::host::Fmu>), String> {
    static N: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let tmp = std::env::temp_dir().join(format!(
        "hydroservo-ssp-{}-{}",
        std::process::id(),
        N.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
    ));
    std::fs::create_dir_all(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let loaded = load(ssp, &tmp).and_then(|sys| {
        let fmus = sys
            .components
            .iter()
            .map(|c| {
                crate::host::Fmu::load_path(&c.fmu, &c.model)
                    // the message names the archive's entry, not our unpacked copy
                    .map_err(|e| {
                        format!(
                            "component {} ({}): {}",
                            c.name,
                            c.source,
                            e.replace(&c.fmu.display().to_string(), &c.source)
                        )
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        sys.check_against(&fmus)?;
        Ok((sys, fmus))
    });
    let _ = std::fs::remove_dir_all(&tmp);
    loaded.map_err(|e| format!("{}: {e}", ssp.display()))
}

/// Read `ssp` (a zip archive) and extract its FMUs into `dir`.
pub fn load(ssp: &Path, dir: &Path) -> Result<System, String> {
    let file = std::fs::File::open(ssp).map_err(|e| format!("{}: {e}", ssp.display()))?;
    let mut zip = zip::ZipArchive::new(file)
        .map_err(|e| format!("{}: not an SSP archive ({e})", ssp.display()))?;
    let f = "SystemStructure.ssd";
    let text = archive_text(&mut zip, ssp, f)?;
    let doc = roxmltree::Document::parse(&text).map_err(|e| format!("{f}: {e}"))?;
    let root = doc.root_element();
    if root.tag_name().name() != "SystemStructureDescription"
        || root.tag_name().namespace() != Some(SSD)
    {
        return Err(format!(
            "{f}: the root element is not an ssd:SystemStructureDescription of namespace {SSD}"
        ));
    }
    let sys_el = kid(root, SSD, "System").ok_or_else(|| format!("{f}: no <System>"))?;
    let units: Vec<&str> = kids(root, SSD, "Units")
        .flat_map(|u| kids(u, SSC, "Unit"))
        .filter_map(|u| u.attribute("name"))
        .collect();
    let defined = |what: String, unit: Option<&str>| match unit {
        Some(u) if !units.contains(&u) => Err(format!(
            "{what}: unit '{u}' is not defined in the SSD's <Units>"
        )),
        _ => Ok(()),
    };
    let mut components = Vec::new();
    let mut connectors = Vec::new();
    for c in kids(sys_el, SSD, "Elements").flat_map(|e| kids(e, SSD, "Component")) {
        let name = attr(c, "name", f)?.to_string();
        let source = attr(c, "source", f)?;
        let entry_name = source.trim_start_matches("./");
        let stem = Path::new(entry_name)
            .file_stem()
            .and_then(|s| s.to_str())
            .ok_or_else(|| format!("component {name}: bad source '{source}'"))?
            .to_string();
        let fmu = dir.join(format!("{name}.{stem}.fmu"));
        {
            let mut entry = zip
                .by_name(entry_name)
                .map_err(|e| format!("component {name}: {source}: {e}"))?;
            let mut out =
                std::fs::File::create(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
            std::io::copy(&mut entry, &mut out).map_err(|e| format!("{}: {e}", fmu.display()))?;
        }
        let bound = bindings(c, &name, f, &mut zip, ssp)?;
        for p in &bound {
            defined(format!("parameter {name}.{}", p.name), p.unit.as_deref())?;
        }
        let mut list: Vec<(String, String, Option<String>)> = Vec::new();
        for k in kids(c, SSD, "Connectors").flat_map(|k| kids(k, SSD, "Connector")) {
            let unit = kid(k, SSC, "Real").and_then(|r| r.attribute("unit"));
            let cname = attr(k, "name", f)?.to_string();
            defined(format!("connector {name}.{cname}"), unit)?;
            list.push((
                cname,
                attr(k, "kind", f)?.to_string(),
                unit.map(String::from),
            ));
        }
        components.push(Component {
            source: source.to_string(),
            name,
            fmu,
            model: stem,
            params: bound.into_iter().map(|p| (p.name, p.value)).collect(),
            connectors: list
                .iter()
                .map(|(n, k, _)| (n.clone(), k.clone()))
                .collect(),
        });
        connectors.push(list);
    }
    let mut system = System {
        components,
        connections: Vec::new(),
        start: 0.0,
        stop: 1.0,
        step: None,
    };
    if let Some(x) = kid(root, SSD, "DefaultExperiment") {
        system.start = number(x, "startTime", f)?.unwrap_or(0.0);
        system.stop = number(x, "stopTime", f)?.unwrap_or(1.0);
        let fixed = kids(x, SSD, "Annotations")
            .flat_map(|a| kids(a, SSC, "Annotation"))
            .flat_map(|a| kids(a, OSP, "Algorithm"))
            .flat_map(|a| kids(a, OSP, "FixedStepAlgorithm"))
            .next();
        if let Some(fs) = fixed {
            system.step = number(fs, "baseStepSize", f)?;
        }
    }
    if system.stop.is_nan() || system.stop <= system.start {
        return Err(format!(
            "{f}: DefaultExperiment stopTime {} is not after startTime {}",
            system.stop, system.start
        ));
    }
    let connector = |ci: usize, name: &str| {
        connectors[ci]
            .iter()
            .find(|(n, _, _)| n == name)
            .map(|(_, k, u)| (k.as_str(), u.clone()))
    };
    for k in kids(sys_el, SSD, "Connections").flat_map(|c| kids(c, SSD, "Connection")) {
        let (se, sc) = (k.attribute("startElement"), attr(k, "startConnector", f)?);
        let (ee, ec) = (k.attribute("endElement"), attr(k, "endConnector", f)?);
        let what = format!(
            "connection {}.{sc} -> {}.{ec}",
            se.unwrap_or(""),
            ee.unwrap_or("")
        );
        let mut found = Vec::new();
        for (el, cn, kind) in [(se, sc, "output"), (ee, ec, "input")] {
            let el = el.ok_or_else(|| format!("{what}: names no element"))?;
            let ci = system.index(el).map_err(|e| format!("{what}: {e}"))?;
            let (k_kind, unit) = connector(ci, cn)
                .ok_or_else(|| format!("{what}: '{el}' has no connector '{cn}'"))?;
            if k_kind != kind {
                return Err(format!("{what}: {el}.{cn} is an {k_kind}, not an {kind}"));
            }
            found.push((ci, cn.to_string(), unit));
        }
        if found[0].2 != found[1].2 {
            return Err(format!(
                "unit mismatch: {what} joins {:?} to {:?}",
                found[0].2, found[1].2
            ));
        }
        let to = found.pop().map(|(c, n, _)| (c, n));
        let from = found.pop().map(|(c, n, _)| (c, n));
        if let (Some(from), Some(to)) = (from, to) {
            system.connections.push(Connection { from, to });
        }
    }
    for (ci, list) in connectors.iter().enumerate() {
        for (name, kind, _) in list.iter().filter(|(_, k, _)| k == "input") {
            let n = system
                .connections
                .iter()
                .filter(|c| c.to.0 == ci && &c.to.1 == name)
                .count();
            if n != 1 {
                return Err(format!(
                    "{} connection(s) drive the {kind} connector {}.{name}: exactly one must (missing connection?)",
                    n, system.components[ci].name
                ));
            }
        }
    }
    Ok(system)
}

#[cfg(test)]
#[path = "ssp_tests.rs"]
mod tests;
