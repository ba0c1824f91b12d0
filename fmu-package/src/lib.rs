//! Packaging any `FmuModel` into a `.fmu`, deterministic (same inputs, same bytes): what the
//! `cargo fmu build` runs through its generated helper, for this repository's FMUs too.
//!
//! Archive layout: `modelDescription.xml`, `binaries/<platform>/<id>.<so|dll|dylib>`,
//! `documentation/index.html` (with a table of the FMU's platforms), the reference results.
//! [`package_platforms`] writes, from one library per platform (each checked by
//! `fmu_platform::check_library` first): `<out>/<id>.fmu` (FMI 2.0, the platforms with an FMI
//! 2.0 folder), `<out>/fmi3/<id>.fmu` (FMI 3.0, every platform under its tuple) and, with an
//! aarch64 Linux library, `<out>/aarch64-linux/<id>.fmu` (FMI 2.0 for ARM hosts, the aarch64
//! library in `linux64`). Entries are written in a fixed order with a fixed timestamp
//! (1980-01-01) and fixed permissions, so the zip depends only on content.
#![forbid(unsafe_code)]

pub use fmu_platform::{Interfaces, Platform};
pub mod docpage;
mod prepare;

use fmu_src::describe::describe;
use fmu_src::FmuModel;
pub use prepare::{
    check_initialisation, check_trial_run, reference_results, ReferenceResults, LS_REF_DIR,
};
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
    /// The interfaces its descriptions declare: the functions every binary must export.
    pub interfaces: Interfaces,
}

fn references_of<M: FmuModel>() -> Result<Option<ReferenceResults>, String> {
    reference_results::<M>(&describe::<M>()?)
}

fn xml_of<M: FmuModel>() -> Result<String, String> {
    let md = describe::<M>()?;
    check_initialisation::<M>(&md)?;
    check_trial_run::<M>(&md)?;
    md.to_xml().map_err(|e| e.to_string())
}

/// The packaging entry of model `M`.
pub fn entry<M: FmuModel>() -> Entry {
    Entry {
        identifier: M::info().model_identifier,
        xml: xml_of::<M>,
        xml3: fmu_src::fmi3::describe3::<M>,
        html: docpage::documentation_html::<M>,
        references: references_of::<M>,
        interfaces: Interfaces {
            co_simulation: true,
            model_exchange: M::MODEL_EXCHANGE,
        },
    }
}

/// Where `cargo build` puts the shared library of model `id` for `platform` (a folder name
/// or tuple, see [`Platform::by_name`]), in `dir`.
pub fn built_library(dir: &Path, platform: &str, id: &str) -> Result<PathBuf, String> {
    Ok(dir.join(Platform::by_name(platform)?.built_name(id)))
}

/// The FMI functions (2.0 and 3.0) every binary of `entry` must export: one binary serves the
/// FMI 2.0 and the FMI 3.0 FMU.
pub fn required_functions(entry: &Entry) -> Vec<&'static str> {
    let mut f = fmu_platform::fmi2_functions(entry.interfaces);
    f.extend(fmu_platform::fmi3_functions(entry.interfaces));
    f
}

/// Reads `lib` and checks that it is a shared library of `platform` exporting the model's FMI
/// functions ([`fmu_platform::check_library`]); returns its bytes.
pub fn checked_library(entry: &Entry, platform: &Platform, lib: &Path) -> Result<Vec<u8>, String> {
    let bytes = std::fs::read(lib).map_err(|e| format!("cannot read {}: {e}", lib.display()))?;
    fmu_platform::check_library(&bytes, platform, &required_functions(entry)).map_err(|m| {
        format!(
            "{} cannot be the {} binary of {}: {m}",
            lib.display(),
            platform.name,
            entry.identifier
        )
    })?;
    Ok(bytes)
}

/// What [`package_platforms`] wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Packaged {
    /// `<out>/<id>.fmu`, FMI 2.0: the binaries of the platforms FMI 2.0 has a folder for.
    pub fmi2: Option<PathBuf>,
    /// `<out>/fmi3/<id>.fmu`, FMI 3.0: every binary, under its platform tuple.
    pub fmi3: Option<PathBuf>,
    /// `<out>/aarch64-linux/<id>.fmu`, FMI 2.0 for aarch64 Linux hosts: FMI 2.0 names no ARM
    /// folder, and FMI 2.0 hosts on aarch64 Linux (fmpy among them) load `binaries/linux64`,
    /// so this FMU holds the aarch64 library there, and only it.
    pub fmi2_aarch64: Option<PathBuf>,
}

/// Writes `<out>/<id>.fmu` from the shared library `lib` (linux64); returns its path.
pub fn package(entry: &Entry, lib: &Path, out: &Path) -> Result<PathBuf, String> {
    package_platforms(entry, &[("linux64", lib.to_path_buf())], out)?
        .fmi2
        .ok_or_else(|| "no FMI 2.0 FMU written".to_string())
}

/// Writes the FMUs of one model with one shared library per platform: `(platform, library
/// file)`, the platform an FMI 2.0 folder or an FMI 3.0 tuple (`("win64",
/// "LeachateRobot.dll")`, `("aarch64-linux", "libLeachateRobot.so")`). Every library is checked
/// first ([`checked_library`]): a file that is not a shared library of its platform exporting
/// the FMI functions is refused, and nothing is written.
pub fn package_platforms(
    entry: &Entry,
    binaries: &[(&str, PathBuf)],
    out: &Path,
) -> Result<Packaged, String> {
    if binaries.is_empty() {
        return Err("no binaries to package".into());
    }
    let mut libs: Vec<(&'static Platform, Vec<u8>)> = Vec::new();
    for (name, lib) in binaries {
        let plat = Platform::by_name(name)?;
        if libs.iter().any(|(p, _)| *p == plat) {
            return Err(format!("platform {} is given twice", plat.name));
        }
        libs.push((plat, checked_library(entry, plat, lib)?));
    }
    // the archives depend on the set, not the order given
    libs.sort_by(|a, b| a.0.name.cmp(b.0.name));
    let xml = (entry.xml)()?;
    let refs = (entry.references)()?;
    let html = with_plot(&(entry.html)(), refs.as_ref(), &xml);
    let id = entry.identifier;
    let folder = |f: fn(&Platform) -> Option<&'static str>| -> Vec<(&'static str, &'static Platform, String, &[u8])> {
        libs.iter()
            .filter_map(|(p, b)| f(p).map(|dir| (dir, *p, p.file_name(id), &b[..])))
            .collect()
    };
    // FMI 2.0 has one macOS folder: with both Mac builds it holds one universal library of the two
    let mac = |n: &str| libs.iter().find(|(p, _)| p.name == n).map(|(_, b)| &b[..]);
    let merged = match (mac("darwin64"), mac("aarch64-darwin")) {
        (Some(intel), Some(arm)) if intel.starts_with(&0xfeed_facf_u32.to_le_bytes()) => {
            Some(fmu_platform::universal(&[intel, arm])?)
        }
        _ => None,
    };
    let mut libs2 = folder(|p| p.fmi2);
    if let Some(m) = &merged {
        for l in libs2.iter_mut().filter(|l| l.1.name == "darwin64") {
            l.3 = &m[..];
        }
    }
    let libs3 = folder(|p| p.fmi3);
    let mut done = Packaged {
        fmi2: None,
        fmi3: None,
        fmi2_aarch64: None,
    };
    if !libs2.is_empty() {
        let page = with_platforms(&html, "FMI 2.0", &libs2, None);
        done.fmi2 = Some(write_zip(id, &xml, &libs2, &page, refs.as_ref(), out)?);
    }
    if !libs3.is_empty() {
        let xml3 = (entry.xml3)()?;
        let page = with_platforms(&html, "FMI 3.0", &libs3, None);
        done.fmi3 = Some(write_zip(
            id,
            &xml3,
            &libs3,
            &page,
            refs.as_ref(),
            &out.join("fmi3"),
        )?);
    }
    if let Some((p, b)) = libs.iter().find(|(p, _)| p.name == "aarch64-linux") {
        let one = [("linux64", *p, p.file_name(id), &b[..])];
        let note = "This FMU is for FMI 2.0 hosts on aarch64 Linux: FMI 2.0 names no folder for                     ARM, and those hosts (fmpy among them) load <code>binaries/linux64</code>,                     so that folder holds the aarch64 library here. Everywhere else use the                     FMU that carries the x86_64 and Windows binaries, or the FMI 3.0 FMU,                     which holds this library under <code>aarch64-linux</code>.";
        let page = with_platforms(&html, "FMI 2.0", &one, Some(note));
        done.fmi2_aarch64 = Some(write_zip(
            id,
            &xml,
            &one,
            &page,
            refs.as_ref(),
            &out.join("aarch64-linux"),
        )?);
    }
    if done.fmi2.is_none() && done.fmi3.is_none() {
        return Err("no binary for a platform FMI 2.0 or 3.0 has a folder for".into());
    }
    // an FMU an earlier packaging wrote and this one does not (a platform dropped) would be
    // stale beside the new ones
    let name = format!("{id}.fmu");
    for (written, path) in [
        (&done.fmi2, out.join(&name)),
        (&done.fmi3, out.join("fmi3").join(&name)),
        (&done.fmi2_aarch64, out.join("aarch64-linux").join(&name)),
    ] {
        if written.is_none() && path.exists() {
            std::fs::remove_file(&path)
                .map_err(|e| format!("cannot remove the stale {}: {e}", path.display()))?;
        }
    }
    Ok(done)
}

/// The documentation page with a section naming the FMU's platforms.
fn with_platforms(
    html: &str,
    standard: &str,
    libs: &[(&str, &Platform, String, &[u8])],
    note: Option<&str>,
) -> String {
    let mut rows = String::new();
    for (dir, p, name, _) in libs {
        let os = match p.os {
            fmu_platform::Os::Linux => "Linux",
            fmu_platform::Os::Windows => "Windows",
            fmu_platform::Os::Darwin => "macOS",
        };
        rows.push_str(&format!(
            "<tr><td><code>binaries/{dir}/{name}</code></td><td>{os}</td><td>{}</td></tr>\n",
            p.arch.as_str()
        ));
    }
    let section = format!(
        "<h2>Platforms</h2>\n<p>This {standard} FMU carries a binary for each platform below;          a host loads the one of its own platform.{}</p>\n<table><tr><th>binary</th><th>operating          system</th><th>processor</th></tr>\n{rows}</table>\n",
        note.map(|n| format!(" {n}")).unwrap_or_default()
    );
    let html = html.replace(docpage::STANDARD_MARK, standard);
    match html.rfind("</body>") {
        Some(i) => format!("{}{section}{}", &html[..i], &html[i..]),
        None => format!("{html}{section}"),
    }
}

/// The page with the plot of the reference experiment (from its `_ref.csv`, units from the
/// description) where the page marks it.
fn with_plot(html: &str, refs: Option<&ReferenceResults>, xml: &str) -> String {
    let plot = refs
        .map(|r| {
            let md = fmu_src::model_description::ModelDescription::from_xml(xml).ok();
            let unit = |name: &str| {
                let md = md.as_ref()?;
                let v = md.model_variables.variables.iter().find(|v| v.name == name)?;
                match &v.kind {
                    fmu_src::model_description::VariableKind::Real(r) => r.unit.clone(),
                    _ => None,
                }
            };
            let svg = docpage::reference_plot(&r.ref_csv, &unit);
            if svg.is_empty() {
                String::new()
            } else {
                format!(
                    "<h2>Reference experiment</h2>\n<p>The outputs of the reference results this FMU carries (<code>extra/org.fmi-standard.fmi-ls-ref/</code>), recorded over the default experiment when it was packaged.</p>\n{svg}"
                )
            }
        })
        .unwrap_or_default();
    html.replace(docpage::PLOT_MARK, &plot)
}

/// Writes `<out>/<id>.fmu`: the description, the binaries `(platform folder, file name,
/// bytes)`, the documentation and the reference results.
fn write_zip(
    id: &str,
    xml: &str,
    libs: &[(&str, &Platform, String, &[u8])],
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
    for (plat, _, name, bytes) in libs {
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

/// `<out>/fmus/2.0/cs/<platform>/fmu-src/<version>/<id>/`.
fn cross_check_dir(entry: &Entry, platform: &str, out: &Path) -> PathBuf {
    out.join("fmus/2.0/cs")
        .join(platform)
        .join("fmu-src")
        .join(env!("CARGO_PKG_VERSION"))
        .join(entry.identifier)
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
    let dir = cross_check_dir(entry, platform, out);
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let copy = dir.join(format!("{}.fmu", entry.identifier));
    std::fs::copy(fmu, &copy).map_err(|e| format!("cannot copy {}: {e}", fmu.display()))?;
    let mut files = reference_files(entry.identifier, &r);
    files.retain(|(n, _)| n != "fmi-ls-manifest.xml");
    files.push((
        "ReadMe.md".into(),
        format!(
            "# {id}\n\n\
             Exported by fmu-src {v} (a Rust exporter of FMI 2.0 and FMI 3.0 FMUs).\n\n\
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
/// `package <out-dir> PLATFORM=LIBRARY...` writes the FMUs of [`package_platforms`] and, when
/// the model has reference results, the FMI cross-check folder of each FMI 2.0 platform under
/// `<out-dir>/cross-check`; `xml` prints the description. Returns the exit code. A panic of
/// the model's code (a `build_table` whose `VariableTable::new(…).expect(…)` fails) is said in
/// one line with where it happened, not as a backtrace.
pub fn helper_main(entry: Entry, args: &[String]) -> i32 {
    let id = entry.identifier;
    let said = std::sync::Arc::new(std::sync::Mutex::new(None::<String>));
    let keep = said.clone();
    std::panic::set_hook(Box::new(move |info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "(no message)".into());
        let at = info
            .location()
            .map(|l| format!(" (at {}:{})", l.file(), l.line()))
            .unwrap_or_default();
        *keep.lock().unwrap_or_else(|p| p.into_inner()) = Some(format!("{msg}{at}"));
    }));
    let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| helper(entry, args)));
    let _ = std::panic::take_hook();
    run.unwrap_or_else(|_| {
        let msg = said.lock().unwrap_or_else(|p| p.into_inner()).take();
        eprintln!(
            "{id}: the model panicked while it was described or packaged: {}",
            msg.unwrap_or_else(|| "(no message)".into())
        );
        1
    })
}

fn helper(entry: Entry, args: &[String]) -> i32 {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    match args.as_slice() {
        ["package", out, given @ ..] if !given.is_empty() => {
            let mut binaries = Vec::new();
            for o in given {
                match o.split_once('=') {
                    Some((plat, file)) => binaries.push((plat, PathBuf::from(file))),
                    None => {
                        eprintln!("{}: expected PLATFORM=LIBRARY, got '{o}'", entry.identifier);
                        return 2;
                    }
                }
            }
            let out = Path::new(out);
            let done = match package_platforms(&entry, &binaries, out) {
                Ok(d) => d,
                Err(m) => {
                    eprintln!("{}: {m}", entry.identifier);
                    return 1;
                }
            };
            for f in [&done.fmi2, &done.fmi3, &done.fmi2_aarch64]
                .into_iter()
                .flatten()
            {
                println!("wrote {}", f.display());
            }
            // the cross-check folders of the FMI 2.0 platforms this FMU carries, and no others
            let carried: Vec<&str> = binaries
                .iter()
                .filter_map(|(p, _)| Platform::by_name(p).ok().and_then(|p| p.fmi2))
                .collect();
            for folder in fmu_platform::PLATFORMS.iter().filter_map(|p| p.fmi2) {
                let stale = cross_check_dir(&entry, folder, &out.join("cross-check"));
                if !carried.contains(&folder) && stale.exists() {
                    if let Err(e) = std::fs::remove_dir_all(&stale) {
                        eprintln!(
                            "{}: cannot remove {}: {e}",
                            entry.identifier,
                            stale.display()
                        );
                        return 1;
                    }
                }
            }
            let Some(fmu) = &done.fmi2 else { return 0 };
            for (plat, _) in &binaries {
                let Some(folder) = Platform::by_name(plat).ok().and_then(|p| p.fmi2) else {
                    continue;
                };
                match write_cross_check(&entry, fmu, folder, &out.join("cross-check")) {
                    Ok(Some(d)) => println!("wrote {}", d.display()),
                    Ok(None) => {}
                    Err(m) => {
                        eprintln!("{}: {m}", entry.identifier);
                        return 1;
                    }
                }
            }
            0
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
            eprintln!("usage: <helper> package <out-dir> PLATFORM=LIBRARY... | <helper> xml");
            2
        }
    }
}
