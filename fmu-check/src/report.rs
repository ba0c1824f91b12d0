//! The report's vocabulary: a finding and its class, the options of a run, the report as
//! text and JSON, and how a check's outcome becomes a finding (each check inside
//! `catch_unwind`). A leaf but for the host's status type.
use crate::host::{Status, ERROR, FATAL, OK, WARNING};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// One result: which check, whether the FMU behaved as the standard asks, and what it did.
#[derive(Debug, Clone)]
pub struct Finding {
    pub check: String,
    /// The check passed (`class == Class::Pass`).
    pub passed: bool,
    pub class: Class,
    pub detail: String,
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

/// `detail` marked as a robustness finding (once).
pub(crate) fn robustness(detail: impl Into<String>) -> String {
    let d = detail.into();
    if d.starts_with(ROBUSTNESS) {
        d
    } else {
        format!("{ROBUSTNESS}{d}")
    }
}

/// The failures of several sequences as one detail: a robustness finding when every one
/// of them is, else a deviation (each entry keeps its own mark).
pub(crate) fn joined(failures: &[String]) -> String {
    let all_robust = failures.iter().all(|f| f.starts_with(ROBUSTNESS));
    let text = failures.join(" | ");
    if all_robust {
        robustness(text)
    } else {
        text
    }
}

/// One failed sequence as a detail (with its shrunk calls), its mark (if any) kept in front.
pub(crate) fn at_seed(seed: u64, step: usize, msg: &str, trace: &[String]) -> String {
    let (robust, rest) = match msg.strip_prefix(ROBUSTNESS) {
        Some(r) => (true, r),
        None => (false, msg),
    };
    let s = format!(
        "seed {seed}, call {step}: {rest} (minimal reproducer: {})",
        trace.join(", ")
    );
    if robust {
        robustness(s)
    } else {
        s
    }
}

/// How a status the reference life cycle did not predict is classed: taking a call that
/// is wrong in every state the instance may be in (`expected` holds only errors), or
/// refusing one after an earlier call of the sequence failed (`errored`, passed only under
/// this project's contract, where the reference does not model the error state the
/// standard allows), is the FMU's answer to wrong use; anything else is a deviation.
pub(crate) fn unexpected_is_robustness(status: Status, expected: &[Status], errored: bool) -> bool {
    let only_errors = !expected.is_empty() && expected.iter().all(|&s| s == ERROR || s == FATAL);
    (only_errors && (status == OK || status == WARNING)) || (status == ERROR && errored)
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
            s.push_str(&format!(
                "{} {:<28} {}\n",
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
                serde_json::json!({"check": f.check, "passed": f.passed, "class": class, "detail": f.detail})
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
        Err(d) => match (d.strip_prefix(ROBUSTNESS), d.strip_prefix(NOT_CHECKED)) {
            (Some(rest), _) => (Class::Robustness, rest.to_string()),
            (_, Some(rest)) => (Class::NotChecked, rest.to_string()),
            _ => (Class::Deviation, d),
        },
    };
    Finding {
        check: name.to_string(),
        passed: class == Class::Pass,
        class,
        detail,
    }
}
