//! Packaging any `FmuModel` into a `.fmu`, deterministic (same inputs, same bytes): what the
//! `cargo fmu build` runs through its generated helper, for this repository's FMUs too.
//!
//! Archive layout: `modelDescription.xml`, `binaries/<platform>/<id>.<so|dll|dylib>` (linux64 by
//! default; any FMI 2.0 platform folders with [`package_platforms`]),
//! `documentation/index.html`. Beside `<out>/<id>.fmu` (FMI 2.0) the same binaries go into
//! `<out>/fmi3/<id>.fmu` with the FMI 3.0 description and platform tuples. Entries are written in a fixed order with a fixed
//! timestamp (1980-01-01) and fixed permissions, so the zip depends only on content.
#![forbid(unsafe_code)]

use fmu_src::describe::{
    check_initialisation, describe, documentation_html, reference_results, ReferenceResults,
    LS_REF_DIR,
};
use fmu_src::FmuModel;
use std::io::Write;
use std::path::{Path, PathBuf};

/// A model the packager knows: its identifier, description and documentation.
pub struct Entry {
    pub identifier: &'static str,
    pub xml: fn() -> Result<String, String>,
    /// The FMI 3.0 description (the same model through the FMI 3.0 front end).
    pub xml3: fn() -> Result<String, String>,
    pub html: fn() -> String,
    /// The model's reference results (FMI-LS-REF), if it declares a reference experiment.
    pub references: fn() -> Result<Option<ReferenceResults>, String>,
}

fn references_of<M: FmuModel>() -> Result<Option<ReferenceResults>, String> {
    reference_results::<M>(&describe::<M>()?)
}

fn xml_of<M: FmuModel>() -> Result<String, String> {
    let md = describe::<M>()?;
    check_initialisation::<M>(&md)?;
    md.to_xml().map_err(|e| e.to_string())
}

/// The packaging entry of model `M`.
pub fn entry<M: FmuModel>() -> Entry {
    Entry {
        identifier: M::info().model_identifier,
        xml: xml_of::<M>,
        xml3: fmu_src::fmi3::describe3::<M>,
        html: documentation_html::<M>,
        references: references_of::<M>,
    }
}

/// The FMI 2.0 platform folders (`binaries/<platform>/`; FMI 2.0 §2.4) and the name of a
/// model's shared library in each, and in the folder a Rust build writes it to.
pub const PLATFORMS: [(&str, &str, &str); 6] = [
    ("linux64", "{id}.so", "lib{id}.so"),
    ("linux32", "{id}.so", "lib{id}.so"),
    ("win64", "{id}.dll", "{id}.dll"),
    ("win32", "{id}.dll", "{id}.dll"),
    ("darwin64", "{id}.dylib", "lib{id}.dylib"),
    ("darwin32", "{id}.dylib", "lib{id}.dylib"),
];

/// The FMI 3.0 platform tuple of an FMI 2.0 platform folder (FMI 3.0 §2.5.1.1); `None` for
/// darwin32, which FMI 3.0 has no tuple for.
pub fn platform3(fmi2: &str) -> Option<&'static str> {
    match fmi2 {
        "linux64" => Some("x86_64-linux"),
        "linux32" => Some("x86-linux"),
        "win64" => Some("x86_64-windows"),
        "win32" => Some("x86-windows"),
        "darwin64" => Some("x86_64-darwin"),
        _ => None,
    }
}

fn platform(name: &str) -> Result<(&'static str, &'static str), String> {
    PLATFORMS
        .iter()
        .find(|p| p.0 == name)
        .map(|p| (p.1, p.2))
        .ok_or_else(|| {
            let known: Vec<_> = PLATFORMS.iter().map(|p| p.0).collect();
            format!(
                "unknown FMI 2.0 platform '{name}' (known: {}; FMI 2.0 names no ARM platform: \
                 an aarch64 binary goes into linux64 of an FMU of its own, see docs/platforms.md)",
                known.join(", ")
            )
        })
}

/// Where `cargo build` puts the shared library of model `id` for `platform`, in `dir`.
pub fn built_library(dir: &Path, platform_name: &str, id: &str) -> Result<PathBuf, String> {
    let (_, built) = platform(platform_name)?;
    Ok(dir.join(built.replace("{id}", id)))
}

/// Writes `<out>/<id>.fmu` from the shared library `lib` (linux64); returns its path.
pub fn package(entry: &Entry, lib: &Path, out: &Path) -> Result<PathBuf, String> {
    package_platforms(entry, &[("linux64", lib.to_path_buf())], out)
}

/// Writes `<out>/<id>.fmu` with one shared library per platform: `(platform folder, library
/// file)`, e.g. `("win64", "LeachateRobot.dll")`; returns its path.
pub fn package_platforms(
    entry: &Entry,
    binaries: &[(&str, PathBuf)],
    out: &Path,
) -> Result<PathBuf, String> {
    if binaries.is_empty() {
        return Err("no binaries to package".into());
    }
    let mut libs = Vec::new();
    for (i, (plat, lib)) in binaries.iter().enumerate() {
        if binaries[..i].iter().any(|(p, _)| p == plat) {
            return Err(format!("platform {plat} is given twice"));
        }
        let (name, _) = platform(plat)?;
        let bytes =
            std::fs::read(lib).map_err(|e| format!("cannot read {}: {e}", lib.display()))?;
        libs.push((*plat, name.replace("{id}", entry.identifier), bytes));
    }
    libs.sort_by(|a, b| a.0.cmp(b.0)); // the archive depends on the set, not the order given
    let xml = (entry.xml)()?;
    let html = (entry.html)();
    let refs = (entry.references)()?;
    let path = write_zip(entry.identifier, &xml, &libs, &html, refs.as_ref(), out)?;
    // the same binary as an FMI 3.0 FMU, in `<out>/fmi3/`
    let xml3 = (entry.xml3)()?;
    let libs3: Vec<(&str, String, Vec<u8>)> = libs
        .iter()
        .filter_map(|(p, n, b)| platform3(p).map(|t| (t, n.clone(), b.clone())))
        .collect();
    write_zip(
        entry.identifier,
        &xml3,
        &libs3,
        &html,
        refs.as_ref(),
        &out.join("fmi3"),
    )?;
    Ok(path)
}

/// Writes `<out>/<id>.fmu`: the description, the binaries `(platform folder, file name,
/// bytes)`, the documentation and the reference results.
fn write_zip(
    id: &str,
    xml: &str,
    libs: &[(&str, String, Vec<u8>)],
    html: &str,
    refs: Option<&ReferenceResults>,
    out: &Path,
) -> Result<PathBuf, String> {
    struct E<'a> {
        identifier: &'a str,
    }
    let entry = E { identifier: id };
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let final_path = out.join(format!("{}.fmu", entry.identifier));
    // written beside it and renamed at the end: a failed write leaves no truncated FMU
    let path = out.join(format!(".{}.fmu.partial", entry.identifier));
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
    zip.add_directory("binaries/", dir_opts).map_err(err)?;
    for (plat, name, bytes) in libs {
        zip.add_directory(format!("binaries/{plat}/"), dir_opts)
            .map_err(err)?;
        zip.start_file(
            format!("binaries/{plat}/{name}"),
            opts.unix_permissions(0o755),
        )
        .map_err(err)?;
        zip.write_all(bytes).map_err(ioerr)?;
    }
    zip.add_directory("documentation/", dir_opts).map_err(err)?;
    zip.start_file("documentation/index.html", opts)
        .map_err(err)?;
    zip.write_all(html.as_bytes()).map_err(ioerr)?;
    if let Some(r) = refs {
        zip.add_directory("extra/", dir_opts).map_err(err)?;
        zip.add_directory(format!("{LS_REF_DIR}/"), dir_opts)
            .map_err(err)?;
        for (name, text) in reference_files(entry.identifier, r) {
            if name.ends_with(".opt") {
                continue; // the cross-check's run options: the DefaultExperiment says the same
            }
            zip.start_file(format!("{LS_REF_DIR}/{name}"), opts)
                .map_err(err)?;
            zip.write_all(text.as_bytes()).map_err(ioerr)?;
        }
    }
    zip.finish().map_err(err)?;
    std::fs::rename(&path, &final_path)
        .map_err(|e| format!("cannot write {}: {e}", final_path.display()))?;
    Ok(final_path)
}

/// The reference files by name: manifest, `_ref.csv`, `_in.csv` (if any), `_ref.opt`.
fn reference_files(id: &str, r: &ReferenceResults) -> Vec<(String, String)> {
    let mut files = vec![
        ("fmi-ls-manifest.xml".to_string(), r.manifest.clone()),
        (format!("{id}_ref.csv"), r.ref_csv.clone()),
    ];
    if let Some(inputs) = &r.in_csv {
        files.push((format!("{id}_in.csv"), inputs.clone()));
    }
    files.push((format!("{id}_ref.opt"), r.ref_opt.clone()));
    files
}

/// The FMI cross-check folder of a packaged FMU (`fmus/2.0/cs/<platform>/<tool>/<version>/<id>/`
/// under `out`, the layout of github.com/modelica/fmi-cross-check): the FMU, its `_ref.csv`,
/// `_in.csv` (if the experiment sets inputs), `_ref.opt` and a ReadMe.md. Returns the folder;
/// `Ok(None)` for a model without a reference experiment.
pub fn write_cross_check(
    entry: &Entry,
    fmu: &Path,
    platform: &str,
    out: &Path,
) -> Result<Option<PathBuf>, String> {
    let Some(r) = (entry.references)()? else {
        return Ok(None);
    };
    let dir = out
        .join("fmus/2.0/cs")
        .join(platform)
        .join("fmu-src")
        .join(env!("CARGO_PKG_VERSION"))
        .join(entry.identifier);
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let copy = dir.join(format!("{}.fmu", entry.identifier));
    std::fs::copy(fmu, &copy).map_err(|e| format!("cannot copy {}: {e}", fmu.display()))?;
    let mut files = reference_files(entry.identifier, &r);
    files.retain(|(n, _)| n != "fmi-ls-manifest.xml");
    files.push((
        "ReadMe.md".into(),
        format!(
            "# {id}\n\n\
             Exported by fmu-src {v} (Rust FMI 2.0 Co-Simulation exporter).\n\n\
             `{id}_ref.csv` holds the outputs of the default experiment at every communication \
             point, recorded by the packager from a run of the model through the same code the \
             FMU's C functions call{inputs}; outputs are read after each step, before the next \
             inputs are set (fmpy's order). The run options are in `{id}_ref.opt`; the same \
             files are inside the FMU under `{LS_REF_DIR}/` (FMI-LS-REF).\n",
            id = entry.identifier,
            v = env!("CARGO_PKG_VERSION"),
            inputs = if r.in_csv.is_some() {
                format!(
                    ", with the inputs of `{}_in.csv` set before each step",
                    entry.identifier
                )
            } else {
                String::new()
            }
        ),
    ));
    for (name, text) in files {
        std::fs::write(dir.join(&name), text)
            .map_err(|e| format!("cannot write {}: {e}", dir.join(&name).display()))?;
    }
    Ok(Some(dir))
}

/// The command line of the helper `cargo fmu build` generates for a model crate (a `main` of
/// one line: `fmu_package::helper_main(fmu_package::entry::<the_crate::Model>())`):
/// `package <library> <out-dir>` writes `<out-dir>/<id>.fmu` (linux64) and its FMI
/// cross-check folder under `<out-dir>/cross-check` when the model has reference results;
/// `xml` prints the description. Returns the exit code.
pub fn helper_main(entry: Entry, args: &[String]) -> i32 {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    match args.as_slice() {
        ["package", lib, out, others @ ..] => {
            // the linux64 library, then PLATFORM=LIBRARY for the other platforms' binaries
            let mut binaries = vec![("linux64", PathBuf::from(lib))];
            for o in others {
                match o.split_once('=') {
                    Some((plat, file)) => binaries.push((plat, PathBuf::from(file))),
                    None => {
                        eprintln!("{}: expected PLATFORM=LIBRARY, got '{o}'", entry.identifier);
                        return 2;
                    }
                }
            }
            let out = Path::new(out);
            match package_platforms(&entry, &binaries, out) {
                Ok(fmu) => {
                    println!("wrote {}", fmu.display());
                    match write_cross_check(&entry, &fmu, "linux64", &out.join("cross-check")) {
                        Ok(Some(d)) => {
                            println!("wrote {}", d.display());
                            0
                        }
                        Ok(None) => 0,
                        Err(m) => {
                            eprintln!("{}: {m}", entry.identifier);
                            1
                        }
                    }
                }
                Err(m) => {
                    eprintln!("{}: {m}", entry.identifier);
                    1
                }
            }
        }
        ["xml"] => match (entry.xml)() {
            Ok(x) => {
                print!("{x}");
                0
            }
            Err(m) => {
                eprintln!("{}: {m}", entry.identifier);
                1
            }
        },
        _ => {
            eprintln!(
                "usage: <helper> package <linux64 library> <out-dir> [PLATFORM=LIBRARY]... | <helper> xml"
            );
            2
        }
    }
}
