//! Packaging: one `.fmu` per model, deterministic (same inputs, same bytes).
//!
//! Archive layout: `modelDescription.xml`, `binaries/linux64/<id>.so`,
//! `documentation/index.html`. Entries are written in a fixed order with a fixed
//! timestamp (1980-01-01) and fixed permissions, so the zip depends only on content.
#![forbid(unsafe_code)]

use fmu_src::describe::{check_initialisation, describe, documentation_html};
use fmu_src::FmuModel;
use std::io::Write;
use std::path::{Path, PathBuf};

/// A model the packager knows: its identifier, description and documentation.
pub struct Entry {
    pub identifier: &'static str,
    pub xml: fn() -> Result<String, String>,
    pub html: fn() -> String,
}

fn xml_of<M: FmuModel>() -> Result<String, String> {
    let md = describe::<M>()?;
    check_initialisation::<M>(&md)?;
    md.to_xml().map_err(|e| e.to_string())
}

fn entry<M: FmuModel>() -> Entry {
    Entry {
        identifier: M::info().model_identifier,
        xml: xml_of::<M>,
        html: documentation_html::<M>,
    }
}

/// Every FMU the project ships.
pub fn entries() -> Vec<Entry> {
    vec![
        entry::<leachate_robot::LeachateRobot>(),
        entry::<clog_contact::ClogContact>(),
    ]
}

/// Test fixtures, packaged into `target/fmu-test`, never shipped.
pub fn test_entries() -> Vec<Entry> {
    vec![entry::<GlueProbe::GlueProbe>()]
}

/// Writes `<out>/<id>.fmu` from the shared library `lib`; returns its path.
pub fn package(entry: &Entry, lib: &Path, out: &Path) -> Result<PathBuf, String> {
    let xml = (entry.xml)()?;
    let html = (entry.html)();
    let so = std::fs::read(lib).map_err(|e| format!("cannot read {}: {e}", lib.display()))?;
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let path = out.join(format!("{}.fmu", entry.identifier));
    let file = std::fs::File::create(&path)
        .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let time = zip::DateTime::default(); // 1980-01-01 00:00:00
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(time)
        .unix_permissions(0o644);
    let dir_opts = opts.unix_permissions(0o755);
    let err = |e: zip::result::ZipError| format!("writing {}: {e}", path.display());
    let ioerr = |e: std::io::Error| format!("writing {}: {e}", path.display());
    zip.start_file("modelDescription.xml", opts).map_err(err)?;
    zip.write_all(xml.as_bytes()).map_err(ioerr)?;
    for d in ["binaries/", "binaries/linux64/", "documentation/"] {
        zip.add_directory(d, dir_opts).map_err(err)?;
    }
    zip.start_file(
        format!("binaries/linux64/{}.so", entry.identifier),
        opts.unix_permissions(0o755),
    )
    .map_err(err)?;
    zip.write_all(&so).map_err(ioerr)?;
    zip.start_file("documentation/index.html", opts)
        .map_err(err)?;
    zip.write_all(html.as_bytes()).map_err(ioerr)?;
    zip.finish().map_err(err)?;
    Ok(path)
}
