//! `cargo fmu`: export any Rust crate's `fmu-src` model as FMI 2.0 and FMI 3.0 FMUs
//! (Co-Simulation, and Model Exchange where the model has a continuous-time form).
//!
//! ```text
//! cargo fmu new NAME                       a crate that builds, packages and passes the checks
//! cargo fmu build [--manifest-path P] [--release] [--portable] [--out DIR]
//!                [--target TRIPLE]...      one FMU holding the binary of each target (default:
//!                                          the host); → DIR (default target/fmu)/<id>.fmu (FMI
//!                                          2.0), DIR/fmi3/<id>.fmu, DIR/aarch64-linux/<id>.fmu
//!                                          (with an aarch64 Linux target) and DIR/cross-check/…
//!                [--bin PLATFORM=LIBRARY]...  (other platforms' binaries, built elsewhere;
//!                                          checked like the built ones)
//! cargo fmu inspect X.fmu                  the interface, with units
//! cargo fmu check X.fmu [fmu-check options]
//! cargo fmu list [--manifest-path P]       the workspace's FMU registry: id, role, manifest
//! ```
//!
//! How the description gets out of the model crate: `build` compiles the crate (a `cdylib` for
//! the FMU, an `rlib` for the description), then generates and runs a helper program in the
//! crate's target folder that links the rlib and calls `fmu_package::helper_main` for the model
//! type named in `[package.metadata.fmu] model`. The description is made by Rust code compiled
//! by the same compiler (into `target/cargo-fmu/target`, shared by the helpers of a workspace:
//! the rlib of a cdylib + rlib crate has no hash in its file name, so sharing the workspace's
//! own folder would mix two builds of it), the helper starting from the model's lockfile (so
//! the same dependency versions); nothing is loaded across compiler versions, and the FMU's
//! binary exports the FMI functions only. The helper is a workspace of its own; it takes the
//! model workspace's `[profile]` sections, but not its `[patch]` ones.
//!
//! `--target` builds with the cargo that runs `cargo fmu` (so `rustup target add` and a linker
//! in `.cargo/config.toml` are all a target needs); for the targets other than the host's, the
//! program in `CARGO_FMU_TARGET_CARGO` is run instead when it is set (this repository points it
//! at `tools/cross-cargo`, which compiles the standard library from Debian's sources). Every
//! binary, built or given, is checked before it is packaged: a shared library of its platform
//! (ELF / PE / Mach-O header and processor) exporting the FMI functions of the model's
//! interfaces (crate `fmu-platform`). `--portable` links Linux targets with zig against glibc
//! 2.17 (`cargo zigbuild`; `x86_64-unknown-linux-gnu.2.28` picks another version) and macOS
//! targets with zig's macOS stubs.
//!
//! A workspace lists its FMUs in `[[workspace.metadata.fmus]]` (`id`, `crate`: the folder of
//! the crate with `[package.metadata.fmu]`, `role`: free text, e.g. shipped or fixture);
//! `cargo fmu list` prints them, one per line, for a Makefile or a test to iterate.
#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The release of the exporter's crates this cargo-fmu belongs to: `cargo fmu new` depends on
/// it (they are released together at one version, CHANGELOG.md).
const RELEASE: &str = env!("CARGO_PKG_VERSION");

const USAGE: &str = "usage: cargo fmu new NAME [--fmu-src PATH]
       cargo fmu build [--manifest-path Cargo.toml] [--release] [--portable] [--out DIR]
                       [--target TRIPLE|host]... [--bin PLATFORM=LIBRARY]...
                       [--fmu-package PATH]
       cargo fmu inspect X.fmu
       cargo fmu check X.fmu [--sequences N] [--seed S] [--steps N] [--json FILE]
       cargo fmu list [--manifest-path Cargo.toml]
       cargo fmu --version
(`--help` after any subcommand prints this and does nothing else; `--verbose` with new,
build, inspect or list names the internal command a failure ran)";

fn main() -> ExitCode {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    // `cargo fmu …` runs `cargo-fmu fmu …`; fmu-check's isolated fuzzing re-runs this program
    // as `cargo-fmu --fuzz-child KIND FMU …`
    if args.first().map(String::as_str) == Some("fmu") {
        args.remove(0);
    }
    if args.first().map(String::as_str) == Some("--fuzz-child") {
        return code(fmu_check::cli::run(args));
    }
    let (cmd, mut rest) = match args.split_first() {
        Some((c, r)) => (c.as_str(), r.to_vec()),
        None => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    // `--help` anywhere after a subcommand (but `check`, which has its own) asks for the usage,
    // and creates or builds nothing
    let asks_help = |r: &[String]| r.iter().any(|a| a == "-h" || a == "--help");
    if matches!(cmd, "new" | "build" | "inspect" | "list") && asks_help(&rest) {
        println!("{USAGE}");
        return ExitCode::SUCCESS;
    }
    if cmd != "check" {
        let before = rest.len();
        rest.retain(|a| a != "--verbose" && a != "-v");
        VERBOSE.store(rest.len() != before, std::sync::atomic::Ordering::Relaxed);
    }
    let result = match cmd {
        "-V" | "--version" | "version" => {
            println!("cargo-fmu {}", env!("CARGO_PKG_VERSION"));
            return ExitCode::SUCCESS;
        }
        "new" => new(&rest),
        "build" => build(&rest),
        "inspect" => inspect(&rest),
        "list" => list(&rest),
        "check" => return code(fmu_check::cli::run(rest)),
        "-h" | "--help" | "help" => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        other => Err(format!("unknown command '{other}'\n{USAGE}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(m) => {
            eprintln!("cargo fmu: {m}");
            ExitCode::FAILURE
        }
    }
}

fn code(c: i32) -> ExitCode {
    ExitCode::from(u8::try_from(c).unwrap_or(1))
}

/// `--verbose`: failures name the internal command they ran.
static VERBOSE: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// What a failed step says: `label` (what it was doing), and with `--verbose` the command.
fn failed(label: &str, cmd: &Command, why: &str) -> String {
    if VERBOSE.load(std::sync::atomic::Ordering::Relaxed) {
        format!("{label} failed ({why}): {cmd:?}")
    } else {
        format!("{label} failed ({why}); the messages above say why (--verbose shows the command)")
    }
}

fn run(cmd: &mut Command, label: &str) -> Result<(), String> {
    let status = cmd
        .status()
        .map_err(|e| failed(label, cmd, &format!("cannot start it: {e}")))?;
    if status.success() {
        Ok(())
    } else {
        Err(failed(label, cmd, &status.to_string()))
    }
}

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}

// -- new ------------------------------------------------------------------------------------

/// The model type's name for a crate name: `my-lag` → `MyLag`.
fn ident_of(name: &str) -> String {
    name.split(['-', '_'])
        .filter(|p| !p.is_empty())
        .map(|p| {
            let mut c = p.chars();
            c.next()
                .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
                .unwrap_or_default()
        })
        .collect()
}

fn new(args: &[String]) -> Result<(), String> {
    // the released fmu-src, or one in a folder (a checkout of the exporter) when asked
    let mut name = None;
    let mut fmu_src = format!("\"{RELEASE}\"");
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--fmu-src" => {
                let dir = it.next().ok_or("--fmu-src needs the folder of fmu-src")?;
                let dir =
                    std::fs::canonicalize(dir).map_err(|e| format!("--fmu-src {dir}: {e}"))?;
                if !dir.join("Cargo.toml").exists() {
                    return Err(format!("--fmu-src {}: no Cargo.toml there", dir.display()));
                }
                fmu_src = format!("{{ path = {:?} }}", dir.display().to_string());
            }
            o if o.starts_with('-') => return Err(format!("new: unknown option '{o}'\n{USAGE}")),
            n if name.is_none() => name = Some(n),
            _ => return Err(format!("new takes one NAME\n{USAGE}")),
        }
    }
    let Some(name) = name else {
        return Err(format!("new takes one NAME\n{USAGE}"));
    };
    let base = Path::new(name)
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or("");
    let valid = base.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && base
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
    if !valid {
        return Err(format!(
            "'{name}' is not a crate name (letters, digits, - and _, starting with a letter)"
        ));
    }
    let ident = ident_of(base);
    // names the template uses itself: a model type or crate of that name would not compile
    const TAKEN: [&str; 16] = [
        "DefaultExperiment",
        "FmuModel",
        "Log",
        "ModelError",
        "ModelInfo",
        "ReferenceExperiment",
        "StepEnd",
        "TableCache",
        "Variable",
        "VariableTable",
        "V",
        "Serialize",
        "Deserialize",
        "FmuSrc",
        "Serde",
        "Std",
    ];
    if TAKEN.contains(&ident.as_str()) {
        return Err(format!(
            "'{name}' would make a model type {ident}, a name the template uses itself: choose another"
        ));
    }
    let dir = Path::new(name);
    if dir.exists() {
        return Err(format!("{} exists already", dir.display()));
    }
    let id = base.replace('-', "_"); // the model identifier: the FMU's and its binary's name
    let fill = |t: &str| {
        t.replace("{name}", base)
            .replace("{ident}", &ident)
            .replace("{id}", &id)
            .replace("{fmu_src}", &fmu_src)
    };
    std::fs::create_dir_all(dir.join("src")).map_err(|e| format!("{}: {e}", dir.display()))?;
    let files = [
        (
            "Cargo.toml",
            fill(include_str!("../template/Cargo.toml.in")),
        ),
        ("src/lib.rs", fill(include_str!("../template/lib.rs.in"))),
        (".gitignore", "/target\n".to_string()),
    ];
    for (f, text) in files {
        std::fs::write(dir.join(f), text).map_err(|e| format!("{f}: {e}"))?;
    }
    println!(
        "created {} (model type {ident}, model identifier {id}); next: cd {} && cargo fmu build && cargo fmu check target/fmu/{id}.fmu",
        dir.display(),
        dir.display()
    );
    Ok(())
}

// -- build ----------------------------------------------------------------------------------

struct Crate {
    /// The workspace's `[profile.*]` sections, for the helper's manifest.
    profiles: String,
    package: String,
    lockfile: Option<PathBuf>,
    manifest_dir: PathBuf,
    lib_name: String,
    model: String,
    target_dir: PathBuf,
}

/// `cargo metadata` of `manifest`: the workspace's packages alone, or with `deps` the
/// resolved graph too.
fn cargo_metadata(manifest: &Path, deps: bool) -> Result<serde_json::Value, String> {
    let mut cmd = cargo();
    cmd.args(["metadata", "--format-version", "1"]);
    if !deps {
        cmd.arg("--no-deps");
    }
    let out = cmd
        .arg("--manifest-path")
        .arg(manifest)
        .output()
        .map_err(|e| format!("cannot run cargo metadata: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cargo metadata failed: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    serde_json::from_slice(&out.stdout).map_err(|e| format!("cargo metadata: {e}"))
}

/// The `[profile.*]` sections of a workspace's root manifest, as TOML text.
fn profiles(workspace_root: &Path) -> Result<String, String> {
    let path = workspace_root.join("Cargo.toml");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let doc: toml::Table = text
        .parse()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(match doc.get("profile") {
        Some(p) => {
            let mut t = toml::Table::new();
            t.insert("profile".into(), p.clone());
            format!("\n{}", toml::to_string(&t).map_err(|e| e.to_string())?)
        }
        None => String::new(),
    })
}

fn metadata(manifest: &Path) -> Result<Crate, String> {
    let m = cargo_metadata(manifest, false)?;
    let manifest =
        std::fs::canonicalize(manifest).map_err(|e| format!("{}: {e}", manifest.display()))?;
    let pkg = m["packages"]
        .as_array()
        .and_then(|ps| {
            ps.iter().find(|p| {
                p["manifest_path"]
                    .as_str()
                    .and_then(|s| std::fs::canonicalize(s).ok())
                    .is_some_and(|s| s == manifest)
            })
        })
        .ok_or_else(|| format!("{} names no package", manifest.display()))?;
    let package = pkg["name"].as_str().unwrap_or_default().to_string();
    let lib = pkg["targets"]
        .as_array()
        .and_then(|ts| {
            ts.iter().find(|t| {
                t["kind"]
                    .as_array()
                    .is_some_and(|k| k.iter().any(|k| k == "cdylib"))
            })
        })
        .ok_or_else(|| {
            format!("{package}: no cdylib target (the FMU's binary): add crate-type = [\"cdylib\", \"rlib\"] to [lib]")
        })?;
    let kinds = lib["kind"].as_array().cloned().unwrap_or_default();
    if !kinds.iter().any(|k| k == "rlib" || k == "lib") {
        return Err(format!(
            "{package}: the lib must also be an rlib (crate-type = [\"cdylib\", \"rlib\"]): cargo fmu builds the description from it"
        ));
    }
    let model = pkg["metadata"]["fmu"]["model"]
        .as_str()
        .ok_or_else(|| {
            format!("{package}: no [package.metadata.fmu] model = \"Type\" naming the model type")
        })?
        .to_string();
    let root = PathBuf::from(m["workspace_root"].as_str().unwrap_or("."));
    Ok(Crate {
        profiles: profiles(&root)?,
        package,
        lockfile: m["workspace_root"]
            .as_str()
            .map(|r| Path::new(r).join("Cargo.lock")),
        manifest_dir: manifest.parent().expect("a file").to_path_buf(),
        lib_name: lib["name"].as_str().unwrap_or_default().to_string(),
        model,
        target_dir: PathBuf::from(m["target_directory"].as_str().unwrap_or("target")),
    })
}

/// The helper's dependency on fmu-package, as TOML: the release of the model's own fmu-src
/// (they are released together at one version), from where that fmu-src comes from — a
/// registry (crates.io, or what a source replacement serves in its place), a git repository,
/// or a folder, whose `fmu-package` beside it is taken (a checkout of the exporter, or a
/// `[patch]` pointing into one). Anything else is said, with `--fmu-package PATH`.
fn fmu_package_dependency(manifest: &Path) -> Result<String, String> {
    let m = cargo_metadata(manifest, true)?;
    let srcs: Vec<&serde_json::Value> = m["packages"]
        .as_array()
        .map(|ps| ps.iter().filter(|p| p["name"] == "fmu-src").collect())
        .unwrap_or_default();
    let src = match srcs[..] {
        [s] => s,
        [] => {
            return Err(format!(
                "{} does not depend on fmu-src, the glue cargo fmu packages (add fmu-src = \"{RELEASE}\" to [dependencies])",
                manifest.display()
            ))
        }
        _ => {
            let versions: Vec<String> = srcs.iter().map(|s| s["id"].to_string()).collect();
            return Err(format!(
                "the model's dependency graph holds fmu-src more than once ({}): one version only",
                versions.join(", ")
            ));
        }
    };
    let version = src["version"].as_str().unwrap_or_default();
    let source = src["source"].as_str();
    match source {
        // a folder: the fmu-package of the same checkout, at the same version
        None => {
            let dir = Path::new(src["manifest_path"].as_str().unwrap_or_default())
                .parent()
                .and_then(Path::parent)
                .map(|d| d.join("fmu-package"))
                .unwrap_or_default();
            let found = std::fs::read_to_string(dir.join("Cargo.toml"))
                .ok()
                .and_then(|t| t.parse::<toml::Table>().ok())
                .and_then(|t| package_version(&t, &dir));
            match found {
                Some(v) if v == version => path_dependency(&dir),
                Some(v) => Err(format!(
                    "the model takes fmu-src {version} from a folder, but the fmu-package beside it ({}) is {v}: give the matching one with --fmu-package PATH",
                    dir.display()
                )),
                None => Err(format!(
                    "the model takes fmu-src from a folder with no fmu-package beside it ({}): give it with --fmu-package PATH",
                    dir.display()
                )),
            }
        }
        Some(s) if s.starts_with("registry+") || s.starts_with("sparse+") => {
            if s != "registry+https://github.com/rust-lang/crates.io-index" {
                return Err(format!(
                    "the model takes fmu-src from the registry {s}; the helper takes fmu-package from crates.io: give it with --fmu-package PATH"
                ));
            }
            Ok(format!("\"={version}\""))
        }
        Some(s) if s.starts_with("git+") => {
            // git+URL?query#commit: the same commit
            let rest = &s["git+".len()..];
            let Some((url, commit)) = rest.split_once('#') else {
                return Err(format!(
                    "the model takes fmu-src from {s}, with no commit: give the matching fmu-package with --fmu-package PATH"
                ));
            };
            let url = url.split('?').next().unwrap_or(url);
            Ok(format!("{{ git = {url:?}, rev = {commit:?} }}"))
        }
        Some(s) => Err(format!(
            "the model takes fmu-src from {s}: give the matching fmu-package with --fmu-package PATH"
        )),
    }
}

/// A crate's version from its manifest, `version.workspace = true` followed to the workspace
/// above it.
fn package_version(manifest: &toml::Table, dir: &Path) -> Option<String> {
    let v = manifest.get("package")?.get("version")?;
    if let Some(v) = v.as_str() {
        return Some(v.to_string());
    }
    dir.ancestors().skip(1).find_map(|d| {
        let t: toml::Table = std::fs::read_to_string(d.join("Cargo.toml"))
            .ok()?
            .parse()
            .ok()?;
        t.get("workspace")?
            .get("package")?
            .get("version")?
            .as_str()
            .map(str::to_string)
    })
}

/// A path dependency on the crate in `dir`, as TOML.
fn path_dependency(dir: &Path) -> Result<String, String> {
    if !dir.join("Cargo.toml").exists() {
        return Err(format!("{}: no Cargo.toml there", dir.display()));
    }
    Ok(format!("{{ path = {:?} }}", dir.display().to_string()))
}

/// The host's target triple, as `rustc -vV` tells it.
fn host_triple() -> Result<String, String> {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(&rustc)
        .arg("-vV")
        .output()
        .map_err(|e| format!("cannot run {rustc} -vV: {e}"))?;
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .find_map(|l| l.strip_prefix("host: "))
        .map(str::to_string)
        .ok_or_else(|| format!("{rustc} -vV names no host"))
}

/// The cdylib `lib_name` that a `cargo build --message-format=json` run wrote, from its
/// compiler-artifact messages.
fn built_cdylib(json: &[u8], lib_name: &str) -> Option<PathBuf> {
    let mut found = None;
    for line in json.split(|&b| b == b'\n') {
        let Ok(m) = serde_json::from_slice::<serde_json::Value>(line) else {
            continue;
        };
        let cdylib = m["target"]["kind"]
            .as_array()
            .is_some_and(|k| k.iter().any(|k| k == "cdylib"));
        if m["reason"] != "compiler-artifact" || !cdylib || m["target"]["name"] != lib_name {
            continue;
        }
        found = m["filenames"].as_array().and_then(|fs| {
            fs.iter().filter_map(|f| f.as_str()).find_map(|f| {
                [".so", ".dll", ".dylib"]
                    .iter()
                    .any(|e| f.ends_with(e))
                    .then(|| PathBuf::from(f))
            })
        });
    }
    found
}

/// One library to build: the target triple given (`None`: the host, built without
/// `--target`), its platform, and what `cargo zigbuild --target` is given when zig links it
/// (`--portable`: a Linux triple with its glibc version, a macOS triple as it is).
struct Build<'a> {
    target: Option<&'a str>,
    platform: &'static fmu_platform::Platform,
    zig: Option<String>,
}

/// Builds the model crate's cdylib; returns the platform it is for and the library.
fn build_library(
    c: &Crate,
    manifest: &Path,
    b: &Build,
    host: &str,
    release: bool,
) -> Result<(&'static fmu_platform::Platform, PathBuf), String> {
    let triple = b.target.unwrap_or(host);
    let is_host = triple == host;
    let mut cmd = match std::env::var_os("CARGO_FMU_TARGET_CARGO") {
        Some(p) if !is_host => Command::new(p),
        _ => cargo(),
    };
    if let Some(z) = &b.zig {
        cmd.args(["zigbuild", "--target", z]);
    } else {
        cmd.arg("build");
        if let Some(t) = b.target {
            cmd.args(["--target", t]);
        }
    }
    cmd.args([
        "--lib",
        "--message-format=json-render-diagnostics",
        "--manifest-path",
    ])
    .arg(manifest);
    if release {
        cmd.arg("--release");
    }
    let label = format!("building {} for {triple}", c.lib_name);
    cmd.stderr(std::process::Stdio::inherit());
    let out = cmd
        .output()
        .map_err(|e| failed(&label, &cmd, &format!("cannot start it: {e}")))?;
    if !out.status.success() {
        return Err(failed(&label, &cmd, &out.status.to_string()));
    }
    let lib = built_cdylib(&out.stdout, &c.lib_name).ok_or_else(|| {
        failed(
            &label,
            &cmd,
            &format!("cargo reported no {} library", c.lib_name),
        )
    })?;
    Ok((b.platform, lib))
}

/// What `--target` asks for, checked before anything is built: its platform, and under
/// `--portable` the zig target of a Linux triple (glibc 2.17, or the suffix of
/// `x86_64-unknown-linux-gnu.2.28`) or a macOS one (zig's macOS stubs: no SDK needed).
fn plan<'a>(target: Option<&'a str>, host: &'a str, portable: bool) -> Result<Build<'a>, String> {
    let given = target.unwrap_or(host);
    let (triple, suffix) = match given.split_once('.') {
        Some((t, v)) => (t, Some(v)),
        None => (given, None),
    };
    let platform = fmu_platform::Platform::of_triple(triple)?;
    let linux = platform.os == fmu_platform::Os::Linux;
    let mac = platform.os == fmu_platform::Os::Darwin;
    if suffix.is_some() && !(portable && linux) {
        return Err(format!(
            "--target {given}: a glibc version after the triple is for --portable Linux builds (zig)"
        ));
    }
    let zig = match (portable, linux, mac) {
        (true, true, _) => Some(format!("{triple}.{}", suffix.unwrap_or("2.17"))),
        (true, _, true) => Some(triple.to_string()),
        _ => None,
    };
    // the host without --target keeps the plain target/<profile> folder of the crate
    let target = (target.is_some() && triple != host || zig.is_some()).then_some(triple);
    Ok(Build {
        target,
        platform,
        zig,
    })
}

fn build(args: &[String]) -> Result<(), String> {
    let mut manifest = PathBuf::from("Cargo.toml");
    let mut release = false;
    let mut portable = false;
    let mut out: Option<PathBuf> = None;
    let mut given: Vec<(&'static fmu_platform::Platform, PathBuf)> = Vec::new();
    let mut targets: Vec<String> = Vec::new();
    let mut fmu_package: Option<PathBuf> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--manifest-path" => {
                manifest = it
                    .next()
                    .map(PathBuf::from)
                    .ok_or("--manifest-path needs a path")?
            }
            "--out" => out = Some(it.next().map(PathBuf::from).ok_or("--out needs a folder")?),
            "--target" => targets.push(it.next().ok_or("--target needs a triple")?.clone()),
            "--bin" => {
                let b = it.next().ok_or("--bin needs PLATFORM=LIBRARY")?;
                let (plat, lib) = b
                    .split_once('=')
                    .ok_or_else(|| format!("--bin {b}: expected PLATFORM=LIBRARY"))?;
                let plat =
                    fmu_platform::Platform::by_name(plat).map_err(|e| format!("--bin {b}: {e}"))?;
                let lib = std::fs::canonicalize(lib).map_err(|e| format!("--bin {b}: {e}"))?;
                // the header and the functions every model exports, before a long build (the
                // packager checks the model's own interfaces again)
                let bytes = std::fs::read(&lib).map_err(|e| format!("--bin {b}: {e}"))?;
                let mut common = fmu_platform::FMI2_COMMON.to_vec();
                common.extend(fmu_platform::FMI3_COMMON);
                fmu_platform::check_library(&bytes, plat, &common)
                    .map_err(|e| format!("--bin {b}: {e}"))?;
                given.push((plat, lib));
            }
            "--release" => release = true,
            "--portable" => portable = true,
            "--fmu-package" => {
                let dir = it
                    .next()
                    .ok_or("--fmu-package needs the folder of fmu-package")?;
                fmu_package = Some(
                    std::fs::canonicalize(dir).map_err(|e| format!("--fmu-package {dir}: {e}"))?,
                );
            }
            other => return Err(format!("build: unknown option '{other}'\n{USAGE}")),
        }
    }
    let c = metadata(&manifest)?;
    let host = host_triple()?;
    // every target resolved and every platform counted once, before anything is built
    let wanted: Vec<Option<&str>> = if targets.is_empty() {
        vec![None]
    } else {
        targets
            .iter()
            .map(|t| {
                Some(if t == "host" {
                    host.as_str()
                } else {
                    t.as_str()
                })
            })
            .collect()
    };
    let builds = wanted
        .iter()
        .map(|t| plan(*t, &host, portable))
        .collect::<Result<Vec<_>, _>>()?;
    let mut seen: Vec<&fmu_platform::Platform> = Vec::new();
    for p in builds
        .iter()
        .map(|b| b.platform)
        .chain(given.iter().map(|g| g.0))
    {
        if seen.contains(&p) {
            return Err(format!(
                "two binaries for {} (from --target or --bin): give each platform once",
                p.name
            ));
        }
        seen.push(p);
    }
    // zig links the portable builds through cargo-zigbuild (which finds zig itself, or says
    // it cannot): its absence said before a long build, with where to get it
    if builds.iter().any(|b| b.zig.is_some()) {
        let zigbuild = cargo()
            .args(["zigbuild", "--help"])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if !zigbuild {
            return Err(
                "--portable links with zig through cargo-zigbuild, which is not installed: \
                 `pip install ziglang cargo-zigbuild` (or `cargo install cargo-zigbuild` and zig \
                 from ziglang.org), or build without --portable"
                    .into(),
            );
        }
    }
    // 1. the model crate: its cdylib is the FMU's binary, once per target
    let mut binaries: Vec<(&'static fmu_platform::Platform, PathBuf)> = Vec::new();
    for b in &builds {
        binaries.push(build_library(&c, &manifest, b, &host, release)?);
    }
    binaries.extend(given);
    // 2. the helper that describes and packages it, in the crate's target folder, with the
    // fmu-package that matches the model's fmu-src
    let package_dep = match fmu_package {
        Some(dir) => path_dependency(&dir)?,
        None => fmu_package_dependency(&manifest)?,
    };
    let helper = c.target_dir.join("cargo-fmu").join(&c.package);
    std::fs::create_dir_all(&helper).map_err(|e| format!("{}: {e}", helper.display()))?;
    let toml = format!(
        "[package]\nname = \"cargo-fmu-helper\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n\
         [[bin]]\nname = \"cargo-fmu-helper\"\npath = \"main.rs\"\n\n\
         [dependencies]\nmodel = {{ package = \"{}\", path = {:?} }}\nfmu-package = {}\n\n\
         [workspace]\n{}",
        c.package,
        c.manifest_dir.display().to_string(),
        package_dep,
        c.profiles
    );
    let main = format!(
        "// generated by cargo fmu build: describes and packages {model}\n\
         fn main() {{\n    let args: Vec<String> = std::env::args().skip(1).collect();\n    \
         std::process::exit(fmu_package::helper_main(fmu_package::entry::<model::{model}>(), &args));\n}}\n",
        model = c.model
    );
    // the helper starts from the model's lockfile, so the description is made with the same
    // dependency versions as the binary (cargo adds only what the helper itself needs); it
    // starts again from it whenever the model's lockfile changed
    if let Some(lock) = c.lockfile.as_ref().filter(|l| l.exists()) {
        let text = std::fs::read(lock).map_err(|e| format!("{}: {e}", lock.display()))?;
        let seen = helper.join("Cargo.lock.model");
        if std::fs::read(&seen).ok().as_deref() != Some(&text[..])
            || !helper.join("Cargo.lock").exists()
        {
            std::fs::write(helper.join("Cargo.lock"), &text)
                .and_then(|()| std::fs::write(&seen, &text))
                .map_err(|e| format!("{}: {e}", helper.display()))?;
        }
    }
    write_if_changed(&helper.join("Cargo.toml"), &toml)?;
    write_if_changed(&helper.join("main.rs"), &main)?;
    let out = out.unwrap_or_else(|| c.target_dir.join("fmu"));
    // The helpers have a target folder of their own: the model crate is a cdylib + rlib, whose
    // files cargo names without a hash, so a helper building it into the model's own target
    // folder would overwrite (and later link) the model workspace's copy, made against that
    // workspace's dependency graph. The helpers of one workspace share theirs.
    let mut h = cargo();
    h.args(["run", "--quiet", "--manifest-path"])
        .arg(helper.join("Cargo.toml"))
        .env(
            "CARGO_TARGET_DIR",
            c.target_dir.join("cargo-fmu").join("target"),
        )
        // a build tool run once: no debug info (most of its folder's size, and link time);
        // the code it runs, and so the description and reference results, is the same
        .env("CARGO_PROFILE_DEV_DEBUG", "0")
        .env("CARGO_PROFILE_RELEASE_DEBUG", "0");
    if release {
        h.arg("--release");
    }
    h.arg("--").arg("package").arg(&out);
    for (p, lib) in &binaries {
        h.arg(format!("{}={}", p.name, lib.display()));
    }
    run(&mut h, "packaging the FMU")
}

// -- list -----------------------------------------------------------------------------------

/// One entry of a workspace's `[[workspace.metadata.fmus]]`.
#[derive(Debug, PartialEq)]
struct Registered {
    id: String,
    role: String,
    manifest: PathBuf,
}

fn registry(manifest: &Path) -> Result<Vec<Registered>, String> {
    let m = cargo_metadata(manifest, false)?;
    let root = PathBuf::from(m["workspace_root"].as_str().unwrap_or("."));
    let Some(list) = m["metadata"]["fmus"].as_array() else {
        return Err(format!(
            "{}: the workspace has no [[workspace.metadata.fmus]] entries",
            root.display()
        ));
    };
    list.iter()
        .enumerate()
        .map(|(n, e)| {
            let field = |k: &str| {
                e[k].as_str().map(str::to_string).ok_or_else(|| {
                    format!("workspace.metadata.fmus[{n}]: no string '{k}' (id, crate and role are needed)")
                })
            };
            let manifest = root.join(field("crate")?).join("Cargo.toml");
            if !manifest.exists() {
                return Err(format!(
                    "workspace.metadata.fmus[{n}]: {} does not exist",
                    manifest.display()
                ));
            }
            Ok(Registered {
                id: field("id")?,
                role: field("role")?,
                manifest,
            })
        })
        .collect()
}

fn list(args: &[String]) -> Result<(), String> {
    let manifest = match args {
        [] => PathBuf::from("Cargo.toml"),
        [flag, p] if flag == "--manifest-path" => PathBuf::from(p),
        _ => return Err(format!("list: unexpected arguments {args:?}\n{USAGE}")),
    };
    for r in registry(&manifest)? {
        println!("{}\t{}\t{}", r.id, r.role, r.manifest.display());
    }
    Ok(())
}

/// Writes `text` unless the file already holds it (so cargo does not rebuild the helper).
fn write_if_changed(path: &Path, text: &str) -> Result<(), String> {
    if std::fs::read_to_string(path).ok().as_deref() == Some(text) {
        return Ok(());
    }
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

// -- inspect --------------------------------------------------------------------------------

fn inspect(args: &[String]) -> Result<(), String> {
    let [fmu] = args else {
        return Err(format!("inspect takes one FMU\n{USAGE}"));
    };
    print!("{}", inspect_text(Path::new(fmu))?);
    Ok(())
}

/// The interface of an FMU as text: header, platforms, extras, one line per variable.
fn inspect_text(fmu: &Path) -> Result<String, String> {
    use model_description::VariableKind;
    use std::fmt::Write;
    // fmu-check's unpacking: it refuses what is not a zip or has no readable description
    let (dir, xml) = fmu_check::host::unpack(fmu)?;
    let entries = |sub: &str| -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir.path().join(sub))
            .into_iter()
            .flatten()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        v.sort_unstable();
        v
    };
    // a platform folder counts when it holds a file
    let platforms: Vec<String> = entries("binaries")
        .into_iter()
        .filter(|p| !entries(&format!("binaries/{p}")).is_empty())
        .collect();
    let refs = entries("extra/org.fmi-standard.fmi-ls-ref");
    if fmu_check::host3::Description3::is_fmi3(&xml) {
        return inspect3_text(&xml, &platforms, &refs);
    }
    let md = model_description::ModelDescription::from_xml(&xml)
        .map_err(|e| format!("modelDescription.xml does not parse: {e:?}"))?;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{} — {}",
        md.model_name,
        md.description.clone().unwrap_or_default()
    );
    let interfaces = if md.model_exchange.is_some() {
        "Co-Simulation and Model Exchange"
    } else {
        "Co-Simulation"
    };
    let _ = writeln!(
        o,
        "FMI {} {interfaces}, model identifier {}, GUID {}",
        md.fmi_version, md.co_simulation.model_identifier, md.guid
    );
    let show = |x: Option<model_description::XsDouble>| x.map_or("-".into(), |v| v.to_string());
    let experiment = md.default_experiment.as_ref().map(|d| {
        [
            show(d.start_time),
            show(d.stop_time),
            show(d.step_size),
            show(d.tolerance),
        ]
    });
    inspect_head(
        &mut o,
        md.generation_tool.as_deref(),
        experiment,
        &platforms,
        &refs,
    );
    for v in &md.model_variables.variables {
        let (ty, unit, range) = match &v.kind {
            VariableKind::Real(r) => {
                let unit = unit_text(r.unit.as_deref(), r.display_unit.as_deref());
                let range = range_text(r.min, r.max);
                ("Real", unit, range)
            }
            VariableKind::Integer(_) | VariableKind::Enumeration(_) => {
                let (min, max, _) = v.kind.integer_range().unwrap_or_default();
                let ty = if matches!(v.kind, VariableKind::Integer(_)) {
                    "Integer"
                } else {
                    "Enum"
                };
                (ty, String::new(), range_text(min, max))
            }
            VariableKind::Boolean(_) => ("Boolean", String::new(), String::new()),
            VariableKind::String(_) => ("String", String::new(), String::new()),
        };
        inspect_row(
            &mut o,
            [
                &v.value_reference.to_string(),
                &v.name,
                v.causality().as_str(),
                v.variability().as_str(),
                ty,
                &unit,
                &v.start_text().unwrap_or_default(),
                &range,
            ],
            v.description.as_deref().unwrap_or_default(),
        );
    }
    Ok(o)
}

/// The attributes of an XML element, unescaped.
fn attributes(e: &quick_xml::events::BytesStart) -> Result<Vec<(String, String)>, String> {
    e.attributes()
        .map(|a| {
            let a = a.map_err(|e| e.to_string())?;
            let raw = a.value.to_string();
            let v = quick_xml::escape::unescape(&raw)
                .map_err(|e| e.to_string())?
                .into_owned();
            Ok((a.key.into_inner().to_string(), v))
        })
        .collect()
}

/// `inspect` of an FMI 3.0 FMU: its header, interfaces, default experiment, binaries and
/// variables, read from the description's XML directly.
fn inspect3_text(xml: &str, platforms: &[String], refs: &[String]) -> Result<String, String> {
    use quick_xml::events::Event;
    use std::fmt::Write;
    let mut r = quick_xml::Reader::from_str(xml);
    let (mut root, mut de) = (Vec::new(), Vec::new());
    let mut interfaces: Vec<(String, String)> = Vec::new();
    let mut vars: Vec<(String, Vec<(String, String)>)> = Vec::new();
    let mut path: Vec<String> = Vec::new();
    loop {
        let ev = r
            .read_event()
            .map_err(|e| format!("modelDescription.xml does not parse: {e}"))?;
        let (e, empty) = match &ev {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                path.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = e.name().into_inner().to_string();
        let parent = path.last().map(String::as_str);
        match (parent, name.as_str()) {
            (None, "fmiModelDescription") => root = attributes(e)?,
            (
                Some("fmiModelDescription"),
                "CoSimulation" | "ModelExchange" | "ScheduledExecution",
            ) => {
                let id = attributes(e)?
                    .into_iter()
                    .find(|(k, _)| k == "modelIdentifier")
                    .map_or(String::new(), |(_, v)| v);
                interfaces.push((name.clone(), id));
            }
            (Some("fmiModelDescription"), "DefaultExperiment") => de = attributes(e)?,
            (Some("ModelVariables"), _) => vars.push((name.clone(), attributes(e)?)),
            // a String's or Binary's start is an element of its own
            (Some(_), "Start") if path.len() >= 2 && path[path.len() - 2] == "ModelVariables" => {
                if let (Some(v), Some((_, x))) = (
                    vars.last_mut(),
                    attributes(e)?.into_iter().find(|(k, _)| k == "value"),
                ) {
                    v.1.push(("start".into(), x));
                }
            }
            _ => {}
        }
        if !empty {
            path.push(name);
        }
    }
    let get = |a: &[(String, String)], k: &str| -> String {
        a.iter()
            .find(|(n, _)| n == k)
            .map_or(String::new(), |(_, v)| v.clone())
    };
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{} — {}",
        get(&root, "modelName"),
        get(&root, "description")
    );
    let names: Vec<String> = interfaces
        .iter()
        .map(|(i, _)| match i.as_str() {
            "CoSimulation" => "Co-Simulation".to_string(),
            "ModelExchange" => "Model Exchange".to_string(),
            _ => "Scheduled Execution".to_string(),
        })
        .collect();
    let ids: Vec<&str> = interfaces.iter().map(|(_, id)| id.as_str()).collect();
    let mut ids_unique = ids.clone();
    ids_unique.dedup();
    let _ = writeln!(
        o,
        "FMI {} {}, model identifier {}, instantiation token {}",
        get(&root, "fmiVersion"),
        names.join(" and "),
        ids_unique.join(" / "),
        get(&root, "instantiationToken")
    );
    let some = |a: &[(String, String)], k: &str| Some(get(a, k)).filter(|v| !v.is_empty());
    let experiment = (!de.is_empty()).then(|| {
        ["startTime", "stopTime", "stepSize", "tolerance"]
            .map(|k| some(&de, k).unwrap_or_else(|| "-".into()))
    });
    inspect_head(
        &mut o,
        some(&root, "generationTool").as_deref(),
        experiment,
        platforms,
        refs,
    );
    for (ty, a) in &vars {
        let unit = unit_text(
            some(a, "unit").as_deref(),
            some(a, "displayUnit").as_deref(),
        );
        inspect_row(
            &mut o,
            [
                &get(a, "valueReference"),
                &get(a, "name"),
                &some(a, "causality").unwrap_or_else(|| "local".into()),
                &some(a, "variability").unwrap_or_else(|| "continuous".into()),
                ty,
                &unit,
                &get(a, "start"),
                &range_text(some(a, "min"), some(a, "max")),
            ],
            &get(a, "description"),
        );
    }
    Ok(o)
}

/// The lines `inspect` prints after the interfaces, FMI 2.0 and 3.0 alike: the generating
/// tool, the default experiment (start, stop, step, tolerance), the platforms, the reference
/// results and the variables' header.
fn inspect_head(
    o: &mut String,
    tool: Option<&str>,
    experiment: Option<[String; 4]>,
    platforms: &[String],
    refs: &[String],
) {
    use std::fmt::Write;
    if let Some(t) = tool {
        let _ = writeln!(o, "generated by {t}");
    }
    if let Some([start, stop, step, tol]) = experiment {
        let _ = writeln!(
            o,
            "default experiment: {start} s to {stop} s, step {step} s, tolerance {tol}"
        );
    }
    let _ = writeln!(o, "binaries: {}", platforms.join(", "));
    if !refs.is_empty() {
        let _ = writeln!(o, "reference results (FMI-LS-REF): {}", refs.join(", "));
    }
    let _ = writeln!(
        o,
        "\n{:>5}  {:<28} {:<11} {:<10} {:<11} {:<14} {:>14}  {:<22} description",
        "vr", "name", "causality", "variab.", "type", "unit [display]", "start", "range"
    );
}

/// One variable's line of `inspect`: vr, name, causality, variability, type, unit, start,
/// range, and the description cut at 60 characters.
fn inspect_row(o: &mut String, cells: [&str; 8], description: &str) {
    use std::fmt::Write;
    let [vr, name, causality, variability, ty, unit, start, range] = cells;
    let mut desc = description.to_string();
    if desc.chars().count() > 60 {
        desc = desc.chars().take(59).collect::<String>() + "…";
    }
    let _ = writeln!(
        o,
        "{vr:>5}  {name:<28} {causality:<11} {variability:<10} {ty:<11} {unit:<14} {start:>14}  {range:<22} {desc}"
    );
}

/// `unit [display]`, or the unit alone when the display unit is none or the same.
fn unit_text(unit: Option<&str>, display: Option<&str>) -> String {
    match (unit, display) {
        (Some(u), Some(d)) if d != u => format!("{u} [{d}]"),
        (Some(u), _) => u.to_string(),
        _ => String::new(),
    }
}

/// `min … max` of a variable, empty when it has neither.
fn range_text<T: std::fmt::Display>(min: Option<T>, max: Option<T>) -> String {
    match (min, max) {
        (None, None) => String::new(),
        (a, b) => format!(
            "{} … {}",
            a.map_or("-inf".into(), |x| x.to_string()),
            b.map_or("inf".into(), |x| x.to_string())
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_names_come_from_crate_names() {
        assert_eq!(ident_of("demo"), "Demo");
        assert_eq!(ident_of("hydraulic-cylinder"), "HydraulicCylinder");
        assert_eq!(ident_of("my_lag_2"), "MyLag2");
    }
}
