//! The `fmu-check` command line, shared by the `fmu-check` binary and `cargo fmu check`.
use crate::check::{check, Options};
use std::path::PathBuf;

/// Runs the command line `args` (without the program name); returns the exit code.
pub fn run(args: Vec<String>) -> i32 {
    let mut args = args.into_iter();
    let mut fmu: Option<PathBuf> = None;
    let mut json: Option<PathBuf> = None;
    let mut o = Options::default();
    let mut child = false;
    let usage = "usage: fmu-check FMU [--sequences N] [--seed S] [--steps N] [--json FILE] [--preload LIB] [--strict]\n  --preload LIB  load LIB globally first (a PythonFMU FMU needs libpython)\n  --strict       fail on robustness findings too (wrong use answered badly), not only on deviations\nexit code: 0 no deviation (and with --strict no robustness finding), 1 otherwise, 2 bad arguments";
    while let Some(a) = args.next() {
        let mut num = |what: &str| -> Option<u64> {
            let n = args.next().and_then(|v| v.parse().ok());
            if n.is_none() {
                eprintln!("{what} needs a number\n{usage}");
            }
            n
        };
        match a.as_str() {
            "--sequences" => match num("--sequences") {
                Some(n) => o.sequences = n,
                None => return 2,
            },
            "--seed" => match num("--seed") {
                Some(n) => o.seed = n,
                None => return 2,
            },
            "--steps" => match num("--steps") {
                Some(n) => o.steps = n as usize,
                None => return 2,
            },
            "--json" => json = args.next().map(PathBuf::from),
            "--preload" => {
                let lib = PathBuf::from(args.next().unwrap_or_default());
                if let Err(e) = crate::host::preload(&lib) {
                    eprintln!("{e}");
                    return 2;
                }
                o.preload.push(lib);
            }
            "--fuzz-child" => {
                child = true;
                match args.next().as_deref().and_then(crate::child::Fuzzer::parse) {
                    Some(f) => o.fuzzer = Some(f),
                    None => {
                        eprintln!("--fuzz-child needs cs, me or fmi3");
                        return 2;
                    }
                }
            }
            "--unpacked" => o.unpacked = args.next().map(PathBuf::from),
            "--strict" => o.strict = true,
            "-h" | "--help" => {
                println!("{usage}");
                return 0;
            }
            _ if fmu.is_none() => fmu = Some(PathBuf::from(a)),
            _ => {
                eprintln!("unexpected argument '{a}'\n{usage}");
                return 2;
            }
        }
    }
    let Some(fmu) = fmu else {
        eprintln!("{usage}");
        return 2;
    };
    if child {
        return crate::child::fuzz_child(&fmu, &o);
    }
    o.isolate = std::env::current_exe().ok();
    let report = check(&fmu, &o);
    print!("{}", report.text());
    if let Some(j) = json {
        if let Err(e) = std::fs::write(&j, report.json()) {
            eprintln!("cannot write {}: {e}", j.display());
            return 2;
        }
    }
    let failing = if o.strict {
        report.problems()
            - report
                .findings
                .iter()
                .filter(|f| f.class == crate::check::Class::NotChecked)
                .count()
    } else {
        report.deviations()
    };
    if failing == 0 {
        0
    } else {
        1
    }
}
