//! The random call sequences, of every kind (FMI 2.0 Co-Simulation, FMI 2.0 Model Exchange,
//! FMI 3.0), in child processes: a crash inside the FMU ends a child, not the checker. The
//! parent names the sequence that crashed from the child's last words, replays it traced
//! to name the call, and starts a new child at the next sequence, so every sequence asked
//! for runs. Failures are grouped by kind ([`Failures`]); each kind is shrunk once.
use crate::fuzz::{self, Failure, Fmu};
use crate::fuzz3::Fmu3;
use crate::fuzz_me::MeFmu;
use crate::host::*;
use crate::report::{at_seed, failure_key, Failures, Options, Outcome};
use std::io::Write;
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

pub use crate::report::Fuzzer;

pub use crate::report::CALLS;

/// An FMU loaded for one kind of sequences.
enum Loaded {
    Cs(Fmu),
    Me(MeFmu),
    Fmi3(Fmu3),
}

impl Loaded {
    /// Loads the FMU at `path` (or the one already unpacked in `at`) for `fuzzer`.
    fn open(
        fuzzer: Fuzzer,
        path: &Path,
        at: Option<&Path>,
        strict: bool,
    ) -> Result<Loaded, String> {
        let u2 = || match at {
            Some(dir) => Unpacked::at(dir),
            None => Unpacked::open(path),
        };
        Ok(match fuzzer {
            Fuzzer::Cs => {
                let mut f = Fmu::new(u2()?);
                f.strict = strict;
                Loaded::Cs(f)
            }
            Fuzzer::Me => {
                let mut f = MeFmu::new(u2()?).ok_or("the FMU has no Model Exchange interface")?;
                f.strict = strict;
                Loaded::Me(f)
            }
            Fuzzer::Fmi3 => {
                let u = match at {
                    Some(dir) => crate::host3::Unpacked3::at(dir)?,
                    None => crate::host3::Unpacked3::open(path)?,
                };
                let mut f = Fmu3::from_unpacked(u)?;
                f.strict = strict;
                Loaded::Fmi3(f)
            }
        })
    }

    fn run(&self, seed: u64, skip: &[bool]) -> Result<(), Failure> {
        match self {
            Loaded::Cs(f) => fuzz::sequence(f, seed, CALLS, skip),
            Loaded::Me(f) => crate::fuzz_me::sequence_me_skipping(f, seed, CALLS, skip),
            Loaded::Fmi3(f) => {
                let kinds = f.fuzz_kinds();
                let kind = kinds[(seed % kinds.len() as u64) as usize];
                crate::fuzz3::sequence3_skipping(f, kind, seed, CALLS, skip)
            }
        }
    }

    /// Runs the sequences `from .. from + n` into `failures` (a new kind of failure shrunk
    /// to a minimal reproducer); in a child, each is announced before it runs and each
    /// failure printed as it happens.
    fn sequences(&self, from: u64, n: u64, failures: &mut Failures, child: bool) {
        let mut out = std::io::stdout();
        for seed in from..from + n {
            if child {
                let _ = writeln!(out, "SEQ {seed}");
                let _ = out.flush();
            }
            if let Err(e) = self.run(seed, &[false; CALLS]) {
                let key = failure_key(&e.message);
                let mut detail = None;
                failures.add(seed, &key, || {
                    let min = fuzz::shrink_with(CALLS, &e, |skip| self.run(seed, skip));
                    let d = at_seed(seed, min.step, &min.message, &min.trace);
                    detail = Some(d.clone());
                    d
                });
                if child {
                    // one line per failure: the parent regroups them
                    let d = detail.unwrap_or_default().replace('\n', " ");
                    let _ = writeln!(out, "FAIL {seed}\t{key}\t{d}");
                    let _ = out.flush();
                }
            }
        }
    }
}

/// The child's side (`fmu-check --fuzz-child KIND`): the sequences of `o`, each announced on
/// stdout before it runs (and each call on stderr with `FMU_CHECK_TRACE`), every failure on
/// a line of its own, and `DONE` at the end.
pub fn fuzz_child(path: &Path, o: &Options) -> i32 {
    let fuzzer = o.fuzzer.unwrap_or(Fuzzer::Cs);
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let loaded = Loaded::open(fuzzer, path, o.unpacked.as_deref(), o.strict)?;
        let mut failures = Failures::default();
        loaded.sequences(o.seed, o.sequences, &mut failures, true);
        Ok::<(), String>(())
    }));
    match r {
        Ok(Ok(())) => {
            println!("DONE");
            0
        }
        Ok(Err(e)) => {
            println!("ERROR {}", e.replace('\n', " "));
            1
        }
        Err(_) => {
            println!("ERROR a panic in the checker");
            1
        }
    }
}

/// The sequences of `fuzzer` in child processes of `exe`, the FMU unpacked in `dir`.
pub(crate) fn fuzz_in_child(
    exe: &Path,
    path: &Path,
    dir: &Path,
    o: &Options,
    fuzzer: Fuzzer,
) -> Outcome {
    let child = |from: u64, n: u64, trace: bool| {
        let mut c = std::process::Command::new(exe);
        c.arg("--fuzz-child")
            .arg(fuzzer.arg())
            .arg(path)
            .arg("--unpacked")
            .arg(dir);
        for p in &o.preload {
            c.arg("--preload").arg(p);
        }
        if o.strict {
            c.arg("--strict");
        }
        c.args(["--seed", &from.to_string(), "--sequences", &n.to_string()]);
        if trace {
            c.env("FMU_CHECK_TRACE", "1");
        }
        watched(c).map_err(|e| format!("cannot run {}: {e}", exe.display()))
    };
    let mut failures = Failures::default();
    let (mut next, end) = (o.seed, o.seed + o.sequences);
    let mut ran = 0u64;
    while next < end {
        let out = child(next, end - next, false)?;
        let stdout = out.stdout.clone();
        let mut last_seq = None;
        let mut done = false;
        for line in stdout.lines() {
            if let Some(s) = line.strip_prefix("SEQ ") {
                last_seq = s.trim().parse::<u64>().ok();
                ran += 1;
            } else if let Some(rest) = line.strip_prefix("FAIL ") {
                let mut parts = rest.splitn(3, '\t');
                let (seed, key, detail) = (parts.next(), parts.next(), parts.next());
                if let (Some(seed), Some(key), Some(detail)) = (seed, key, detail) {
                    let seed = seed.parse().unwrap_or(0);
                    failures.add(seed, key, || detail.to_string());
                }
            } else if line == "DONE" {
                done = true;
            } else if let Some(e) = line.strip_prefix("ERROR ") {
                return Err(format!("the sequences could not start: {e}"));
            }
        }
        if done {
            break;
        }
        // no DONE: the FMU took the child down in sequence `last_seq`, or it hung there
        let how = if out.hung {
            format!(
                "no progress for {} s: the checker stopped it",
                hang_limit().as_secs()
            )
        } else {
            match out.status.code() {
                Some(c) => format!("exit code {c}"),
                None => {
                    use std::os::unix::process::ExitStatusExt;
                    format!("signal {}", out.status.signal().unwrap_or(0))
                }
            }
        };
        let what = if out.hung {
            "hung in"
        } else {
            "crashed the process"
        };
        let Some(seed) = last_seq else {
            return Err(format!(
                "the FMU {what} the checking process ({how}) before a sequence ran"
            ));
        };
        let traced = child(seed, 1, true)?;
        let stderr = traced.stderr.clone();
        let calls: Vec<&str> = stderr
            .lines()
            .filter_map(|l| l.strip_prefix("CALL "))
            .collect();
        let last = calls.last().copied().unwrap_or("(no call traced)");
        let before: Vec<&str> = calls.iter().rev().skip(1).take(6).rev().copied().collect();
        // the trace's lines are "STEP: CALL" (FMI 2.0) or "CALL" (FMI 3.0)
        let call = |l: &str| match l.split_once(": ") {
            Some((step, name)) if step.parse::<usize>().is_ok() => format!("call {step}, {name}"),
            Some((_, name)) => name.to_string(),
            None => l.to_string(),
        };
        let m = format!(
            "the FMU {what} ({how}) at {} (the calls before it: {})",
            call(last),
            if before.is_empty() {
                "none".to_string()
            } else {
                before
                    .iter()
                    .map(|l| call(l))
                    .collect::<Vec<_>>()
                    .join(", ")
            }
        );
        // a crash on a NULL the standard forbids is the FMU's answer to wrong use
        let mark = if last.ends_with(fuzz::NULL_MARK) {
            crate::report::ROBUSTNESS
        } else {
            ""
        };
        let name = last.split_once(": ").map_or(last, |(_, n)| n);
        let key = failure_key(&format!("{mark}{what} at {name}"));
        failures.add(seed, &key, || format!("{mark}seed {seed}: {m}"));
        next = seed + 1;
    }
    failures.outcome(ran, o.sequences, fuzzer.pass(o.sequences))
}

/// A child's run: what it printed, how it ended, and whether the checker stopped it.
struct Watched {
    stdout: String,
    stderr: String,
    status: std::process::ExitStatus,
    hung: bool,
}

/// How long a child may print nothing before it counts as hung (`FMU_CHECK_HANG_SECONDS`,
/// default 120 s: a sequence of this project's robot takes milliseconds).
fn hang_limit() -> std::time::Duration {
    let s = std::env::var("FMU_CHECK_HANG_SECONDS")
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
        .unwrap_or(120);
    std::time::Duration::from_secs(s.max(1))
}

/// Runs `c` to its end, or kills it when it prints nothing on stdout or stderr for
/// [`hang_limit`] (an FMU caught in a loop must not hang the checker).
fn watched(mut c: std::process::Command) -> std::io::Result<Watched> {
    use std::io::BufRead;
    use std::process::Stdio;
    use std::sync::mpsc;
    let mut proc = c.stdout(Stdio::piped()).stderr(Stdio::piped()).spawn()?;
    let (tx, rx) = mpsc::channel::<(bool, String)>();
    let readers: Vec<_> = [
        proc.stdout
            .take()
            .map(|r| Box::new(r) as Box<dyn std::io::Read + Send>),
        proc.stderr
            .take()
            .map(|r| Box::new(r) as Box<dyn std::io::Read + Send>),
    ]
    .into_iter()
    .enumerate()
    .filter_map(|(k, r)| r.map(|r| (k == 0, r)))
    .map(|(is_out, r)| {
        let tx = tx.clone();
        std::thread::spawn(move || {
            for line in std::io::BufReader::new(r).lines().map_while(Result::ok) {
                if tx.send((is_out, line)).is_err() {
                    break;
                }
            }
        })
    })
    .collect();
    drop(tx);
    let (mut stdout, mut stderr, mut hung) = (String::new(), String::new(), false);
    loop {
        match rx.recv_timeout(hang_limit()) {
            Ok((true, l)) => {
                stdout.push_str(&l);
                stdout.push('\n');
            }
            Ok((false, l)) => {
                stderr.push_str(&l);
                stderr.push('\n');
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {
                hung = true;
                let _ = proc.kill();
                break;
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
    }
    let status = proc.wait()?;
    for r in readers {
        let _ = r.join();
    }
    // what the readers had left after the kill
    while let Ok((is_out, l)) = rx.try_recv() {
        let s = if is_out { &mut stdout } else { &mut stderr };
        s.push_str(&l);
        s.push('\n');
    }
    Ok(Watched {
        stdout,
        stderr,
        status,
        hung,
    })
}

/// The sequences of `fuzzer` in this process (a crash of the FMU ends it).
pub(crate) fn fuzz_here(path: &Path, dir: Option<&Path>, o: &Options, fuzzer: Fuzzer) -> Outcome {
    let loaded = Loaded::open(fuzzer, path, dir, o.strict)?;
    let mut failures = Failures::default();
    loaded.sequences(o.seed, o.sequences, &mut failures, false);
    failures.outcome(o.sequences, o.sequences, fuzzer.pass(o.sequences))
}

/// The sequences of `fuzzer`, in child processes when `o.isolate` names the checker.
pub(crate) fn fuzz(path: &Path, dir: &Path, o: &Options, fuzzer: Fuzzer) -> Outcome {
    match &o.isolate {
        Some(exe) => fuzz_in_child(exe, path, dir, o, fuzzer),
        None => fuzz_here(path, Some(dir), o, fuzzer),
    }
}
