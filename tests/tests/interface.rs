//! The generated interface under review, for every FMU of the registry as `make fmu`
//! packaged it: snapshots of each modelDescription.xml, value references append-only, XML
//! that validates against our rules and reads back, and deterministic .fmu archives.
//!
//! After an intended interface change: `make fmu`, then
//! `UPDATE_SNAPSHOTS=1 cargo test --release -p integration-tests --test interface`, and review
//! the diff of `tests/snapshots/`.
use integration_tests::{registry, Registered, Unpacked, UnpackedExt};
use model_description::ModelDescription;
use std::io::Read;
use std::path::PathBuf;

fn snapshots() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("snapshots")
}

/// Each registered FMU with its packaged modelDescription.xml.
fn all() -> Vec<(Registered, String)> {
    registry()
        .into_iter()
        .map(|r| {
            let mut z = zip::ZipArchive::new(std::fs::File::open(r.packaged()).unwrap()).unwrap();
            let mut xml = String::new();
            z.by_name("modelDescription.xml")
                .unwrap()
                .read_to_string(&mut xml)
                .unwrap();
            (r, xml)
        })
        .collect()
}

#[test]
fn every_snapshot_belongs_to_a_registered_fmu() {
    let ids: Vec<String> = registry().into_iter().map(|r| r.id).collect();
    for f in std::fs::read_dir(snapshots()).unwrap() {
        let name = f.unwrap().file_name().into_string().unwrap();
        let id = name.split('.').next().unwrap().to_string();
        assert!(
            ids.contains(&id),
            "snapshot {name} of an FMU the registry no longer has"
        );
    }
    assert!(ids.len() >= 4, "{ids:?}");
}

/// Each registered FMU's FMI 3.0 twin (`fmi3/` beside it) with its modelDescription.xml.
fn all3() -> Vec<(Registered, String)> {
    registry()
        .into_iter()
        .map(|r| {
            let p = r.packaged();
            let p3 = p
                .parent()
                .unwrap()
                .join("fmi3")
                .join(p.file_name().unwrap());
            let mut z = zip::ZipArchive::new(
                std::fs::File::open(&p3).unwrap_or_else(|e| panic!("{}: {e}", p3.display())),
            )
            .unwrap();
            let mut xml = String::new();
            z.by_name("modelDescription.xml")
                .unwrap()
                .read_to_string(&mut xml)
                .unwrap();
            (r, xml)
        })
        .collect()
}

#[test]
fn fmi3_model_descriptions_match_their_snapshots() {
    let update = std::env::var("UPDATE_SNAPSHOTS").is_ok();
    for (e, xml) in all3() {
        assert!(xml.contains("fmiVersion=\"3.0\""), "{}", e.id);
        let path = snapshots().join(format!("{}.fmi3.xml", e.id));
        if update {
            std::fs::write(&path, &xml).unwrap();
            continue;
        }
        let old = std::fs::read_to_string(&path)
            .unwrap_or_else(|_| panic!("{} missing: UPDATE_SNAPSHOTS=1", path.display()));
        let first = old.lines().zip(xml.lines()).position(|(a, b)| a != b);
        assert!(
            old == xml,
            "{}: the FMI 3.0 interface changed (first difference at line {}): review it and run UPDATE_SNAPSHOTS=1",
            e.id,
            first.map_or(0, |f| f + 1)
        );
    }
}

#[test]
fn model_descriptions_match_their_snapshots() {
    let update = std::env::var("UPDATE_SNAPSHOTS").is_ok();
    for (e, xml) in all() {
        let path = snapshots().join(format!("{}.xml", e.id));
        if update {
            std::fs::write(&path, &xml).unwrap();
            continue;
        }
        let old = std::fs::read_to_string(&path)
            .unwrap_or_else(|_| panic!("{} missing: UPDATE_SNAPSHOTS=1", path.display()));
        if old != xml {
            let first = old
                .lines()
                .zip(xml.lines())
                .position(|(a, b)| a != b)
                .unwrap_or(0);
            panic!(
                "{}: the interface changed (first difference at line {}):\n- {}\n+ {}\nreview it and run UPDATE_SNAPSHOTS=1 cargo test --release -p integration-tests --test interface",
                e.id,
                first + 1,
                old.lines().nth(first).unwrap_or(""),
                xml.lines().nth(first).unwrap_or("")
            );
        }
    }
}

#[test]
fn value_references_are_append_only() {
    // Every (vr, name, type) ever released must stay: a host's saved configuration,
    // parameter sets and SSP connections address variables by these.
    let update = std::env::var("UPDATE_SNAPSHOTS").is_ok();
    for (e, xml) in all() {
        let md = ModelDescription::from_xml(&xml).unwrap();
        let now: Vec<String> = md
            .model_variables
            .variables
            .iter()
            .map(|v| format!("{} {} {}", v.value_reference, v.name, kind(&v.kind)))
            .collect();
        let path = snapshots().join(format!("{}.vrs", e.id));
        let released = std::fs::read_to_string(&path).unwrap_or_default();
        for line in released.lines().filter(|l| !l.is_empty()) {
            assert!(
                now.iter().any(|n| n == line),
                "{}: released variable '{line}' was removed or renumbered",
                e.id
            );
        }
        if update {
            let mut all: Vec<String> = released
                .lines()
                .filter(|l| !l.is_empty())
                .map(str::to_string)
                .collect();
            for n in &now {
                if !all.contains(n) {
                    all.push(n.clone());
                }
            }
            std::fs::write(&path, all.join("\n") + "\n").unwrap();
        } else {
            for n in &now {
                assert!(
                    released.lines().any(|l| l == n),
                    "{}: new variable '{n}' not yet recorded: UPDATE_SNAPSHOTS=1",
                    e.id
                );
            }
        }
    }
}

fn kind(k: &model_description::VariableKind) -> &'static str {
    match k {
        model_description::VariableKind::Real(_) => "Real",
        model_description::VariableKind::Integer(_) => "Integer",
        model_description::VariableKind::Boolean(_) => "Boolean",
        model_description::VariableKind::String(_) => "String",
        model_description::VariableKind::Enumeration(_) => "Enumeration",
    }
}

#[test]
fn descriptions_read_back_equal_and_pass_the_rules() {
    for (e, xml) in all() {
        let md = ModelDescription::from_xml(&xml).unwrap();
        assert_eq!(
            md.to_xml().unwrap(),
            xml,
            "{}: write → read → write is not stable",
            e.id
        );
        let problems = model_description::rules::check(&md);
        assert!(problems.is_empty(), "{}: {problems:?}", e.id);
        assert!(
            !xml.contains("inf\"") && !xml.contains("NaN\""),
            "floats as xs:double"
        );
    }
}

#[test]
fn packaging_is_deterministic() {
    let dir = std::env::temp_dir().join(format!("pack-{}", std::process::id()));
    let lib = dir.join("libClogContact.so");
    std::fs::create_dir_all(&dir).unwrap();
    // the packager checks the library: the real one, out of the FMU make fmu wrote
    let u = Unpacked::new("ClogContact");
    std::fs::copy(u.library(), &lib).unwrap();
    let e = fmu_package::entry::<clog_contact::ClogContact>();
    let a = std::fs::read(fmu_package::package(&e, &lib, &dir.join("a")).unwrap()).unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1100));
    let b = std::fs::read(fmu_package::package(&e, &lib, &dir.join("b")).unwrap()).unwrap();
    assert_eq!(a, b, "same input, different bytes");
    std::fs::remove_dir_all(&dir).ok();
}
