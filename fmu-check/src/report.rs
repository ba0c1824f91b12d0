//! The report's vocabulary: a finding and its class, the options of a run, the report as
//! text and JSON, and how a check's outcome becomes a finding (each check inside
//! `catch_unwind`). A leaf but for the host's status type.
use crate::host::{Status, ERROR, FATAL};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// One result: which check, whether the FMU behaved as the standard asks, and what it did.
#[derive(Debug, Clone)]
pub struct Finding {
    pub check: String,
    /// The check passed (`class == Class::Pass`).
    pub passed: bool,
    pub class: Class,
    pub detail: String,
    /// The clauses of the standard the check holds the FMU to.
    pub clause: &'static str,
}

/// The clauses of the standard a check holds the FMU to, by the check's name.
pub fn clause_of(check: &str) -> &'static str {
    let fmi3 = check.starts_with("FMI 3.0");
    let after = |p: &str| check.strip_prefix(p).is_some();
    match check {
        "description rules" => "FMI 2.0.4 §2.2, the description schema",
        "unpack" | "binary" => "FMI 2.0.4 §2.3, the FMU archive and its binaries",
        "version and platform" => "FMI 2.0.4 §2.1.4",
        "life-cycle" => "FMI 2.0.4 §4.2.2 and §4.2.4, the Co-Simulation state machine",
        "debug logging off" => "FMI 2.0.4 §2.1.5, loggingOn and the logger",
        "wrong GUID refused" => "FMI 2.0.4 §2.1.5, fmi2Instantiate",
        "illegal call sequence" => "FMI 2.0.4 §4.2.4, the table of allowed calls",
        "bad arguments" => "FMI 2.0.4 §2.1.3, §2.1.7 and §4.2.2",
        "non-finite inputs" => "FMI 2.0.4 §2.1.7",
        "reset and rerun" => "FMI 2.0.4 §2.1.6, fmi2Reset",
        "state save and restore" | "state serialisation" => "FMI 2.0.4 §2.1.8",
        "two interleaved instances" | "one instance per thread" => {
            "FMI 2.0.4 §2.1.5 and §4.3.1, canBeInstantiatedOnlyOncePerProcess"
        }
        "random call sequences" => {
            "FMI 2.0.4 §4.2.4, the table of allowed calls; §2.1.3, the statuses"
        }
        "Model Exchange random call sequences" => {
            "FMI 2.0.4 §3.2.3, the Model Exchange table of allowed calls; §2.1.3"
        }
        "FMI 3.0 FMU loads" => "FMI 3.0.1 §2.4.1 and §2.5, the description and the archive",
        "FMI 3.0 description" => "FMI 3.0.1 §2.4",
        "FMI 3.0 wrong token refused" => "FMI 3.0.1 §2.3.1, fmi3Instantiate*",
        "FMI 3.0 random call sequences" => {
            "FMI 3.0.1 §2.2.4 (a call not allowed in the state must return fmi3Error), the allowed calls of §2.3, §3.2.1 and §4.2.1"
        }
        _ if fmi3 && after("FMI 3.0 debug logging off") => "FMI 3.0.1 §2.3.1, loggingOn",
        _ if fmi3 && after("FMI 3.0 run") => {
            "FMI 3.0.1 §2.3, §3.2 and §4.2, the state machines; §4.2.1, fmi3DoStep"
        }
        _ => "",
    }
}

/// How a check ended.
///
/// A *deviation* breaks a rule the standard sets for an FMU that is used as the standard
/// says: a valid call refused, a wrong flag, a wrong or unrepeatable result, a crash. A
/// *robustness* finding is the FMU's answer to a use the standard itself calls wrong and
/// whose outcome it leaves open: a call accepted in a state the standard does not allow it
/// in, a bad argument taken, an instance that stays in its error state after an error (FMI
/// 2.0 §2.1.3 and FMI 3.0 §2.3.1 let it: the host must reset or free it), a refusal without
/// a message. This project's own FMUs are held to both (`Report::problems`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    Pass,
    Deviation,
    Robustness,
    /// The FMU uses a feature fmu-check cannot exercise: nothing was checked.
    NotChecked,
}

/// Marks a check's failure detail as a robustness finding ([`Class::Robustness`]).
pub(crate) const ROBUSTNESS: &str = "[robustness] ";
/// Marks a check's failure detail as [`Class::NotChecked`].
pub(crate) const NOT_CHECKED: &str = "[not checked] ";
/// Marks a check's failure detail as a deviation (the default for an unmarked detail; a
/// list of failures says it, so that its first item's own mark is not read as the list's).
pub(crate) const DEVIATION: &str = "[deviation] ";

/// `detail` marked as a robustness finding (once).
pub(crate) fn robustness(detail: impl Into<String>) -> String {
    let d = detail.into();
    if d.starts_with(ROBUSTNESS) {
        d
    } else {
        format!("{ROBUSTNESS}{d}")
    }
}

/// A status's name in FMI 2.0 (`v3` false) or FMI 3.0.
pub fn status_name(s: Status, v3: bool) -> String {
    let name = match s {
        0 => "OK",
        1 => "Warning",
        2 => "Discard",
        3 => "Error",
        4 => "Fatal",
        5 if !v3 => "Pending",
        _ => return format!("the status {s}, which is none of the standard's"),
    };
    format!("{}{name}", if v3 { "fmi3" } else { "fmi2" })
}

/// Several statuses' names, each once, joined by "or".
pub fn status_names(ss: &[Status], v3: bool) -> String {
    let mut seen: Vec<Status> = Vec::new();
    for &s in ss {
        if !seen.contains(&s) {
            seen.push(s);
        }
    }
    seen.sort();
    let names: Vec<String> = seen.iter().map(|&s| status_name(s, v3)).collect();
    if names.is_empty() {
        "nothing".into()
    } else {
        names.join(" or ")
    }
}

/// The class of one failure's detail, read from its mark.
fn class_of(detail: &str) -> Class {
    if detail.starts_with(ROBUSTNESS) {
        Class::Robustness
    } else if detail.starts_with(NOT_CHECKED) {
        Class::NotChecked
    } else {
        Class::Deviation
    }
}

/// The detail without its class mark.
fn unmarked(detail: &str) -> &str {
    [ROBUSTNESS, NOT_CHECKED, DEVIATION]
        .iter()
        .find_map(|m| detail.strip_prefix(m))
        .unwrap_or(detail)
}

/// The failures of random sequences, grouped: the sequences whose failure has the same key
/// (the call, the status and the state, not the arguments or the seed) are one group, shown
/// once with its first reproducer and the number of sequences that showed it.
#[derive(Default)]
pub(crate) struct Failures {
    groups: Vec<(String, String, Vec<u64>)>,
}

impl Failures {
    /// Records the failure of sequence `seed` with group `key`; `detail` (marked with its
    /// class) is kept for the first of its group only.
    pub fn add(&mut self, seed: u64, key: &str, detail: impl FnOnce() -> String) {
        match self.groups.iter_mut().find(|g| g.0 == key) {
            Some(g) => g.2.push(seed),
            None => self.groups.push((key.to_string(), detail(), vec![seed])),
        }
    }
    /// Every group as one detail: each item with its class and how many sequences showed
    /// it; the detail's class is the worst of its items' (a deviation if any is one).
    pub fn outcome(&self, ran: u64, asked: u64, pass: String) -> Outcome {
        if self.groups.is_empty() {
            return Ok(pass);
        }
        let items: Vec<String> = self
            .groups
            .iter()
            .map(|(_, d, seeds)| {
                let times = if seeds.len() == 1 {
                    String::new()
                } else {
                    let more: Vec<String> = seeds
                        .iter()
                        .skip(1)
                        .take(5)
                        .map(|s| s.to_string())
                        .collect();
                    format!(
                        " [in {} sequences: seed {}{}{}]",
                        seeds.len(),
                        seeds[0],
                        if more.is_empty() {
                            String::new()
                        } else {
                            format!(", {}", more.join(", "))
                        },
                        if seeds.len() > 6 { ", …" } else { "" }
                    )
                };
                format!("{}: {}{times}", class_of(d).word(), unmarked(d))
            })
            .collect();
        let failing: usize = self.groups.iter().map(|g| g.2.len()).sum();
        let worst = if self
            .groups
            .iter()
            .any(|g| class_of(&g.1) == Class::Deviation)
        {
            DEVIATION
        } else {
            ROBUSTNESS
        };
        Err(format!(
            "{worst}{failing} of {ran} sequences failed{}, {} kinds of failure: {}",
            if ran < asked {
                format!(" ({asked} asked)")
            } else {
                String::new()
            },
            self.groups.len(),
            items.join(" | ")
        ))
    }
}

/// The key that groups a failure: its message up to the FMU's quoted words, without the
/// call's arguments and with every number left out (they differ from sequence to sequence).
pub(crate) fn failure_key(message: &str) -> String {
    let m = unmarked(message);
    let m = m.split("; the FMU said").next().unwrap_or(m);
    let mut key = String::new();
    let mut in_number = false;
    let mut depth = 0usize;
    for ch in m.chars() {
        // the arguments (in parentheses) are left out: one kind of failure per function
        match ch {
            '(' => depth += 1,
            ')' => depth = depth.saturating_sub(1),
            _ if depth > 0 => {}
            _ => {}
        }
        if depth > 0 || ch == ')' {
            continue;
        }
        if ch.is_ascii_digit() {
            if !in_number {
                key.push('#');
            }
            in_number = true;
        } else {
            in_number = false;
            key.push(ch);
        }
    }
    format!(
        "{}{key}",
        if message.starts_with(ROBUSTNESS) {
            "r "
        } else {
            "d "
        }
    )
}

/// One failed sequence as a detail (with its shrunk calls), its mark (if any) kept in front.
pub(crate) fn at_seed(seed: u64, step: usize, msg: &str, trace: &[String]) -> String {
    let class = class_of(msg);
    let s = format!(
        "seed {seed}, call {step}: {} (minimal reproducer: {})",
        unmarked(msg),
        if trace.is_empty() {
            "instantiation alone".to_string()
        } else {
            trace.join(", ")
        }
    );
    match class {
        Class::Robustness => robustness(s),
        Class::NotChecked => format!("{NOT_CHECKED}{s}"),
        _ => s,
    }
}

/// How a status the reference life cycle did not predict is classed: taking a call that
/// is wrong in every state the instance may be in (`expected` holds only errors), or
/// refusing one after an earlier call of the sequence failed (`errored`, passed only under
/// this project's contract, where the reference does not model the error state the
/// standard allows), is the FMU's answer to wrong use; anything else is a deviation.
pub(crate) fn unexpected_is_robustness(status: Status, expected: &[Status], errored: bool) -> bool {
    let only_errors = !expected.is_empty() && expected.iter().all(|&s| s == ERROR || s == FATAL);
    (only_errors && status != ERROR && status != FATAL) || (status == ERROR && errored)
}

/// Which random sequences to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fuzzer {
    /// FMI 2.0 Co-Simulation ([`crate::fuzz`]).
    Cs,
    /// FMI 2.0 Model Exchange ([`crate::fuzz_me`]).
    Me,
    /// FMI 3.0, over the interfaces the FMU has ([`crate::fuzz3`]).
    Fmi3,
}

impl Fuzzer {
    pub fn arg(self) -> &'static str {
        match self {
            Fuzzer::Cs => "cs",
            Fuzzer::Me => "me",
            Fuzzer::Fmi3 => "fmi3",
        }
    }
    pub fn parse(s: &str) -> Option<Fuzzer> {
        [Fuzzer::Cs, Fuzzer::Me, Fuzzer::Fmi3]
            .into_iter()
            .find(|f| f.arg() == s)
    }
    pub(crate) fn pass(self, n: u64) -> String {
        match self {
            Fuzzer::Cs => format!(
                "{n} sequences of {} calls, every status as the FMI 2.0 Co-Simulation life cycle predicts",
                crate::report::CALLS
            ),
            Fuzzer::Me => format!(
                "{n} sequences of {} calls, every status as the FMI 2.0 Model Exchange life cycle predicts",
                crate::report::CALLS
            ),
            Fuzzer::Fmi3 => format!(
                "{n} sequences of {} calls over the FMU's interfaces, every status as FMI 3.0's life cycle predicts",
                crate::report::CALLS
            ),
        }
    }
}

/// Calls per random sequence.
pub const CALLS: usize = 40;

/// Names, each once in its first place, joined by "or" (the states a reference allows).
pub(crate) fn either<'a>(names: impl IntoIterator<Item = &'a str>) -> String {
    let mut seen: Vec<&str> = Vec::new();
    for n in names {
        if !seen.contains(&n) {
            seen.push(n);
        }
    }
    seen.join(" or ")
}

/// What an FMU logged, quoted, or "nothing".
pub(crate) fn said_text(said: &[String]) -> String {
    if said.is_empty() {
        "nothing".into()
    } else {
        format!("'{}'", said.join("' / '"))
    }
}

/// What to run.
#[derive(Debug, Clone)]
pub struct Options {
    /// Random call sequences (40 calls each).
    pub sequences: u64,
    pub seed: u64,
    /// Steps of the life-cycle and round-trip runs.
    pub steps: usize,
    /// Run the random sequences in a child process of this executable (`fmu-check
    /// --fuzz-child`), so an FMU that crashes the process is reported, with the call
    /// that crashed it, instead of ending the check.
    pub isolate: Option<std::path::PathBuf>,
    /// Libraries the child must preload (see [`crate::host::preload`]).
    pub preload: Vec<std::path::PathBuf>,
    /// Hold the FMU to this project's contract: a refused call leaves the instance as it
    /// was (without: it may also enter its error state, as the standard allows).
    pub strict: bool,
    /// In a child process: which sequences it runs, and where its parent unpacked the FMU.
    pub fuzzer: Option<Fuzzer>,
    pub unpacked: Option<std::path::PathBuf>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            sequences: 1000,
            seed: 0,
            steps: 50,
            isolate: None,
            preload: Vec::new(),
            strict: false,
            fuzzer: None,
            unpacked: None,
        }
    }
}

/// The whole report.
#[derive(Debug, Clone)]
pub struct Report {
    pub fmu: String,
    pub model_name: String,
    pub guid: String,
    pub findings: Vec<Finding>,
}

impl Report {
    fn count(&self, class: Class) -> usize {
        self.findings.iter().filter(|f| f.class == class).count()
    }
    /// Findings of class [`Class::Deviation`].
    pub fn deviations(&self) -> usize {
        self.count(Class::Deviation)
    }
    /// Findings of class [`Class::Robustness`].
    pub fn robustness_findings(&self) -> usize {
        self.count(Class::Robustness)
    }
    /// Checks that did not pass, whatever their class (the bar for this project's FMUs).
    pub fn problems(&self) -> usize {
        self.findings.iter().filter(|f| !f.passed).count()
    }

    pub fn text(&self) -> String {
        let mut s = format!(
            "fmu-check {}: {} ({})\n",
            self.fmu, self.model_name, self.guid
        );
        for f in &self.findings {
            let clause = if f.passed || f.clause.is_empty() {
                String::new()
            } else {
                format!(" [{}]", f.clause)
            };
            s.push_str(&format!(
                "{} {:<28} {}{clause}\n",
                f.class.label(),
                f.check,
                short(&f.detail)
            ));
        }
        s.push_str(&format!(
            "{} checks, {} deviations from the standard, {} robustness findings (wrong use the standard leaves open), {} not checked\n",
            self.findings.len(),
            self.deviations(),
            self.robustness_findings(),
            self.count(Class::NotChecked)
        ));
        s
    }

    pub fn json(&self) -> String {
        let findings: Vec<serde_json::Value> = self
            .findings
            .iter()
            .map(|f| {
                let class = match f.class {
                    Class::Pass => "pass",
                    Class::Deviation => "deviation",
                    Class::Robustness => "robustness",
                    Class::NotChecked => "not checked",
                };
                serde_json::json!({"check": f.check, "passed": f.passed, "class": class, "detail": f.detail, "clause": f.clause})
            })
            .collect();
        serde_json::to_string_pretty(&serde_json::json!({
            "fmu": self.fmu,
            "modelName": self.model_name,
            "guid": self.guid,
            "deviations": self.deviations(),
            "robustness": self.robustness_findings(),
            "findings": findings,
        }))
        .unwrap_or_default()
    }
}

/// The text report's longest detail (a model's panic can carry kilobytes): the rest is in
/// `--json`.
const SHORT: usize = 400;

fn short(detail: &str) -> String {
    if detail.chars().count() <= SHORT {
        return detail.to_string();
    }
    let head: String = detail.chars().take(SHORT).collect();
    format!(
        "{head}… ({} more characters: --json FILE has the whole finding)",
        detail.chars().count() - SHORT
    )
}

impl Class {
    /// The class in a word, for the items of a list of failures.
    pub fn word(self) -> &'static str {
        match self {
            Class::Pass => "pass",
            Class::Deviation => "deviation",
            Class::Robustness => "robustness",
            Class::NotChecked => "not checked",
        }
    }
    /// The mark of the text report, the same in the progress lines and the summary.
    pub fn label(self) -> &'static str {
        match self {
            Class::Pass => "PASS",
            Class::Deviation => "FAIL",
            Class::Robustness => "WARN",
            Class::NotChecked => "SKIP",
        }
    }
}

/// A check's outcome: `Ok(detail)` passed, `Err(detail)` a deviation.
pub(crate) type Outcome = Result<String, String>;

pub(crate) fn run(findings: &mut Vec<Finding>, name: &str, f: impl FnOnce() -> Outcome) {
    eprintln!("fmu-check: running {name}");
    let r = catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|p| {
        let what = p
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_else(|| "panic".into());
        Err(what)
    });
    let finding = finding(name, r);
    // as it happens, so a crash of the FMU later still leaves these on record
    eprintln!(
        "fmu-check: {} {name}: {}",
        finding.class.label(),
        short(&finding.detail)
    );
    debug_assert!(
        !finding.clause.is_empty(),
        "the check '{name}' has no clause"
    );
    findings.push(finding);
}

/// [`run`] for a check of wrong use (the standard leaves the FMU's answer open): its
/// failures are robustness findings.
pub(crate) fn run_robustness(findings: &mut Vec<Finding>, name: &str, f: impl FnOnce() -> Outcome) {
    run(findings, name, || f().map_err(robustness))
}

/// A check's outcome as a finding, its class read from the detail's mark.
pub(crate) fn finding(name: &str, r: Outcome) -> Finding {
    let (class, detail) = match r {
        Ok(d) => (Class::Pass, d),
        Err(d) => (class_of(&d), unmarked(&d).to_string()),
    };
    Finding {
        check: name.to_string(),
        passed: class == Class::Pass,
        class,
        detail,
        clause: clause_of(name),
    }
}
