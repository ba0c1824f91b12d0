//! `documentation/index.html`: what the model is (interfaces, identifier, version, author,
//! licence, default experiment), a plot of its reference experiment, its variables grouped by
//! what they are to a host (inputs, outputs, continuous states with their derivatives,
//! parameters by block, the rest), each group collapsible, and the model's own pages.
//!
//! The page is made from the variable table, like the description; the packager fills in the
//! standard (`<!--fmi-standard-->`), the reference plot (`<!--reference-plot-->`) and the
//! platforms of each FMU it writes.
use fmu_src::model_description::kinds::{initial_rules, needs_start};
use fmu_src::model_description::{Causality, Variability};
use fmu_src::{FmuModel, Variable};

/// Where the packager puts the standard of the FMU ("FMI 2.0" or "FMI 3.0").
pub const STANDARD_MARK: &str = "<!--fmi-standard-->";
/// Where the packager puts the reference experiment's plot.
pub const PLOT_MARK: &str = "<!--reference-plot-->";

use fmu_src::markdown::escape_html as esc;

const STYLE: &str =
    "body{font-family:sans-serif;max-width:72em;margin:auto;padding:0 1em;line-height:1.4}\
td,th{border:1px solid #ccc;padding:2px 6px;font-size:90%;vertical-align:top;text-align:left}\
table{border-collapse:collapse;margin:.3em 0}th{background:#f3f3f3}\
table.facts th{width:12em}summary{cursor:pointer;font-weight:bold;margin:.4em 0}\
details details{margin-left:1.5em}details details summary{font-weight:normal}\
td.num{text-align:right;font-variant-numeric:tabular-nums}code{font-size:95%}\
svg{max-width:100%;height:auto}";

/// The group of a variable on the page.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Group {
    Input,
    Output,
    State,
    Parameter,
    Other,
}

/// The block of a parameter: its name up to the first `.` (`actuator[2].beta` → `actuator`,
/// `valve.tau` → `valve`); a name without one is in the model's own block.
fn block_of(name: &str) -> &str {
    match name.find('.') {
        Some(i) => {
            let head = &name[..i];
            head.split('[').next().unwrap_or(head)
        }
        None => "",
    }
}

fn range_text<M>(v: &Variable<M>) -> String {
    match (v.min, v.max) {
        (None, None) => String::new(),
        (a, b) => format!(
            "[{}, {}]",
            a.map_or("−∞".into(), |x| x.to_string()),
            b.map_or("∞".into(), |x| x.to_string())
        ),
    }
}

fn unit_text<M>(v: &Variable<M>) -> String {
    match (v.unit, v.display_unit) {
        (Some(u), Some(d)) => format!("{} [{}]", esc(u), esc(d)),
        (Some(u), None) => esc(u),
        _ => String::new(),
    }
}

/// The start a description states for `v`, or nothing where it states none (a calculated
/// output has no start).
fn start_text<M>(v: &Variable<M>, fresh: &M) -> String {
    let initial = v
        .initial
        .or_else(|| initial_rules(v.causality, v.variability).and_then(|r| r.0));
    if needs_start(v.causality, initial) {
        esc(&v.access.text(fresh))
    } else {
        String::new()
    }
}

fn row<M>(v: &Variable<M>, fresh: &M, with_variability: bool) -> String {
    let var = if with_variability {
        format!("<td>{}</td>", v.variability.as_str())
    } else {
        String::new()
    };
    format!(
        "<tr><td><code>{}</code></td><td>{}</td>{var}<td>{}</td><td class=\"num\">{}</td><td>{}</td><td>{}</td><td class=\"num\">{}</td></tr>\n",
        esc(&v.name),
        v.base_type().name(),
        unit_text(v),
        start_text(v, fresh),
        esc(&range_text(v)),
        esc(&v.description),
        v.vr,
    )
}

fn table_head(with_variability: bool) -> String {
    format!(
        "<table><tr><th>name</th><th>type</th>{}<th>unit [display]</th><th>start</th><th>range</th><th>description</th><th>vr</th></tr>\n",
        if with_variability { "<th>variability</th>" } else { "" }
    )
}

fn details(summary: &str, open: bool, body: &str) -> String {
    format!(
        "<details{}><summary>{summary}</summary>\n{body}</details>\n",
        if open { " open" } else { "" }
    )
}

/// The page of model `M` (with the marks the packager fills).
pub fn documentation_html<M: FmuModel>() -> String {
    let info = M::info();
    let fresh = M::new();
    let table = M::build_table();
    let state_vrs: Vec<u32> = table.states().map(|(s, _)| s.vr).collect();
    let derivative_vrs: Vec<u32> = table.states().map(|(_, d)| d.vr).collect();
    let group = |v: &Variable<M>| {
        if state_vrs.contains(&v.vr) || derivative_vrs.contains(&v.vr) {
            // a state that is also an output is listed with the outputs and the states
            if v.causality == Causality::Output {
                return Group::Output;
            }
            return Group::State;
        }
        match v.causality {
            Causality::Input => Group::Input,
            Causality::Output => Group::Output,
            Causality::Parameter | Causality::CalculatedParameter => Group::Parameter,
            _ => Group::Other,
        }
    };
    let of = |g: Group| table.iter().filter(move |v| group(v) == g);
    let count = |g: Group| of(g).count();
    let plain = |g: Group, with_variability: bool| {
        let mut t = table_head(with_variability);
        for v in of(g) {
            t.push_str(&row(v, &fresh, with_variability));
        }
        t.push_str("</table>\n");
        t
    };
    let mut vars = String::new();
    let (n_in, n_out) = (count(Group::Input), count(Group::Output));
    for (g, n, label) in [
        (Group::Input, n_in, "Inputs"),
        (Group::Output, n_out, "Outputs"),
    ] {
        if n > 0 {
            vars.push_str(&details(&format!("{label} ({n})"), true, &plain(g, false)));
        }
    }
    let n_states = table.state_count();
    if n_states > 0 {
        let mut t = String::from(
            "<table><tr><th>state</th><th>derivative</th><th>unit [display]</th><th>start</th><th>description</th></tr>\n",
        );
        for (s, d) in table.states() {
            t.push_str(&format!(
                "<tr><td><code>{}</code></td><td><code>{}</code></td><td>{}</td><td class=\"num\">{}</td><td>{}</td></tr>\n",
                esc(&s.name),
                esc(&d.name),
                unit_text(s),
                start_text(s, &fresh),
                esc(&s.description),
            ));
        }
        t.push_str("</table>\n");
        vars.push_str(&details(
            &format!("Continuous states ({n_states}) and their derivatives (Model Exchange)"),
            n_states <= 20,
            &t,
        ));
    }
    let n_par = count(Group::Parameter);
    if n_par > 0 {
        // parameters by block, in the order their blocks first appear
        let mut blocks: Vec<&str> = Vec::new();
        for v in of(Group::Parameter) {
            let b = block_of(&v.name);
            if !blocks.contains(&b) {
                blocks.push(b);
            }
        }
        let mut body = String::new();
        for b in &blocks {
            let mut t = table_head(true);
            let mut n = 0;
            for v in of(Group::Parameter).filter(|v| block_of(&v.name) == *b) {
                t.push_str(&row(v, &fresh, true));
                n += 1;
            }
            t.push_str("</table>\n");
            let label = if b.is_empty() {
                "the model's own".to_string()
            } else {
                format!("<code>{}</code>", esc(b))
            };
            body.push_str(&details(&format!("{label} ({n})"), blocks.len() == 1, &t));
        }
        let tunable = of(Group::Parameter)
            .filter(|v| v.variability == Variability::Tunable)
            .count();
        vars.push_str(&details(
            &format!("Parameters ({n_par}, {tunable} tunable between steps)"),
            n_par <= 30,
            &body,
        ));
    }
    let n_other = count(Group::Other);
    if n_other > 0 {
        vars.push_str(&details(
            &format!("Other variables ({n_other}: locals and calculated values)"),
            false,
            &plain(Group::Other, true),
        ));
    }
    let de = info
        .default_experiment
        .map(|d| {
            format!(
                "<tr><th>Default experiment</th><td>{} s to {} s, communication step {} s</td></tr>\n",
                d.start_time, d.stop_time, d.step_size
            )
        })
        .unwrap_or_default();
    let fact = |k: &str, v: &str| {
        if v.is_empty() {
            String::new()
        } else {
            format!("<tr><th>{k}</th><td>{}</td></tr>\n", esc(v))
        }
    };
    let interfaces = if M::MODEL_EXCHANGE {
        "Co-Simulation and Model Exchange"
    } else {
        "Co-Simulation"
    };
    let summary = format!(
        "{} variables: {n_in} inputs, {n_out} outputs, {n_par} parameters, {n_states} continuous states",
        table.len()
    );
    let extra = M::documentation();
    let extra = if extra.is_empty() {
        String::new()
    } else {
        format!("<h2>About the model</h2>\n{extra}\n")
    };
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{name}</title>\n<style>{STYLE}</style></head><body>\n\
<h1>{name}</h1>\n<p>{desc}</p>\n\
<table class=\"facts\">\n<tr><th>Interfaces</th><td>{STANDARD_MARK} {interfaces}</td></tr>\n\
<tr><th>Model identifier</th><td><code>{id}</code></td></tr>\n{ver}{author}{licence}{de}\
<tr><th>Variables</th><td>{summary}</td></tr>\n\
<tr><th>Generated by</th><td>fmu-src {tool} from the model's variable table: this page, modelDescription.xml and the binary's get/set dispatch share one declaration. Values are SI; a display unit is what a tool shows.</td></tr>\n</table>\n\
{PLOT_MARK}\n<h2>Variables</h2>\n{vars}\
<h2>Use from fmpy</h2>\n<pre>from fmpy import simulate_fmu\nresult = simulate_fmu('{id}.fmu')\nprint(result.dtype.names)</pre>\n{extra}</body></html>\n",
        name = esc(info.model_name),
        desc = esc(info.description),
        id = esc(info.model_identifier),
        ver = fact("Version", info.version),
        author = fact("Author", info.author),
        licence = fact("Licence", info.license),
        tool = env!("CARGO_PKG_VERSION"),
    )
}

/// The reference experiment's outputs as an SVG, one panel per output against time, made
/// from `<id>_ref.csv` (`"time","a","b"`, one row per communication point). Each series is
/// thinned to at most 600 points, keeping every bucket's extremes so no peak is lost.
pub fn reference_plot(ref_csv: &str, units: &dyn Fn(&str) -> Option<String>) -> String {
    let mut lines = ref_csv.lines();
    let Some(head) = lines.next() else {
        return String::new();
    };
    let names: Vec<String> = head
        .split(',')
        .map(|h| h.trim_matches('"').to_string())
        .collect();
    let rows: Vec<Vec<f64>> = lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(',')
                .map(|x| x.trim().parse().unwrap_or(f64::NAN))
                .collect()
        })
        .filter(|r: &Vec<f64>| r.len() == names.len())
        .collect();
    if names.len() < 2 || rows.len() < 2 {
        return String::new();
    }
    let n_out = names.len() - 1;
    // two columns of panels beyond three outputs
    let cols = if n_out > 3 { 2 } else { 1 };
    let (cell, ph, margin, right, top, gap) = (500.0, 120.0, 80.0, 15.0, 18.0, 40.0);
    let w = cell * cols as f64;
    let t0 = rows[0][0];
    let t1 = rows[rows.len() - 1][0];
    let span_t = if t1 > t0 { t1 - t0 } else { 1.0 };
    let height = top + n_out.div_ceil(cols) as f64 * (ph + gap);
    let colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"];
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {w} {height}\" width=\"{w}\" height=\"{height}\" font-family=\"sans-serif\" font-size=\"11\">\n"
    );
    for k in 1..names.len() {
        let y0 = top + ((k - 1) / cols) as f64 * (ph + gap);
        let left = margin + ((k - 1) % cols) as f64 * cell;
        let w = left - margin + cell;
        let series: Vec<(f64, f64)> = rows
            .iter()
            .map(|r| (r[0], r[k]))
            .filter(|p| p.1.is_finite())
            .collect();
        let (lo, hi) = series
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.1), b.max(p.1))
            });
        let (lo, hi) = if !lo.is_finite() {
            (0.0, 1.0)
        } else if hi - lo <= 1e-300_f64.max(1e-12 * hi.abs()) {
            (lo - 0.5 * lo.abs().max(1.0), hi + 0.5 * hi.abs().max(1.0))
        } else {
            (lo, hi)
        };
        let x = |t: f64| left + (t - t0) / span_t * (w - left - right);
        // 6 % of the panel free above and below, so no curve runs along its frame
        let y = |v: f64| y0 + ph * (0.94 - 0.88 * (v - lo) / (hi - lo));
        let unit = units(&names[k])
            .map(|u| format!(" [{u}]"))
            .unwrap_or_default();
        let (lo_text, hi_text) = fmt_bounds(lo, hi);
        svg.push_str(&format!(
            "<rect x=\"{left}\" y=\"{y0}\" width=\"{}\" height=\"{ph}\" fill=\"none\" stroke=\"#999\"/>\n\
<text x=\"{}\" y=\"{}\" font-weight=\"bold\">{}{}</text>\n\
<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n",
            w - left - right,
            left,
            y0 - 4.0,
            esc(&names[k]),
            esc(&unit),
            left - 4.0,
            y0 + 0.06 * ph + 4.0,
            hi_text,
            left - 4.0,
            y0 + 0.94 * ph + 4.0,
            lo_text,
        ));
        // at most 300 buckets, each drawn by its first, lowest, highest and last point
        let buckets = 300usize;
        let mut pts: Vec<(f64, f64)> = Vec::new();
        if series.len() <= 2 * buckets {
            pts = series.clone();
        } else {
            let per = series.len().div_ceil(buckets);
            for chunk in series.chunks(per) {
                let lo_p = chunk.iter().min_by(|a, b| a.1.total_cmp(&b.1)).copied();
                let hi_p = chunk.iter().max_by(|a, b| a.1.total_cmp(&b.1)).copied();
                let mut c = vec![chunk[0]];
                c.extend(lo_p);
                c.extend(hi_p);
                c.push(chunk[chunk.len() - 1]);
                c.sort_by(|a, b| a.0.total_cmp(&b.0));
                c.dedup();
                pts.extend(c);
            }
        }
        let path: Vec<String> = pts
            .iter()
            .map(|&(t, v)| format!("{:.1},{:.1}", x(t), y(v)))
            .collect();
        svg.push_str(&format!(
            "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.3\" points=\"{}\"/>\n",
            colours[(k - 1) % colours.len()],
            path.join(" ")
        ));
        svg.push_str(&format!(
            "<text x=\"{left}\" y=\"{}\">{} s</text>\n<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{} s</text>\n",
            y0 + ph + 13.0,
            fmt_num(t0),
            w - right,
            y0 + ph + 13.0,
            fmt_num(t1),
        ));
    }
    svg.push_str("</svg>\n");
    svg
}

fn fmt_num(x: f64) -> String {
    fmt_sig(x, 4)
}

/// `x` with `sig` significant digits, fixed or (outside [1e-3, 1e4)) scientific.
fn fmt_sig(x: f64, sig: usize) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if x.abs() >= 1e4 || x.abs() < 1e-3 {
        return format!("{:.*e}", sig.saturating_sub(1), x);
    }
    let mag = x.abs().log10().floor() as i64;
    let decimals = (sig as i64 - 1 - mag).max(0) as usize;
    let s = format!("{x:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The bounds of an axis, with as many digits as it takes to tell them apart.
fn fmt_bounds(lo: f64, hi: f64) -> (String, String) {
    (4..=15)
        .map(|d| (fmt_sig(lo, d), fmt_sig(hi, d)))
        .find(|(a, b)| a != b)
        .unwrap_or_else(|| (fmt_sig(lo, 15), fmt_sig(hi, 15)))
}
