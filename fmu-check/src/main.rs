//! `fmu-check FMU [--sequences N] [--seed S] [--steps N] [--json FILE] [--preload LIB]`: runs every
//! check on an FMI 2.0 Co-Simulation FMU, prints the report, writes it as JSON when
//! asked, and exits with 1 when the FMU deviates from the standard (2 on bad usage).
use fmu_check::check::{check, Options};
use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let mut fmu: Option<PathBuf> = None;
    let mut json: Option<PathBuf> = None;
    let mut o = Options::default();
    let mut child = false;
    let usage = "usage: fmu-check FMU [--sequences N] [--seed S] [--steps N] [--json FILE] [--preload LIB]\n  --preload LIB  load LIB globally first (a PythonFMU FMU needs libpython)";
    while let Some(a) = args.next() {
        let mut num = |what: &str| -> u64 {
            args.next().and_then(|v| v.parse().ok()).unwrap_or_else(|| {
                eprintln!("{what} needs a number\n{usage}");
                std::process::exit(2)
            })
        };
        match a.as_str() {
            "--sequences" => o.sequences = num("--sequences"),
            "--seed" => o.seed = num("--seed"),
            "--steps" => o.steps = num("--steps") as usize,
            "--json" => json = args.next().map(PathBuf::from),
            "--preload" => {
                let lib = PathBuf::from(args.next().unwrap_or_default());
                if let Err(e) = fmu_check::host::preload(&lib) {
                    eprintln!("{e}");
                    std::process::exit(2)
                }
                o.preload.push(lib);
            }
            "--fuzz-child" => child = true,
            "-h" | "--help" => {
                println!("{usage}");
                return;
            }
            _ if fmu.is_none() => fmu = Some(PathBuf::from(a)),
            _ => {
                eprintln!("unexpected argument '{a}'\n{usage}");
                std::process::exit(2)
            }
        }
    }
    let Some(fmu) = fmu else {
        eprintln!("{usage}");
        std::process::exit(2)
    };
    if child {
        // SAFETY: set before any thread is started.
        std::env::set_var("FMU_CHECK_CHILD", "1");
        std::process::exit(fmu_check::check::fuzz_child(&fmu, &o));
    }
    o.isolate = std::env::current_exe().ok();
    let report = check(&fmu, &o);
    print!("{}", report.text());
    if let Some(j) = json {
        if let Err(e) = std::fs::write(&j, report.json()) {
            eprintln!("cannot write {}: {e}", j.display());
            std::process::exit(2)
        }
    }
    std::process::exit(if report.deviations() == 0 { 0 } else { 1 })
}
