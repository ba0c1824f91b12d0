//! The paper's static Table 6, Fig 11 torque maps and Fig 13 error curves, from the
//! compliant statics of the reference robot.
//!
//! `cargo run --release -p manipulator --example paper_statics [out-dir]`
//! prints the table and writes `fig11_torque_map.csv/.png`, `fig13_static_errors.csv/.png`
//! into `out-dir` (default `target/paper`).
use manipulator::paper::{reduction, table6, torque_map};
use manipulator::Model;
use plotters::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};

fn register_font() -> bool {
    let candidates = [
        "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
        ".venv/lib/python3.11/site-packages/matplotlib/mpl-data/fonts/ttf/DejaVuSans.ttf",
    ];
    for c in candidates {
        if let Ok(bytes) = std::fs::read(c) {
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok() {
                return true;
            }
        }
    }
    false
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out: PathBuf = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("target/paper"));
    std::fs::create_dir_all(&out)?;
    let m = Model::reference();
    let rows = table6(&m, 200)?;
    let unc = rows[0].curve.max_abs();
    println!("Table 6 (static, reference robot, 201 samples along B→C)");
    println!("max |e| along B→C [mm]               X        Y        Z      η_X %   η_Y %   η_Z %");
    for r in &rows {
        let e = r.curve.max_abs();
        let eta = reduction(unc, e);
        println!(
            "{:<34} {:8.4} {:8.4} {:8.4}  {:7.2} {:7.2} {:7.2}",
            r.label,
            e[0] * 1e3,
            e[1] * 1e3,
            e[2] * 1e3,
            eta[0],
            eta[1],
            eta[2]
        );
    }
    println!("paper: uncompensated ≈0.598 / >0.5 / 1.557 mm; compensated max 0.0803 mm (Z); η 97.49 / 92.91 / 94.84 %");
    let z = &rows[0].curve;
    println!(
        "uncompensated Z at B {:.4} mm, at C {:.4} mm (paper −0.9599 → −1.5570 mm)",
        z.error[0].z * 1e3,
        z.error.last().unwrap().z * 1e3
    );

    // Fig 13 curves
    let mut f = std::fs::File::create(out.join("fig13_static_errors.csv"))?;
    write!(f, "distance_mm")?;
    for r in &rows {
        for ax in ["x", "y", "z"] {
            write!(f, ",\"{} e_{ax} [mm]\"", r.label)?;
        }
    }
    writeln!(f)?;
    for i in 0..rows[0].curve.distance.len() {
        write!(f, "{:.3}", rows[0].curve.distance[i] * 1e3)?;
        for r in &rows {
            let e = r.curve.error[i];
            write!(f, ",{:.9},{:.9},{:.9}", e.x * 1e3, e.y * 1e3, e.z * 1e3)?;
        }
        writeln!(f)?;
    }

    // Fig 11 torque map
    let (n2, n3) = (81, 121);
    let map = torque_map(&m, n2, n3);
    let mut f = std::fs::File::create(out.join("fig11_torque_map.csv"))?;
    writeln!(f, "theta2_deg,theta3_deg,tau2_Nm,tau3_Nm")?;
    for r in &map {
        writeln!(
            f,
            "{:.4},{:.4},{:.4},{:.4}",
            r[0].to_degrees(),
            r[1].to_degrees(),
            r[2],
            r[3]
        )?;
    }
    let (lo2, hi2) = map
        .iter()
        .fold((f64::MAX, f64::MIN), |a, r| (a.0.min(r[2]), a.1.max(r[2])));
    let (lo3, hi3) = map
        .iter()
        .fold((f64::MAX, f64::MIN), |a, r| (a.0.min(r[3]), a.1.max(r[3])));
    println!("Fig 11: τ2 over the J2×J3 ranges (drill level) {lo2:.0} … {hi2:.0} N·m (paper 1000 … 4000); τ3 {lo3:.0} … {hi3:.0} N·m");

    let fonts = register_font();
    plot_curves(&out.join("fig13_static_errors.png"), &rows, fonts)?;
    plot_map(&out.join("fig11_torque_map.png"), &map, n2, n3, fonts)?;
    println!(
        "wrote {}/fig11_torque_map.{{csv,png}} and fig13_static_errors.{{csv,png}}",
        out.display()
    );
    Ok(())
}

fn plot_curves(
    path: &Path,
    rows: &[manipulator::paper::Row],
    fonts: bool,
) -> Result<(), Box<dyn std::error::Error>> {
    let root = BitMapBackend::new(path, (1200, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((3, 1));
    let colors = [RED, BLUE, GREEN, BLACK];
    for (ax, area) in panels.iter().enumerate() {
        let vals: Vec<f64> = rows
            .iter()
            .flat_map(|r| r.curve.error.iter().map(move |e| e[ax] * 1e3))
            .collect();
        let (lo, hi) = vals
            .iter()
            .fold((f64::MAX, f64::MIN), |a, v| (a.0.min(*v), a.1.max(*v)));
        let pad = ((hi - lo) * 0.1).max(1e-3);
        let mut b = ChartBuilder::on(area);
        b.margin(10)
            .x_label_area_size(if fonts { 30 } else { 0 })
            .y_label_area_size(if fonts { 60 } else { 0 });
        if fonts {
            b.caption(
                format!("e_{} [mm] along B→C", ["x", "y", "z"][ax]),
                ("sans-serif", 18),
            );
        }
        let mut chart = b.build_cartesian_2d(0.0..200.0, (lo - pad)..(hi + pad))?;
        if fonts {
            chart
                .configure_mesh()
                .x_desc("distance from B [mm]")
                .draw()?;
        }
        for (r, c) in rows.iter().zip(colors) {
            let s = chart.draw_series(LineSeries::new(
                r.curve
                    .distance
                    .iter()
                    .zip(&r.curve.error)
                    .map(|(d, e)| (d * 1e3, e[ax] * 1e3)),
                c.stroke_width(2),
            ))?;
            if fonts && ax == 0 {
                s.label(r.label)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c));
            }
        }
        if fonts && ax == 0 {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()?;
        }
    }
    root.present()?;
    Ok(())
}

fn plot_map(
    path: &Path,
    map: &[[f64; 4]],
    n2: usize,
    n3: usize,
    fonts: bool,
) -> Result<(), Box<dyn std::error::Error>> {
    let root = BitMapBackend::new(path, (1200, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((1, 2));
    for (p, area) in panels.iter().enumerate() {
        let col = 2 + p;
        let (lo, hi) = map.iter().fold((f64::MAX, f64::MIN), |a, r| {
            (a.0.min(r[col]), a.1.max(r[col]))
        });
        let (x0, x1) = (map[0][0].to_degrees(), map[map.len() - 1][0].to_degrees());
        let (y0, y1) = (map[0][1].to_degrees(), map[map.len() - 1][1].to_degrees());
        let mut b = ChartBuilder::on(area);
        b.margin(10)
            .x_label_area_size(if fonts { 30 } else { 0 })
            .y_label_area_size(if fonts { 40 } else { 0 });
        if fonts {
            b.caption(
                format!("τ{} [N·m]: {lo:.0} … {hi:.0}", p + 2),
                ("sans-serif", 18),
            );
        }
        let mut chart = b.build_cartesian_2d(x0..x1, y0..y1)?;
        if fonts {
            chart
                .configure_mesh()
                .x_desc("θ2 [deg]")
                .y_desc("θ3 [deg]")
                .draw()?;
        }
        let (dx, dy) = ((x1 - x0) / (n2 - 1) as f64, (y1 - y0) / (n3 - 1) as f64);
        chart.draw_series(map.iter().map(|r| {
            let v = (r[col] - lo) / (hi - lo).max(1e-12);
            let c = HSLColor(0.66 * (1.0 - v), 0.9, 0.5);
            let (x, y) = (r[0].to_degrees(), r[1].to_degrees());
            Rectangle::new(
                [(x - dx / 2.0, y - dy / 2.0), (x + dx / 2.0, y + dy / 2.0)],
                c.filled(),
            )
        }))?;
    }
    root.present()?;
    Ok(())
}
