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
//! Element names are matched with the prefixes `ssd:`, `ssc:`, `ssv:` and
//! `osp:` as the SSP standard's examples and our SSD write them.

use crate::host::Param;
use hard_xml::XmlRead;
use std::borrow::Cow;
use std::io::Read;
use std::path::{Path, PathBuf};

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:SystemStructureDescription")]
struct Ssd<'a> {
    #[xml(child = "ssd:System")]
    system: SystemEl<'a>,
    #[xml(child = "ssd:Units")]
    units: Option<UnitsEl<'a>>,
    #[xml(child = "ssd:DefaultExperiment")]
    experiment: Option<ExperimentEl>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:Units")]
struct UnitsEl<'a> {
    #[xml(child = "ssc:Unit")]
    list: Vec<UnitDefEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssc:Unit")]
struct UnitDefEl<'a> {
    #[xml(attr = "name")]
    name: Cow<'a, str>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:System")]
struct SystemEl<'a> {
    #[xml(child = "ssd:Elements")]
    elements: ElementsEl<'a>,
    #[xml(child = "ssd:Connections")]
    connections: Option<ConnectionsEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:Elements")]
struct ElementsEl<'a> {
    #[xml(child = "ssd:Component")]
    components: Vec<ComponentEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:Component")]
struct ComponentEl<'a> {
    #[xml(attr = "name")]
    name: Cow<'a, str>,
    #[xml(attr = "source")]
    source: Cow<'a, str>,
    #[xml(child = "ssd:Connectors")]
    connectors: Option<ConnectorsEl<'a>>,
    #[xml(child = "ssd:ParameterBindings")]
    bindings: Option<BindingsEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:Connectors")]
struct ConnectorsEl<'a> {
    #[xml(child = "ssd:Connector")]
    list: Vec<ConnectorEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:Connector")]
struct ConnectorEl<'a> {
    #[xml(attr = "name")]
    name: Cow<'a, str>,
    #[xml(attr = "kind")]
    kind: Cow<'a, str>,
    #[xml(child = "ssc:Real")]
    real: Option<UnitEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssc:Real")]
struct UnitEl<'a> {
    #[xml(attr = "unit")]
    unit: Option<Cow<'a, str>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:ParameterBindings")]
struct BindingsEl<'a> {
    #[xml(child = "ssd:ParameterBinding")]
    list: Vec<BindingEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:ParameterBinding")]
struct BindingEl<'a> {
    #[xml(child = "ssd:ParameterValues")]
    values: Option<ValuesEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:ParameterValues")]
struct ValuesEl<'a> {
    #[xml(child = "ssv:ParameterSet")]
    sets: Vec<SetEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssv:ParameterSet")]
struct SetEl<'a> {
    #[xml(child = "ssv:Parameters")]
    parameters: Option<ParametersEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssv:Parameters")]
struct ParametersEl<'a> {
    #[xml(child = "ssv:Parameter")]
    list: Vec<ParameterEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssv:Parameter")]
struct ParameterEl<'a> {
    #[xml(attr = "name")]
    name: Cow<'a, str>,
    #[xml(child = "ssv:Real")]
    real: Option<RealEl<'a>>,
    #[xml(child = "ssv:Boolean")]
    boolean: Option<BooleanEl<'a>>,
    #[xml(child = "ssv:String")]
    string: Option<StringEl<'a>>,
}

/// `<ssv:Boolean value=…/>` and `<ssv:String value=…/>`.
macro_rules! value_element {
    ($name:ident, $tag:literal) => {
        #[derive(XmlRead, Debug)]
        #[xml(tag = $tag)]
        struct $name<'a> {
            #[xml(attr = "value")]
            value: Cow<'a, str>,
        }
    };
}
#[derive(XmlRead, Debug)]
#[xml(tag = "ssv:Real")]
struct RealEl<'a> {
    #[xml(attr = "value")]
    value: Cow<'a, str>,
    #[xml(attr = "unit")]
    unit: Option<Cow<'a, str>>,
}
value_element!(BooleanEl, "ssv:Boolean");
value_element!(StringEl, "ssv:String");

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:Connections")]
struct ConnectionsEl<'a> {
    #[xml(child = "ssd:Connection")]
    list: Vec<ConnectionEl<'a>>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:Connection")]
struct ConnectionEl<'a> {
    #[xml(attr = "startElement")]
    start_element: Option<Cow<'a, str>>,
    #[xml(attr = "startConnector")]
    start_connector: Cow<'a, str>,
    #[xml(attr = "endElement")]
    end_element: Option<Cow<'a, str>>,
    #[xml(attr = "endConnector")]
    end_connector: Cow<'a, str>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:DefaultExperiment")]
struct ExperimentEl {
    #[xml(attr = "startTime")]
    start: Option<f64>,
    #[xml(attr = "stopTime")]
    stop: Option<f64>,
    #[xml(child = "ssd:Annotations")]
    annotations: Option<AnnotationsEl>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssd:Annotations")]
struct AnnotationsEl {
    #[xml(child = "ssc:Annotation")]
    list: Vec<AnnotationEl>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "ssc:Annotation")]
struct AnnotationEl {
    #[xml(child = "osp:Algorithm")]
    algorithm: Option<AlgorithmEl>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "osp:Algorithm")]
struct AlgorithmEl {
    #[xml(child = "osp:FixedStepAlgorithm")]
    fixed: Option<FixedStepEl>,
}

#[derive(XmlRead, Debug)]
#[xml(tag = "osp:FixedStepAlgorithm")]
struct FixedStepEl {
    #[xml(attr = "baseStepSize")]
    step: f64,
}

/// One FMU of the system.
pub struct Component {
    pub name: String,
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

/// Read `ssp` (a zip archive) and extract its FMUs into `dir`.
pub fn load(ssp: &Path, dir: &Path) -> Result<System, String> {
    let file = std::fs::File::open(ssp).map_err(|e| format!("{}: {e}", ssp.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", ssp.display()))?;
    let mut text = String::new();
    zip.by_name("SystemStructure.ssd")
        .map_err(|e| format!("{}: SystemStructure.ssd: {e}", ssp.display()))?
        .read_to_string(&mut text)
        .map_err(|e| e.to_string())?;
    let ssd = Ssd::from_str(&text).map_err(|e| format!("SystemStructure.ssd: {e}"))?;
    let units: Vec<&str> = ssd
        .units
        .iter()
        .flat_map(|u| u.list.iter())
        .map(|u| u.name.as_ref())
        .collect();
    let defined = |what: String, unit: Option<&str>| match unit {
        Some(u) if !units.contains(&u) => Err(format!(
            "{what}: unit '{u}' is not defined in the SSD's <Units>"
        )),
        _ => Ok(()),
    };
    let mut components = Vec::new();
    let mut connectors = Vec::new();
    for c in &ssd.system.elements.components {
        let stem = Path::new(c.source.as_ref())
            .file_stem()
            .and_then(|s| s.to_str())
            .ok_or_else(|| format!("component {}: bad source '{}'", c.name, c.source))?;
        let fmu = dir.join(format!("{}.{stem}.fmu", c.name));
        let mut entry = zip
            .by_name(&c.source)
            .map_err(|e| format!("component {}: {} {e}", c.name, c.source))?;
        let mut out = std::fs::File::create(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        std::io::copy(&mut entry, &mut out).map_err(|e| e.to_string())?;
        let params = bindings(c)?;
        for p in parameters(c) {
            let unit = p.real.as_ref().and_then(|r| r.unit.as_deref());
            defined(format!("parameter {}.{}", c.name, p.name), unit)?;
        }
        let list: Vec<(String, String, Option<String>)> = c
            .connectors
            .iter()
            .flat_map(|k| k.list.iter())
            .map(|k| {
                let unit = k.real.as_ref().and_then(|r| r.unit.as_deref());
                (
                    k.name.to_string(),
                    k.kind.to_string(),
                    unit.map(String::from),
                )
            })
            .collect();
        for (name, _, unit) in &list {
            defined(format!("connector {}.{name}", c.name), unit.as_deref())?;
        }
        components.push(Component {
            name: c.name.to_string(),
            fmu,
            model: stem.to_string(),
            params,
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
    if let Some(x) = &ssd.experiment {
        system.start = x.start.unwrap_or(0.0);
        system.stop = x.stop.unwrap_or(1.0);
        system.step = x
            .annotations
            .iter()
            .flat_map(|a| a.list.iter())
            .filter_map(|a| a.algorithm.as_ref()?.fixed.as_ref())
            .map(|f| f.step)
            .next();
    }
    let connector = |ci: usize, name: &str| {
        connectors[ci]
            .iter()
            .find(|(n, _, _)| n == name)
            .map(|(_, k, u)| (k.as_str(), u.clone()))
    };
    for k in ssd.system.connections.iter().flat_map(|c| c.list.iter()) {
        let what = format!(
            "connection {}.{} -> {}.{}",
            k.start_element.as_deref().unwrap_or(""),
            k.start_connector,
            k.end_element.as_deref().unwrap_or(""),
            k.end_connector
        );
        let ends = [
            (&k.start_element, &k.start_connector, "output"),
            (&k.end_element, &k.end_connector, "input"),
        ];
        let mut found = Vec::new();
        for (el, cn, kind) in ends {
            let el = el
                .as_deref()
                .ok_or_else(|| format!("{what}: names no element"))?;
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

/// Every `<ssv:Parameter>` bound to component `c`.
fn parameters<'b, 'a>(c: &'b ComponentEl<'a>) -> impl Iterator<Item = &'b ParameterEl<'a>> + 'b {
    c.bindings
        .iter()
        .flat_map(|b| b.list.iter())
        .filter_map(|b| b.values.as_ref())
        .flat_map(|v| v.sets.iter())
        .filter_map(|s| s.parameters.as_ref())
        .flat_map(|p| p.list.iter())
}

fn bindings(c: &ComponentEl) -> Result<Vec<(String, Param)>, String> {
    let mut out = Vec::new();
    for p in parameters(c) {
        let bad = || format!("parameter {}.{}: no value it can read", c.name, p.name);
        let value = if let Some(v) = &p.real {
            Param::Real(v.value.trim().parse().map_err(|_| bad())?)
        } else if let Some(v) = &p.boolean {
            Param::Bool(matches!(v.value.trim(), "true" | "1"))
        } else if let Some(v) = &p.string {
            Param::Str(v.value.to_string())
        } else {
            return Err(bad());
        };
        out.push((p.name.to_string(), value));
    }
    Ok(out)
}
