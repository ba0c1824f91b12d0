//! What `describe` writes for the `Probe` model, checked against what the table says by
//! hand: the GUID recomputed from the XML bytes, units in catalogue order with offsets
//! only where they exist, one SimpleType per quantity, the model structure's outputs and
//! initial unknowns, descriptions, and the generated documentation page.
use crate::probe;

use fmu_package::docpage::documentation_html;
use fmu_src::describe::{describe, guid};
use fmu_src::model_description::units::CATALOGUE;
use probe::*;
use sha2::{Digest, Sha256};

#[test]
fn the_guid_is_the_sha256_of_the_xml_with_an_empty_guid() {
    let md = describe::<Probe>().unwrap();
    let xml = md.to_xml().unwrap();
    let attr = format!("guid=\"{}\"", md.guid);
    assert_eq!(xml.matches(&attr).count(), 1);
    let unsigned = xml.replace(&attr, "guid=\"\"");
    let h: String = Sha256::digest(unsigned.as_bytes())
        .iter()
        .take(16)
        .map(|b| format!("{b:02x}"))
        .collect();
    let want = format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    );
    assert_eq!(md.guid, want);
    assert_eq!(guid::<Probe>(), want);
}

#[test]
fn units_come_in_catalogue_order_with_offsets_only_where_they_exist() {
    let md = describe::<Probe>().unwrap();
    let units = md.unit_definitions.unwrap().units;
    let names: Vec<&str> = units.iter().map(|u| u.name.as_str()).collect();
    let mut want = vec!["m", "m3", "m3/s", "K"];
    want.sort_by_key(|n| CATALOGUE.iter().position(|c| c.name == *n).unwrap());
    assert_eq!(names, want);
    let display = |unit: &str, du: &str| {
        units
            .iter()
            .find(|u| u.name == unit)
            .unwrap()
            .display_units
            .iter()
            .find(|d| d.name == du)
            .cloned()
            .unwrap()
    };
    let degc = display("K", "degC");
    assert_eq!(degc.offset.map(|x| x.0), Some(-273.15));
    assert_eq!(degc.factor.map(|x| x.0), Some(1.0));
    let mm = display("m", "mm");
    assert_eq!(mm.offset, None, "a zero offset is not written");
    assert_eq!(mm.factor.map(|x| x.0), Some(1000.0));
}

#[test]
fn one_simple_type_per_quantity() {
    let md = describe::<Probe>().unwrap();
    let types = md.type_definitions.clone().unwrap().simple_types;
    assert_eq!(types.len(), 1);
    assert_eq!(types[0].name, "Length");
    let real = types[0].real.as_ref().expect("a Real type");
    assert_eq!(real.unit.as_deref(), Some("m"));
    assert_eq!(real.display_unit.as_deref(), Some("mm"));
    let level = md.variable("level").unwrap().1;
    match &level.kind {
        fmu_src::model_description::VariableKind::Real(r) => {
            assert_eq!(r.declared_type.as_deref(), Some("Length"));
            assert_eq!(r.unit.as_deref(), Some("m"));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_model_structure_lists_outputs_and_the_calculated_ones_as_initial_unknowns() {
    let md = describe::<Probe>().unwrap();
    let index = |n: &str| {
        1 + md
            .model_variables
            .variables
            .iter()
            .position(|v| v.name == n)
            .unwrap() as u32
    };
    let listed = |l: &Option<fmu_src::model_description::UnknownList>| {
        let mut v: Vec<u32> = l
            .as_ref()
            .unwrap()
            .unknowns
            .iter()
            .map(|u| u.index)
            .collect();
        v.sort();
        v
    };
    let mut outputs: Vec<u32> = ["level", "y", "steps", "over", "version", "depth"]
        .iter()
        .map(|n| index(n))
        .collect();
    outputs.sort();
    assert_eq!(listed(&md.model_structure.outputs), outputs);
    // `version` is exact (its start is its value), `rate` is a local: neither is unknown
    let mut initial: Vec<u32> = ["level", "y", "steps", "over", "depth"]
        .iter()
        .map(|n| index(n))
        .collect();
    initial.sort();
    assert_eq!(listed(&md.model_structure.initial_unknowns), initial);
    let output = |n: &str| {
        md.model_structure
            .outputs
            .as_ref()
            .unwrap()
            .unknowns
            .iter()
            .find(|u| u.index == index(n))
            .unwrap()
    };
    assert_eq!(output("y").dependencies, Some(index("u").to_string()));
    let level = output("level");
    assert_eq!(
        level.dependencies.as_deref(),
        Some(""),
        "no direct feedthrough"
    );
}

#[test]
fn descriptions_starts_and_the_documentation_page_follow_the_table() {
    let md = describe::<Probe>().unwrap();
    let v = |n: &str| md.variable(n).unwrap().1.clone();
    assert_eq!(
        v("gain").description.as_deref(),
        Some("output gain: y = gain·u (<1 damps & >1 amplifies)")
    );
    assert_eq!(
        v("level").description,
        None,
        "no empty description attribute"
    );
    assert_eq!(v("version").start_text().as_deref(), Some("1"));
    assert_eq!(
        v("rate").start_text(),
        None,
        "a calculated local has no start"
    );
    assert_eq!(v("t_oil").start_text().as_deref(), Some("313.15"));
    let html = documentation_html::<Probe>();
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.contains("<h1>Probe</h1>"));
    assert!(html.contains("a test model that exercises the whole glue"));
    assert!(
        html.contains("(&lt;1 damps &amp; &gt;1 amplifies)"),
        "escaped"
    );
    assert!(!html.contains("(<1 damps"), "not raw");
    // a parameter row: name, type, variability, unit [display], start, range, description, vr
    assert!(html.contains(&format!("<tr><td><code>t_oil</code></td><td>Real</td><td>fixed</td><td>K [degC]</td><td class=\"num\">313.15</td><td>[250, 400]</td><td></td><td class=\"num\">{T_OIL}</td></tr>")), "{html}");
    assert!(html.contains(
        "<tr><th>Default experiment</th><td>0 s to 2 s, communication step 0.1 s</td></tr>"
    ));
    // grouped by what a variable is to the host, each group collapsible
    for group in [
        "<summary>Inputs (",
        "<summary>Outputs (",
        "<summary>Parameters (",
    ] {
        assert!(html.contains(group), "{group}: {html}");
    }
    // a calculated local states no start: its row's start cell is empty
    let rate = html.split("<code>rate</code>").nth(1).unwrap();
    assert!(rate.contains("</td><td class=\"num\"></td><td>"), "{rate}");
    // the marks the packager fills, and no text of the model's own (the default is empty)
    assert!(html.contains(fmu_package::docpage::STANDARD_MARK));
    assert!(html.contains(fmu_package::docpage::PLOT_MARK));
    assert!(!html.contains("About the model"));
}

#[test]
fn the_table_answers_by_name_and_reference() {
    use fmu_src::FmuModel;
    let t = Probe::build_table();
    assert_eq!(t.len(), 14);
    assert!(!t.is_empty());
    assert_eq!(t.by_name("t_oil").map(|v| v.vr), Some(T_OIL));
    assert_eq!(t.vr("depth"), DEPTH);
    assert_eq!(t.vr("gain"), GAIN);
    assert!(t.by_name("nothing").is_none());
    assert_eq!(t.get(LABEL).map(|v| v.name.as_str()), Some("label"));
    assert!(t.get(99).is_none());
}

#[test]
fn the_shared_table_lives_exactly_as_long_as_its_instances() {
    use fmu_src::{FmuModel, TableCache, TableHandle};
    use std::sync::atomic::{AtomicUsize, Ordering};
    static CACHE: TableCache<Probe> = TableCache::new();
    static BUILDS: AtomicUsize = AtomicUsize::new(0);
    let build = || {
        BUILDS.fetch_add(1, Ordering::SeqCst);
        Probe::build_table()
    };
    let a = TableHandle::acquire(&CACHE, build);
    let b = TableHandle::acquire(&CACHE, build);
    assert_eq!(
        BUILDS.load(Ordering::SeqCst),
        1,
        "the second instance shares the table"
    );
    drop(a);
    let c = TableHandle::acquire(&CACHE, build);
    assert_eq!(BUILDS.load(Ordering::SeqCst), 1, "still held by b");
    assert_eq!(c.len(), b.len());
    drop(b);
    drop(c);
    let d = TableHandle::acquire(&CACHE, build);
    assert_eq!(
        BUILDS.load(Ordering::SeqCst),
        2,
        "released with the last, built anew"
    );
    drop(d);
}
