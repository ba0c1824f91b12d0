//! Every binary the shipped FMUs carry is run here, not only built: the win64 DLLs under wine
//! and the aarch64 Linux libraries under qemu-user, each by `tests/c/c_master.c` compiled for
//! that platform (mingw-w64, Debian's aarch64 gcc), doing what the linux64 build of the same
//! master does natively: the default experiment, an FMU state saved and restored, serialised
//! and deserialised, with the second half repeated bit for bit, and GlueProbe's panic coming
//! back as fmi2Fatal. The outputs are compared with the linux64 run value by value and must be
//! identical to the bit: the physics takes its transcendental functions from the `libm` crate,
//! the same code on every platform, not from the platform's C library (with mingw's, win64 had
//! differed from linux64 by up to 1.9e-7 of an output's range, in the y velocity of the tool,
//! an output that stays near zero). The largest relative difference is reported all the same,
//! in target/platforms/agreement.txt.
//!
//! Needs the Debian packages `make cross-tools` installs (wine64, qemu-user-static, the
//! mingw-w64 and aarch64 gcc); `make test` runs that first.
use integration_tests::*;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The relative agreement asked of another platform's binary with linux64: none at all.
const BAR: f64 = 0.0;

/// Where the test hosts of the other platforms are built.
fn hosts_dir() -> PathBuf {
    let d = root().join("target/cross-hosts");
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn compile(cc: &str, args: &[&str], out: &Path, srcs: &[PathBuf]) {
    let status = Command::new(cc)
        .args(["-O2", "-Wall", "-o"])
        .arg(out)
        .args(srcs)
        .arg("-I")
        .arg(fmi2_headers())
        .args(args)
        .status()
        .unwrap_or_else(|e| panic!("{cc}: {e} (make cross-tools installs it)"));
    assert!(status.success(), "{cc} failed for {}", out.display());
}

/// Runs the platform's C master with these arguments.
type Runner = Box<dyn Fn(&[String]) -> std::process::Output>;

/// One platform's way of running the C master.
struct Emulated {
    name: &'static str,
    /// The FMU whose `binaries/<folder>` this platform's master loads, and the folder.
    fmu: fn(&str) -> PathBuf,
    folder: &'static str,
    run: Runner,
}

fn win64() -> Emulated {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    let exe = BUILT
        .get_or_init(|| {
            let d = hosts_dir();
            let exe = d.join("c_master.exe");
            compile(
                "x86_64-w64-mingw32-gcc",
                &["-D__USE_MINGW_ANSI_STDIO=1", "-DFMI_PLATFORM=\"win64\""],
                &exe,
                &[root().join("tests/c/c_master.c")],
            );
            // wine 8 has no bcryptprimitives.dll (every Windows 10 and later has): the stub
            // goes next to the host, where LoadLibrary looks first
            compile(
                "x86_64-w64-mingw32-gcc",
                &["-shared", "-ladvapi32"],
                &d.join("bcryptprimitives.dll"),
                &[root().join("tests/c/bcryptprimitives.c")],
            );
            exe
        })
        .clone();
    let prefix = root().join("target/wine-prefix");
    Emulated {
        name: "win64 (x86_64-pc-windows-gnu, under wine)",
        fmu: |id| fmu_of(id, ""),
        folder: "win64",
        run: Box::new(move |args| {
            Command::new("/usr/lib/wine/wine64")
                .arg(&exe)
                .args(args)
                .env("WINEPREFIX", &prefix)
                .env("WINEDEBUG", "-all")
                .env("WINEDLLOVERRIDES", "mscoree,mshtml=") // no Mono/Gecko prompts
                .output()
                .expect("run wine64 (make cross-tools installs it)")
        }),
    }
}

fn aarch64() -> Emulated {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    let exe = BUILT
        .get_or_init(|| {
            let exe = hosts_dir().join("c_master.aarch64");
            compile(
                "aarch64-linux-gnu-gcc",
                &["-ldl"],
                &exe,
                &[root().join("tests/c/c_master.c")],
            );
            exe
        })
        .clone();
    Emulated {
        name: "aarch64 Linux (aarch64-unknown-linux-gnu, under qemu-user)",
        // the FMI 2.0 FMU for ARM hosts: its linux64 folder holds the aarch64 library
        fmu: |id| fmu_of(id, "aarch64-linux"),
        folder: "linux64",
        run: Box::new(move |args| {
            Command::new("qemu-aarch64-static")
                .args(["-L", "/usr/aarch64-linux-gnu"])
                .arg(&exe)
                .args(args)
                .output()
                .expect("run qemu-aarch64-static (make cross-tools installs it)")
        }),
    }
}

/// The packaged FMU of `id` (shipped or fixture) in the subfolder `sub` of its output folder.
fn fmu_of(id: &str, sub: &str) -> PathBuf {
    let r = registry().into_iter().find(|r| r.id == id).unwrap();
    let p = r.packaged();
    let p = p.parent().unwrap().join(sub).join(p.file_name().unwrap());
    assert!(p.exists(), "{} is missing: run `make fmu`", p.display());
    p
}

fn native(args: &[String]) -> std::process::Output {
    Command::new(c_master()).args(args).output().unwrap()
}

/// The numeric rows of the master's output and its `#` lines.
fn parse(out: &std::process::Output, what: &str) -> (Vec<Vec<f64>>, Vec<String>) {
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{what}: exit {:?}\nstdout tail: {}\nstderr: {}",
        out.status.code(),
        text.lines().rev().take(5).collect::<Vec<_>>().join("\n"),
        String::from_utf8_lossy(&out.stderr)
    );
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    for l in text.lines() {
        if let Some(n) = l.strip_prefix('#') {
            notes.push(n.to_string());
        } else if !l.trim().is_empty() {
            rows.push(
                l.split(',')
                    .map(|v| {
                        v.trim()
                            .parse::<f64>()
                            .unwrap_or_else(|_| panic!("{what}: {l}"))
                    })
                    .collect(),
            );
        }
    }
    (rows, notes)
}

/// The largest relative difference between two runs, value by value (a value is compared
/// relative to the larger of the two magnitudes, or to 1e-12 of its column's largest magnitude
/// when both are smaller than that: an output crossing zero), with where it is.
fn largest_difference(a: &[Vec<f64>], b: &[Vec<f64>], names: &[String]) -> (f64, String) {
    assert_eq!(a.len(), b.len(), "the runs have different lengths");
    let cols = a[0].len();
    let scale: Vec<f64> = (0..cols)
        .map(|j| a.iter().map(|r| r[j].abs()).fold(0.0, f64::max))
        .collect();
    let mut worst = (0.0, String::from("every value identical"));
    for (ra, rb) in a.iter().zip(b) {
        assert_eq!(ra.len(), rb.len());
        for j in 0..cols {
            let (x, y) = (ra[j], rb[j]);
            assert!(
                x.is_finite() && y.is_finite(),
                "{} at t = {}",
                names[j],
                ra[0]
            );
            if x == y {
                continue;
            }
            let d = (x - y).abs() / x.abs().max(y.abs()).max(1e-12 * scale[j]);
            if d > worst.0 {
                worst = (
                    d,
                    format!("{} at t = {}: {x:e} against {y:e}", names[j], ra[0]),
                );
            }
        }
    }
    worst
}

/// What each FMU is run with: its default experiment, its Real outputs, and inputs held at a
/// value that makes it do something (the clog is pushed into).
fn programme(u: &Unpacked, id: &str) -> (Vec<String>, Vec<String>) {
    use model_description::{Causality, VariableKind};
    let md = u.description();
    let d = md.default_experiment.clone().expect("a default experiment");
    let stop = d.stop_time.map_or(1.0, |x| x.0);
    let step = d.step_size.map_or(0.01, |x| x.0);
    let outs: Vec<_> = md
        .model_variables
        .variables
        .iter()
        .filter(|v| v.causality() == Causality::Output && matches!(v.kind, VariableKind::Real(_)))
        .collect();
    assert!(!outs.is_empty(), "{id} has Real outputs");
    let vrs: Vec<String> = outs.iter().map(|v| v.value_reference.to_string()).collect();
    let mut args = vec![
        u.dir.path().display().to_string(),
        id.to_string(),
        u.guid(),
        "state".into(),
        stop.to_string(),
        step.to_string(),
        vrs.join(","),
    ];
    if id == "ClogContact" {
        // the tool 0.5 mm into the clog, advancing at 5 mm/s
        let face = md
            .model_variables
            .variables
            .iter()
            .find(|v| v.name == "x_clog")
            .and_then(|v| v.start_text())
            .map_or(0.0, |s| s.parse::<f64>().unwrap());
        args.push(format!("{}={}", u.vr("v_tip"), 0.005));
        args.push(format!("{}={}", u.vr("x_tip"), face + 0.0005));
    }
    let mut names = vec!["time".to_string()];
    names.extend(outs.iter().map(|v| v.name.clone()));
    (args, names)
}

/// Unpacks `fmu` and checks that it carries `folder`.
fn unpack_with(fmu: &Path, id: &str, folder: &str) -> Unpacked {
    let u = Unpacked::from_file(fmu, id);
    let ext = if folder.starts_with("win") {
        "dll"
    } else {
        "so"
    };
    let lib = u.dir.path().join(format!("binaries/{folder}/{id}.{ext}"));
    assert!(
        lib.exists(),
        "{} carries no {}",
        fmu.display(),
        lib.display()
    );
    u
}

fn report(line: &str) {
    println!("{line}");
    let dir = root().join("target/platforms");
    std::fs::create_dir_all(&dir).unwrap();
    use std::io::Write;
    let mut f = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(dir.join("agreement.txt"))
        .unwrap();
    writeln!(f, "{line}").unwrap();
}

fn runs_and_agrees(p: Emulated) {
    for id in shipped() {
        let host = Unpacked::from_file(&fmu_of(&id, ""), &id);
        let (args, names) = programme(&host, &id);
        let (want, notes) = parse(&native(&args), &format!("{id} linux64"));
        assert_eq!(
            notes.iter().filter(|n| n.ends_with("identical")).count(),
            2,
            "{notes:?}"
        );
        let u = unpack_with(&(p.fmu)(&id), &id, p.folder);
        let mut theirs = args.clone();
        theirs[0] = u.dir.path().display().to_string();
        let t = std::time::Instant::now();
        let out = (p.run)(&theirs);
        let wall = t.elapsed().as_secs_f64();
        let (got, notes) = parse(&out, &format!("{id} {}", p.name));
        for n in &notes {
            assert!(!n.contains("DIFFERENT"), "{id} {}: {n}", p.name);
        }
        assert_eq!(
            notes.iter().filter(|n| n.ends_with("identical")).count(),
            2,
            "{id} {}: the state checks ran: {notes:?}",
            p.name
        );
        assert!(want.len() > 10, "{id}: {} rows", want.len());
        assert_eq!(want[0].len(), names.len(), "{id}: every output is printed");
        let (worst, at) = largest_difference(&want, &got, &names);
        report(&format!(
            "{id} on {}: {} rows × {} outputs, largest relative difference to linux64 {worst:.1e} ({at}); state restore and deserialisation repeat the run bit for bit; {wall:.1} s",
            p.name,
            got.len(),
            names.len() - 1,
        ));
        assert!(
            worst <= BAR,
            "{id} on {}: {worst:e} > {BAR:e} ({at}); a transcendental function of the \
             platform's C library (f64::sin, exp, powf, ...) in the physics instead of libm's?",
            p.name
        );
    }
    // the panic firewall of the platform's build: GlueProbe's panic is fmi2Fatal there too
    let probe = test_fmu_path("GlueProbe");
    let fmu = if p.folder == "win64" {
        probe.clone()
    } else {
        probe.parent().unwrap().join("aarch64-linux/GlueProbe.fmu")
    };
    let u = unpack_with(&fmu, "GlueProbe", p.folder);
    let args = vec![
        u.dir.path().display().to_string(),
        "GlueProbe".into(),
        u.guid(),
        "panic".into(),
        u.vr("mode").to_string(),
    ];
    let (_, notes) = parse(&(p.run)(&args), &format!("GlueProbe {}", p.name));
    let joined = notes.join("\n");
    assert!(
        joined.contains("fmi2DoStep returned 4") && joined.contains("100% on purpose"),
        "{}: {joined}",
        p.name
    );
    assert!(
        joined.contains("a new instance's fmi2DoStep returned 0"),
        "{joined}"
    );
    report(&format!(
        "GlueProbe on {}: a panic in doStep returned fmi2Fatal with the message logged; a new instance stepped",
        p.name
    ));
}

#[test]
fn win64_binaries_run_under_wine_and_agree_with_linux64() {
    runs_and_agrees(win64());
}

#[test]
fn aarch64_binaries_run_under_qemu_and_agree_with_linux64() {
    runs_and_agrees(aarch64());
}
