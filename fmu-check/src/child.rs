//! The random call sequences in a child process: a crash inside the FMU ends the child, not
//! the checker, and the sequence it crashed in is named from the child's last words.
use crate::fuzz::{self, Fmu};
use crate::host::*;
use crate::report::{joined, robustness, Options, Outcome};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;

/// Whether the FMU at `path` is an FMI 3.0 FMU (read from its modelDescription.xml only).
pub fn is_fmi3(path: &Path) -> bool {
    let read = || -> Option<String> {
        let f = std::fs::File::open(path).ok()?;
        let mut z = zip::ZipArchive::new(f).ok()?;
        let mut e = z.by_name("modelDescription.xml").ok()?;
        let mut s = String::new();
        std::io::Read::read_to_string(&mut e, &mut s).ok()?;
        Some(s)
    };
    read().is_some_and(|xml| crate::host3::Description3::is_fmi3(&xml))
}

/// The child's side: the sequences of `o`, each announced on stdout before it runs (and
/// each call on stderr with `FMU_CHECK_TRACE`), the outcome on the last line.
pub fn fuzz_child(path: &Path, o: &Options) -> i32 {
    let r = catch_unwind(AssertUnwindSafe(|| fuzz_here(path, o)))
        .unwrap_or_else(|_| Err("panic in the checker".into()));
    match r {
        Ok(d) => {
            println!("RESULT PASS {d}");
            0
        }
        Err(d) => {
            println!("RESULT FAIL {d}");
            1
        }
    }
}

pub(crate) fn fuzz_in_child(exe: &Path, path: &Path, o: &Options) -> Outcome {
    let child = |trace: Option<u64>| {
        let mut c = std::process::Command::new(exe);
        c.arg("--fuzz-child").arg(path);
        for p in &o.preload {
            c.arg("--preload").arg(p);
        }
        if o.strict {
            c.arg("--strict");
        }
        match trace {
            Some(seed) => c.args(["--seed", &seed.to_string(), "--sequences", "1"]),
            None => c.args([
                "--seed",
                &o.seed.to_string(),
                "--sequences",
                &o.sequences.to_string(),
            ]),
        };
        if trace.is_some() {
            c.env("FMU_CHECK_TRACE", "1");
        }
        c.output()
            .map_err(|e| format!("cannot run {}: {e}", exe.display()))
    };
    let out = child(None)?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    if let Some(line) = stdout.lines().find_map(|l| l.strip_prefix("RESULT ")) {
        return match line.split_once(' ') {
            Some(("PASS", d)) => Ok(d.to_string()),
            Some((_, d)) => Err(d.to_string()),
            None => Err(line.to_string()),
        };
    }
    // no result: the FMU took the process down; find the sequence and the call
    let seed = stdout
        .lines()
        .rev()
        .find_map(|l| l.strip_prefix("SEQ "))
        .and_then(|s| s.trim().parse::<u64>().ok());
    let how = match out.status.code() {
        Some(c) => format!("exit code {c}"),
        None => {
            use std::os::unix::process::ExitStatusExt;
            format!("signal {}", out.status.signal().unwrap_or(0))
        }
    };
    let Some(seed) = seed else {
        return Err(format!(
            "the FMU crashed the checking process ({how}) before a sequence ran"
        ));
    };
    let traced = child(Some(seed))?;
    let stderr = String::from_utf8_lossy(&traced.stderr);
    let calls: Vec<&str> = stderr.lines().filter(|l| l.starts_with("CALL ")).collect();
    let last = calls.last().copied().unwrap_or("(no call traced)");
    let m = format!(
        "the FMU crashed the process ({how}) in sequence seed {seed} at {last} (after {} calls: {})",
        calls.len().saturating_sub(1),
        calls.iter().rev().skip(1).take(6).rev().copied().collect::<Vec<_>>().join(", ")
    );
    // a crash on a NULL the standard forbids is the FMU's answer to wrong use
    if last.ends_with(fuzz::NULL_MARK) {
        Err(robustness(m))
    } else {
        Err(m)
    }
}

pub(crate) fn fuzz_here(path: &Path, o: &Options) -> Outcome {
    if is_fmi3(path) {
        let mut f = crate::fuzz3::Fmu3::open(path)?;
        f.keeps_state_after_error = o.strict;
        return crate::fuzz3::fuzz3_here(&f, o);
    }
    {
        let mut f = Fmu::new(Unpacked::open(path)?);
        f.keeps_state_after_error = o.strict;
        {
            let mut failures: Vec<String> = Vec::new();
            let calls = 40;
            for seed in o.seed..o.seed + o.sequences {
                if o.isolate.is_none() && std::env::var_os("FMU_CHECK_CHILD").is_some() {
                    use std::io::Write;
                    println!("SEQ {seed}");
                    let _ = std::io::stdout().flush();
                }
                if let Err(e) = fuzz::sequence(&f, seed, calls, &vec![false; calls]) {
                    let min = fuzz::shrink(&f, seed, calls, &e);
                    let key = min
                        .message
                        .split("; last message")
                        .next()
                        .unwrap_or("")
                        .to_string();
                    if !failures.iter().any(|x| x.starts_with(&key)) {
                        failures.push(format!(
                            "{key} (seed {seed}; minimal reproducer: {})",
                            min.trace.join(", ")
                        ));
                    }
                    if failures.len() >= 8 {
                        break;
                    }
                }
            }
            if failures.is_empty() {
                Ok(format!(
                    "{} sequences of {calls} calls, every status as the FMI 2.0 life-cycle predicts",
                    o.sequences
                ))
            } else {
                Err(joined(&failures))
            }
        }
    }
}
