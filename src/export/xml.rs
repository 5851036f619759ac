//! modelDescription.xml, generated with quick-xml from the model's declaration.

use super::guid::interface_guid;
use super::units::{base_unit, BASE_NAMES};
use crate::models::variables::{
    Causality, DependencyKind, LogCategory, ModelInfo, VarType, LOG_CATEGORIES,
};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use std::io::Cursor;

/// A number as the shortest text that reads back to the same `f64`.
pub fn num(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else {
        format!("{x}")
    }
}

fn join(vrs: &[u32]) -> String {
    vrs.iter()
        .map(|vr| (vr + 1).to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// Units used by the model, in first-use order.
pub fn used_units(info: &ModelInfo) -> Vec<&'static str> {
    let mut units: Vec<&'static str> = Vec::new();
    for u in info.variables.iter().filter_map(|v| v.unit) {
        if !units.contains(&u) {
            units.push(u);
        }
    }
    units
}

pub(super) type W = Writer<Cursor<Vec<u8>>>;

fn start<'a>(name: &'a str, attrs: &[(&str, &str)]) -> BytesStart<'a> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, *v));
    }
    e
}

pub(super) fn empty(w: &mut W, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    w.write_event(Event::Empty(start(name, attrs)))
}

pub(super) fn open(w: &mut W, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    w.write_event(Event::Start(start(name, attrs)))
}

/// A ModelStructure list: one `<Unknown>` per (value reference, dependencies, their kinds);
/// the index is the 1-based position in ModelVariables, which is the value reference plus one.
/// `dependenciesKind` is written only where some dependency is not `dependent` (absent, the
/// standard's default is that every dependency is `dependent`).
fn unknowns(
    w: &mut W,
    list: &str,
    items: &[(u32, &[u32], &[DependencyKind])],
) -> std::io::Result<()> {
    open(w, list, &[])?;
    for (vr, depends, kinds) in items {
        let index = (vr + 1).to_string();
        let deps = join(depends);
        let mut attrs = vec![("index", index.as_str()), ("dependencies", deps.as_str())];
        let special = kinds.iter().any(|k| *k != DependencyKind::Dependent);
        let kinds = kinds
            .iter()
            .map(|k| k.xml_name())
            .collect::<Vec<_>>()
            .join(" ");
        if special {
            attrs.push(("dependenciesKind", &kinds));
        }
        empty(w, "Unknown", &attrs)?;
    }
    close(w, list)
}

pub(super) fn close(w: &mut W, name: &str) -> std::io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
}

pub fn model_description(info: &ModelInfo) -> String {
    render(info).expect("writing XML into memory cannot fail")
}

fn render(info: &ModelInfo) -> std::io::Result<String> {
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let version = env!("CARGO_PKG_VERSION");
    let tool = format!("ur10e_fmu {version}");
    let guid = interface_guid(info);
    open(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0"),
            ("modelName", info.identifier),
            ("guid", &guid),
            ("description", info.description),
            ("version", version),
            ("generationTool", &tool),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ],
    )?;
    // The same library serves both interfaces (schema order: ModelExchange first).
    let no_completed_step = (!info.me.needs_completed_integrator_step).to_string();
    let provides = if info.directional_derivatives {
        "true"
    } else {
        "false"
    };
    empty(
        &mut w,
        "ModelExchange",
        &[
            ("modelIdentifier", info.identifier),
            ("needsExecutionTool", "false"),
            ("completedIntegratorStepNotNeeded", &no_completed_step),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", provides),
        ],
    )?;
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", info.identifier),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", provides),
        ],
    )?;
    open(&mut w, "UnitDefinitions", &[])?;
    for unit in used_units(info) {
        open(&mut w, "Unit", &[("name", unit)])?;
        let exps =
            base_unit(unit).unwrap_or_else(|| panic!("unit {unit} has no base-unit definition"));
        let texts: Vec<(&str, String)> = BASE_NAMES
            .iter()
            .zip(exps)
            .filter(|(_, e)| *e != 0)
            .map(|(n, e)| (*n, e.to_string()))
            .collect();
        let attrs: Vec<(&str, &str)> = texts.iter().map(|(n, e)| (*n, e.as_str())).collect();
        empty(&mut w, "BaseUnit", &attrs)?;
        close(&mut w, "Unit")?;
    }
    close(&mut w, "UnitDefinitions")?;
    open(&mut w, "LogCategories", &[])?;
    for LogCategory { name, description } in LOG_CATEGORIES {
        empty(
            &mut w,
            "Category",
            &[("name", name), ("description", description)],
        )?;
    }
    close(&mut w, "LogCategories")?;
    let tolerance = info.default_tolerance.map(num);
    let mut experiment = vec![("startTime", "0"), ("stopTime", "5")];
    if let Some(t) = &tolerance {
        experiment.push(("tolerance", t));
    }
    experiment.push(("stepSize", "0.001"));
    empty(&mut w, "DefaultExperiment", &experiment)?;
    open(&mut w, "ModelVariables", &[])?;
    for v in &info.variables {
        let vr = v.vr.to_string();
        let mut attrs: Vec<(&str, &str)> = vec![("name", &v.name), ("valueReference", &vr)];
        if !v.description.is_empty() {
            attrs.push(("description", &v.description));
        }
        attrs.push(("causality", v.causality.xml_name()));
        attrs.push(("variability", v.variability.xml_name()));
        open(&mut w, "ScalarVariable", &attrs)?;
        let start = v.start.map(|x| match v.ty {
            VarType::Boolean => (if x != 0.0 { "true" } else { "false" }).to_string(),
            VarType::Integer => (x as i64).to_string(),
            VarType::Real => num(x),
        });
        let bound = |x: Option<f64>| {
            x.map(|x| match v.ty {
                VarType::Integer => (x as i64).to_string(),
                _ => num(x),
            })
        };
        let (min, max) = (bound(v.min), bound(v.max));
        let mut t: Vec<(&str, &str)> = Vec::new();
        if let Some(u) = v.unit {
            t.push(("unit", u));
        }
        let derivative = info.derivative_of(v.vr).map(|s| (s + 1).to_string());
        if let Some(d) = &derivative {
            t.push(("derivative", d));
        }
        if v.ty != VarType::Boolean {
            if let Some(m) = &min {
                t.push(("min", m));
            }
            if let Some(m) = &max {
                t.push(("max", m));
            }
        }
        if let Some(s) = &start {
            t.push(("start", s));
        }
        empty(&mut w, v.ty.xml_name(), &t)?;
        close(&mut w, "ScalarVariable")?;
    }
    close(&mut w, "ModelVariables")?;
    open(&mut w, "ModelStructure", &[])?;
    let outputs: Vec<_> = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let out: Vec<_> = outputs
        .iter()
        .map(|v| (v.vr, &v.depends[..], &[][..]))
        .collect();
    unknowns(&mut w, "Outputs", &out)?;
    if !info.me.states.is_empty() {
        let der: Vec<_> = info
            .me
            .states
            .iter()
            .map(|s| (s.derivative, &s.depends[..], &s.kinds[..]))
            .collect();
        unknowns(&mut w, "Derivatives", &der)?;
    }
    let init: Vec<_> = outputs
        .iter()
        .map(|v| (v.vr, &v.initial_depends[..], &[][..]))
        .collect();
    unknowns(&mut w, "InitialUnknowns", &init)?;
    close(&mut w, "ModelStructure")?;
    close(&mut w, "fmiModelDescription")?;
    let mut text = String::from_utf8(w.into_inner().into_inner()).expect("quick-xml writes UTF-8");
    text.push('\n');
    Ok(text)
}
