use super::*;
use nalgebra::{SMatrix, SVector};

type V1 = SVector<f64, 1>;
type M1 = SMatrix<f64, 1, 1>;

/// Prothero–Robinson: y' = λ(y − g(t)) + g'(t), exact y = g(t) = cos t.
fn pr(lambda: f64) -> impl FnMut(f64, &V1) -> V1 {
    move |t, y| V1::new(lambda * (y[0] - t.cos()) - t.sin())
}

fn fixed_steps(method: Method, lambda: f64, a: f64, n: usize) -> f64 {
    let mut p = DenseProblem::new(pr(lambda), move |_, _| M1::new(a));
    let mut s = Settings::new(0.5, V1::new(1e9));
    s.method = method;
    s.max_step = 1.0 / n as f64;
    let mut it = Integrator::new();
    it.h_next = Some(s.max_step);
    let mut y = V1::new(1.0);
    let st = it.advance(&mut p, &s, 0.0, 1.0, &mut y).unwrap();
    assert_eq!(st.accepted as usize, n, "fixed steps");
    assert_eq!(st.rejected, 0);
    (y[0] - 1f64.cos()).abs()
}

fn observed_order(method: Method, lambda: f64, a: f64) -> f64 {
    let (e1, e2) = (
        fixed_steps(method, lambda, a, 80),
        fixed_steps(method, lambda, a, 160),
    );
    (e1 / e2).log2()
}

#[test]
fn ros34pw2_has_order_three_with_exact_and_wrong_jacobians() {
    // a W-method keeps its order whatever matrix stands in for ∂f/∂y (and with the
    // time column left at zero, as DenseProblem does)
    for a in [-5.0, -3.5, -8.0, 0.0] {
        let o = observed_order(Method::Ros34pw2, -5.0, a);
        assert!(o > 2.8 && o < 3.6, "A = {a}: observed order {o}");
    }
}

#[test]
fn ros2_has_order_two_with_exact_and_wrong_jacobians() {
    for a in [-5.0, -3.5, -8.0, 0.0] {
        let o = observed_order(Method::Ros2, -5.0, a);
        assert!(o > 1.8 && o < 2.4, "A = {a}: observed order {o}");
    }
}

#[test]
fn error_estimate_has_the_embedded_order() {
    // one step from the exact solution: ‖y₁ − ŷ₁‖ ∝ h^(p̂+1) = h³ (ROS34PW2), h² (ROS2)
    let tab = ROS34PW2.transformed();
    let tab2 = ROS2.transformed();
    let est = |h: f64, which: u32| {
        let mut p = DenseProblem::new(pr(-2.0), |_, _| M1::new(-2.0));
        let s = Settings::new(1e-12, V1::new(1.0));
        let y = V1::new(0.3f64.cos());
        let mut st = Stats::default();
        if which == 3 {
            p.prepare(0.3, &y, h * tab.gamma, true).unwrap();
            attempt(&tab, &mut p, &s, 0.3, h, &y, &mut st).unwrap().1
        } else {
            p.prepare(0.3, &y, h * tab2.gamma, true).unwrap();
            attempt(&tab2, &mut p, &s, 0.3, h, &y, &mut st).unwrap().1
        }
    };
    let o3 = (est(0.02, 3) / est(0.01, 3)).log2();
    let o2 = (est(0.02, 2) / est(0.01, 2)).log2();
    assert!((o3 - 3.0).abs() < 0.3, "ROS34PW2 estimate order {o3}");
    assert!((o2 - 2.0).abs() < 0.3, "ROS2 estimate order {o2}");
}

#[test]
fn global_error_follows_the_tolerance_on_a_stiff_problem() {
    // λ = −1e4: explicit methods would need h < 3e-4; the error must still be
    // controlled through transients and the step must grow far past 1/|λ|.
    let mut prev = f64::INFINITY;
    for rtol in [1e-4, 1e-6, 1e-8] {
        let mut p = DenseProblem::new(pr(-1e4), |_, _| M1::new(-1e4));
        let s = Settings::new(rtol, V1::new(rtol));
        let mut it = Integrator::new();
        let mut y = V1::new(1.5); // off the smooth solution: a fast transient first
        let mut worst: f64 = 0.0;
        let mut steps = 0;
        let mut biggest: f64 = 0.0;
        for k in 0..100 {
            let (t0, t1) = (k as f64 * 0.1, (k + 1) as f64 * 0.1);
            let st = it.advance(&mut p, &s, t0, t1, &mut y).unwrap();
            steps += st.accepted;
            biggest = biggest.max(st.h_max);
            if k > 0 {
                worst = worst.max((y[0] - t1.cos()).abs());
            }
        }
        assert!(worst < 20.0 * rtol, "rtol {rtol}: global error {worst}");
        assert!(worst < prev, "error must fall with the tolerance");
        assert!(
            biggest > 100.0 / 1e4,
            "rtol {rtol}: steps stayed tiny ({biggest})"
        );
        assert!(steps < 20_000, "rtol {rtol}: {steps} steps");
        prev = worst;
    }
}

#[test]
fn the_step_carries_over_and_a_restart_forgets_it() {
    let mut p = DenseProblem::new(pr(-50.0), |_, _| M1::new(-50.0));
    let s = Settings::new(1e-6, V1::new(1e-6));
    let mut it = Integrator::new();
    let mut y = V1::new(1.0);
    let a = it.advance(&mut p, &s, 0.0, 0.5, &mut y).unwrap();
    assert!(a.restarted);
    let h = it.h_next.unwrap();
    let b = it.advance(&mut p, &s, 0.5, 1.0, &mut y).unwrap();
    assert!(!b.restarted);
    assert!(b.accepted <= a.accepted, "{b:?} vs {a:?}");
    assert!(b.h_max >= 0.5 * h);
    it.restart();
    assert_eq!(it.h_next, None);
    let c = it.advance(&mut p, &s, 1.0, 1.5, &mut y).unwrap();
    assert!(c.restarted && c.jacobians >= 1);
    assert!((y[0] - 1.5f64.cos()).abs() < 1e-5);
}

#[test]
fn short_intervals_do_not_reset_the_carried_step() {
    let mut p = DenseProblem::new(pr(-50.0), |_, _| M1::new(-50.0));
    let s = Settings::new(1e-6, V1::new(1e-6));
    let mut it = Integrator::new();
    let mut y = V1::new(1.0);
    it.advance(&mut p, &s, 0.0, 1.0, &mut y).unwrap();
    let h = it.h_next.unwrap();
    // a 4e-11 s sliver, as some hosts send before an event
    it.advance(&mut p, &s, 1.0, 1.0 + 4e-11, &mut y).unwrap();
    assert!(it.h_next.unwrap() >= h, "{} < {h}", it.h_next.unwrap());
}

#[test]
fn a_finite_time_blow_up_fails_cleanly() {
    // y' = y², y(0) = 1 blows up at t = 1
    let mut p = DenseProblem::new(
        |_, y: &V1| V1::new(y[0] * y[0]),
        |_, y: &V1| M1::new(2.0 * y[0]),
    );
    let mut s = Settings::new(1e-6, V1::new(1e-6));
    s.max_steps = 20_000;
    let mut it = Integrator::new();
    let mut y = V1::new(1.0);
    let r = it.advance(&mut p, &s, 0.0, 2.0, &mut y);
    match r {
        Err((Failure::StepCollapse { t, .. }, _)) | Err((Failure::TooManySteps { t, .. }, _)) => {
            assert!(t > 0.9 && t < 1.01, "stopped at {t}")
        }
        other => panic!("expected a failure, got {other:?}"),
    }
}

#[test]
fn problem_errors_are_reported_with_the_time() {
    struct Bad;
    impl Problem<1> for Bad {
        fn rhs(&mut self, t: f64, _: &V1) -> Result<V1, String> {
            if t > 0.25 {
                Err("the target left the workspace".into())
            } else {
                Ok(V1::new(0.0))
            }
        }
        fn prepare(&mut self, _: f64, _: &V1, _: f64, _: bool) -> Result<bool, String> {
            Ok(false)
        }
        fn solve(&self, b: &V1) -> V1 {
            *b
        }
    }
    let s = Settings::new(1e-6, V1::new(1e-6));
    let mut it = Integrator::new();
    let mut y = V1::new(0.0);
    let r = it.advance(&mut Bad, &s, 0.0, 1.0, &mut y);
    match r {
        Err((Failure::Problem { message, .. }, _)) => assert!(message.contains("workspace")),
        other => panic!("{other:?}"),
    }
}

#[test]
fn settings_are_validated() {
    let mut s = Settings::new(1e-6, V1::new(1e-6));
    assert!(s.validate().is_ok());
    s.rtol = 0.0;
    assert!(s.validate().unwrap_err().contains("relative tolerance"));
    s.rtol = 1e-6;
    s.atol[0] = f64::NAN;
    assert!(s.validate().unwrap_err().contains("state 0"));
}

#[test]
fn proposals_snap_to_a_grid_that_ignores_the_last_bits() {
    for h in [0.01, 0.00999999999999979, 0.010000000000000002, 3.3e-4, 1.0] {
        let q = quantize(h);
        assert!(
            q <= h * (1.0 + 1e-9) && q > h / 1.19 / (1.0 + 1e-9),
            "{h} → {q}"
        );
        let k = 4.0 * q.log2();
        assert!((k - k.round()).abs() < 1e-9, "{q} is on the grid");
    }
    assert_eq!(quantize(0.01), quantize(0.00999999999999979));
    assert_eq!(quantize(0.01), quantize(0.010000000000000002));
}

#[test]
fn advance_past_stops_at_the_first_step_end_after_the_target() {
    let mut p = DenseProblem::new(pr(-50.0), |_, _| M1::new(-50.0));
    let s = Settings::new(1e-8, V1::new(1e-8));
    let mut it = Integrator::new();
    let mut y = V1::new(1.0);
    it.advance(&mut p, &s, 0.0, 1.0, &mut y).unwrap();
    let h = it.h_next.unwrap();
    let r = it
        .advance_past(&mut p, &s, 1.0, 1.0 + 0.1 * h, &mut y)
        .unwrap();
    assert!(r.t_end >= 1.0 + 0.1 * h, "{}", r.t_end);
    assert!(r.last_start.0 < 1.0 + 0.1 * h);
    assert_eq!(
        r.stats.accepted, 1,
        "one full step, not shortened to the target"
    );
    assert!((y[0] - r.t_end.cos()).abs() < 1e-6);
}

struct Limited<P>(P, f64);

impl<P: Problem<1>> Problem<1> for Limited<P> {
    fn rhs(&mut self, t: f64, y: &V1) -> Result<V1, String> {
        self.0.rhs(t, y)
    }
    fn prepare(&mut self, t: f64, y: &V1, hg: f64, refresh: bool) -> Result<bool, String> {
        self.0.prepare(t, y, hg, refresh)
    }
    fn solve(&self, b: &V1) -> V1 {
        self.0.solve(b)
    }
    fn step_limit(&self) -> f64 {
        self.1
    }
}

#[test]
fn the_problems_step_limit_is_obeyed() {
    let mut p = Limited(DenseProblem::new(pr(-5.0), |_, _| M1::new(-5.0)), 0.003);
    let s = Settings::new(1e-3, V1::new(1e-3));
    let mut it = Integrator::new();
    let mut y = V1::new(1.0);
    let st = it.advance(&mut p, &s, 0.0, 1.0, &mut y).unwrap();
    assert!(st.h_max <= 0.003 * (1.0 + 1e-9), "{}", st.h_max);
    let r = it.advance_past(&mut p, &s, 1.0, 2.0, &mut y).unwrap();
    assert!(r.stats.h_max <= 0.003 * (1.0 + 1e-9));
}

/// A problem that records the accepted steps it is told of, and can refuse one.
struct Watched<P> {
    inner: P,
    steps: Vec<(f64, f64, f64, f64)>,
    refuse_after: Option<f64>,
}

impl<P: Problem<1>> Problem<1> for Watched<P> {
    fn rhs(&mut self, t: f64, y: &V1) -> Result<V1, String> {
        self.inner.rhs(t, y)
    }
    fn prepare(&mut self, t: f64, y: &V1, hg: f64, refresh: bool) -> Result<bool, String> {
        self.inner.prepare(t, y, hg, refresh)
    }
    fn solve(&self, b: &V1) -> V1 {
        self.inner.solve(b)
    }
    fn step_limit(&self) -> f64 {
        self.inner.step_limit()
    }
    fn accepted(&mut self, t0: f64, y0: &V1, t1: f64, y1: &V1) -> Result<(), String> {
        if self.refuse_after.is_some_and(|t| t1 > t) {
            return Err(format!("refused the step ending at {t1}"));
        }
        self.steps.push((t0, y0[0], t1, y1[0]));
        Ok(())
    }
}

#[test]
fn every_accepted_step_is_reported_once_in_order_and_a_refusal_stops() {
    for past in [false, true] {
        let mut p = Watched {
            inner: DenseProblem::new(pr(-50.0), |_, _| M1::new(-50.0)),
            steps: vec![],
            refuse_after: None,
        };
        let s = Settings::new(1e-6, V1::new(1e-9));
        let mut it = Integrator::new();
        let mut y = V1::new(1.0);
        let (t_end, st) = if past {
            let r = it.advance_past(&mut p, &s, 0.0, 2.0, &mut y).unwrap();
            (r.t_end, r.stats)
        } else {
            (2.0, it.advance(&mut p, &s, 0.0, 2.0, &mut y).unwrap())
        };
        assert_eq!(p.steps.len() as u64, st.accepted);
        assert!(st.rejected > 0 || st.accepted > 10, "{st:?}");
        // contiguous from the start to the end, each starting from the last one's value
        assert_eq!((p.steps[0].0, p.steps[0].1), (0.0, 1.0));
        for w in p.steps.windows(2) {
            assert_eq!((w[0].2, w[0].3), (w[1].0, w[1].1));
        }
        let last = p.steps.last().unwrap();
        assert_eq!((last.2, last.3), (t_end, y[0]));
        assert!(past || t_end == 2.0);

        // a refusal is a failure of the problem at the start of the refused step
        let mut q = Watched {
            inner: DenseProblem::new(pr(-50.0), |_, _| M1::new(-50.0)),
            steps: vec![],
            refuse_after: Some(1.0),
        };
        let mut it = Integrator::new();
        let mut y = V1::new(1.0);
        let e = if past {
            it.advance_past(&mut q, &s, 0.0, 2.0, &mut y).unwrap_err()
        } else {
            it.advance(&mut q, &s, 0.0, 2.0, &mut y).unwrap_err()
        };
        match e.0 {
            Failure::Problem { t, message } => {
                assert!(t <= 1.0 && message.contains("refused"), "{t} {message}");
                assert_eq!(q.steps.last().unwrap().2, t);
            }
            f => panic!("{f:?}"),
        }
    }
}

#[test]
fn the_jacobian_is_refreshed_after_its_step_budget() {
    // no rejection and no age limit: only the step budget refreshes it
    let run = |budget: u64| {
        let mut p = DenseProblem::new(pr(-50.0), |_, _| M1::new(-50.0));
        let mut s = Settings::new(1e-8, V1::new(1e-8));
        s.jacobian_max_steps = budget;
        let mut it = Integrator::new();
        let mut y = V1::new(1.0);
        it.advance(&mut p, &s, 0.0, 2.0, &mut y).unwrap()
    };
    let (once, every3) = (run(u64::MAX), run(3));
    assert!(once.accepted > 9, "{once:?}");
    assert_eq!(once.jacobians, 1 + once.rejected, "{once:?}");
    assert!(every3.jacobians >= every3.accepted / 3, "{every3:?}");
}

#[test]
fn the_methods_name_themselves_and_their_order() {
    assert_eq!(Method::Ros34pw2.name(), "ROS34PW2");
    assert_eq!(Method::Ros2.name(), "ROS2");
    assert_eq!(Method::Ros34pw2.order(), 3);
    assert_eq!(Method::Ros2.order(), 2);
}

#[test]
fn every_bound_of_the_settings_is_checked_at_its_edge() {
    let ok = Settings::new(1e-6, V1::new(1e-6));
    let refused = |f: &dyn Fn(&mut Settings<1>), says: &str| {
        let mut s = ok.clone();
        f(&mut s);
        let e = s.validate().expect_err(says);
        assert!(e.contains(says), "{e}");
    };
    refused(&|s| s.rtol = 1.0, "relative tolerance 1");
    refused(&|s| s.atol[0] = 0.0, "state 0 = 0");
    refused(&|s| s.atol[0] = f64::INFINITY, "state 0 = inf");
    refused(&|s| s.max_step = 0.0, "largest step 0");
    refused(&|s| s.max_step = f64::NAN, "largest step NaN");
    refused(&|s| s.jacobian_max_age = 0.0, "Jacobian age limit 0");
    refused(&|s| s.jacobian_max_age = f64::NAN, "Jacobian age limit NaN");
    let mut edge = ok.clone();
    edge.rtol = 0.999;
    edge.max_step = f64::INFINITY;
    assert_eq!(edge.validate(), Ok(()));
}

#[test]
fn settings_saved_before_the_jacobian_step_budget_existed_read_as_unlimited() {
    let mut saved = Settings::new(1e-6, V1::new(1e-6));
    (saved.max_step, saved.jacobian_max_age) = (1.0, 1.0); // JSON has no infinity
    let mut v = serde_json::to_value(saved).unwrap();
    v.as_object_mut().unwrap().remove("jacobian_max_steps");
    let s: Settings<1> = serde_json::from_value(v).unwrap();
    assert_eq!(s.jacobian_max_steps, u64::MAX);
}

#[test]
fn failures_say_where_and_why() {
    let cases = [
        (
            Failure::Problem {
                t: 0.25,
                message: "the target left the workspace".into(),
            },
            "at t = 0.25 s: the target left the workspace",
        ),
        (
            Failure::StepCollapse {
                t: 1.0,
                h: 1e-14,
                err: 3.0,
            },
            "at t = 1 s the step size collapsed to 1e-14 s",
        ),
        (
            Failure::TooManySteps { t: 0.5, steps: 10 },
            "10 steps were not enough",
        ),
    ];
    for (f, says) in cases {
        assert!(f.to_string().contains(says), "{f}");
    }
}

#[test]
fn without_a_step_limit_a_smooth_problem_takes_long_steps() {
    // y' = −0.01·y over 1000 s: the default step limit is none, so steps grow past 1 s
    let mut p = DenseProblem::new(|_, y: &V1| V1::new(-0.01 * y[0]), |_, _| M1::new(-0.01));
    let s = Settings::new(1e-4, V1::new(1e-6));
    let mut it = Integrator::new();
    let mut y = V1::new(1.0);
    let st = it.advance(&mut p, &s, 0.0, 1000.0, &mut y).unwrap();
    assert!(st.h_max > 10.0, "{st:?}");
    // the smallest accepted step is reported, not left at 0
    assert!(st.h_min > 0.0 && st.h_min <= st.h_max, "{st:?}");
    assert!((y[0] - (-10.0f64).exp()).abs() < 1e-4 * 10.0, "{}", y[0]);
}

#[test]
fn an_interval_across_zero_starts_from_a_step_of_its_own_scale() {
    // the span of [−1, 1] is 2 (not t0 + t1 = 0): the first step is sized from it
    let mut p = DenseProblem::new(|_, y: &V1| V1::new(-y[0]), |_, _| M1::new(-1.0));
    let s = Settings::new(1e-6, V1::new(1e-9));
    let mut it = Integrator::new();
    let mut y = V1::new(1.0);
    let st = it.advance(&mut p, &s, -1.0, 1.0, &mut y).unwrap();
    assert!(st.h_min > 1e-6, "{st:?}");
    assert!((y[0] - (-2.0f64).exp()).abs() < 1e-5, "{}", y[0]);
}

#[test]
fn a_blow_up_far_from_zero_collapses_at_the_resolution_of_t() {
    // y' = y², y(t0) = 1 blows up at t0 + 1; at t0 = 10⁶ a step below 16 ε·10⁶ (3.6 ns)
    // cannot move t, so the integration must stop as a collapse, not count steps
    let t0 = 1e6;
    let mut p = DenseProblem::new(
        |_, y: &V1| V1::new(y[0] * y[0]),
        |_, y: &V1| M1::new(2.0 * y[0]),
    );
    let mut s = Settings::new(1e-6, V1::new(1e-6));
    s.max_steps = 200_000;
    let mut it = Integrator::new();
    let mut y = V1::new(1.0);
    match it.advance(&mut p, &s, t0, t0 + 2.0, &mut y) {
        Err((Failure::StepCollapse { t, h, .. }, _)) => {
            assert!(t > t0 + 0.9 && t < t0 + 1.01, "stopped at {t}");
            assert!(h > 1e-10, "collapsed only at h = {h:e}");
        }
        other => panic!("expected a step collapse, got {other:?}"),
    }
}

/// A problem whose step limit falls when a Jacobian is prepared after `at` (an unstable
/// mode appearing): the limit is known only after `prepare`, so a step already sized must be
/// retaken shorter.
struct LimitAfter<P> {
    inner: P,
    at: f64,
    limit: f64,
    now: f64,
}

impl<P: Problem<1>> Problem<1> for LimitAfter<P> {
    fn rhs(&mut self, t: f64, y: &V1) -> Result<V1, String> {
        self.inner.rhs(t, y)
    }
    fn prepare(&mut self, t: f64, y: &V1, hg: f64, refresh: bool) -> Result<bool, String> {
        if refresh && t >= self.at {
            self.now = self.limit;
        }
        self.inner.prepare(t, y, hg, refresh)
    }
    fn solve(&self, b: &V1) -> V1 {
        self.inner.solve(b)
    }
    fn step_limit(&self) -> f64 {
        self.now
    }
}

#[test]
fn a_step_limit_that_falls_with_a_fresh_jacobian_retakes_the_step() {
    let mut p = Watched {
        inner: LimitAfter {
            inner: DenseProblem::new(|_, y: &V1| V1::new(-0.1 * y[0]), |_, _| M1::new(-0.1)),
            at: 0.5,
            limit: 0.01,
            now: f64::INFINITY,
        },
        steps: vec![],
        refuse_after: None,
    };
    let mut s = Settings::new(1e-3, V1::new(1e-3));
    s.max_step = 0.1;
    s.jacobian_max_age = 0.3;
    let mut it = Integrator::new();
    let mut y = V1::new(1.0);
    it.advance(&mut p, &s, 0.0, 2.0, &mut y).unwrap();
    // once the limit has fallen (at the first fresh Jacobian after 0.5 s), no accepted step
    // is longer than it
    let fell = p
        .steps
        .iter()
        .position(|s| s.2 - s.0 <= 0.01 * (1.0 + 1e-9))
        .unwrap();
    assert!(
        p.steps[fell].0 >= 0.5 && p.steps[fell].0 < 0.9,
        "{:?}",
        p.steps[fell]
    );
    for st in &p.steps[fell..] {
        assert!(st.2 - st.0 <= 0.01 * (1.0 + 1e-9), "{st:?}");
    }
    assert!(
        p.steps[..fell].iter().any(|st| st.2 - st.0 > 0.05),
        "{:?}",
        p.steps
    );
}

#[test]
fn the_jacobian_ages_by_simulated_time() {
    // fixed steps of 1/8 s, no rejection: with an age limit of 1/4 s a Jacobian made at t is
    // stale once t' − t > 1/4, so they are made at 0, 3/8 and 6/8
    let mut p = DenseProblem::new(|_, y: &V1| V1::new(-0.01 * y[0]), |_, _| M1::new(-0.01));
    let mut s = Settings::new(0.5, V1::new(1e9));
    s.max_step = 0.125;
    s.jacobian_max_age = 0.25;
    let mut it = Integrator::new();
    it.h_next = Some(0.125);
    let mut y = V1::new(1.0);
    let st = it.advance(&mut p, &s, 0.0, 1.0, &mut y).unwrap();
    assert_eq!((st.accepted, st.rejected), (8, 0), "{st:?}");
    assert_eq!(st.jacobians, 3, "{st:?}");
    assert!(st.factorizations >= st.jacobians, "{st:?}");
}

#[test]
fn the_step_budget_stops_the_integration_and_counts_every_step() {
    let mut p = DenseProblem::new(|_, y: &V1| V1::new(-0.01 * y[0]), |_, _| M1::new(-0.01));
    let mut s = Settings::new(0.5, V1::new(1e9));
    s.max_step = 0.125;
    s.max_steps = 5;
    let mut it = Integrator::new();
    it.h_next = Some(0.125);
    let mut y = V1::new(1.0);
    match it.advance(&mut p, &s, 0.0, 1.0, &mut y) {
        Err((Failure::TooManySteps { t, steps }, st)) => {
            assert_eq!(steps, 5);
            assert_eq!(st.accepted + st.rejected, 5);
            assert!((t - 0.625).abs() < 1e-12, "{t}");
        }
        other => panic!("expected the step budget to stop it, got {other:?}"),
    }
}

#[test]
fn the_stats_name_the_smallest_and_largest_step_and_count_rejections_in_the_budget() {
    // steps that grow from a small start: h_min is the smallest, not the last
    let mut p = Watched {
        inner: DenseProblem::new(|_, y: &V1| V1::new(-0.01 * y[0]), |_, _| M1::new(-0.01)),
        steps: vec![],
        refuse_after: None,
    };
    let s = Settings::new(1e-4, V1::new(1e-6));
    let mut it = Integrator::new();
    let mut y = V1::new(1.0);
    let st = it.advance(&mut p, &s, 0.0, 1000.0, &mut y).unwrap();
    let lengths: Vec<f64> = p.steps.iter().map(|s| s.2 - s.0).collect();
    let (lo, hi) = lengths
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &h| (a.min(h), b.max(h)));
    assert_eq!((st.h_min, st.h_max), (lo, hi), "{lengths:?}");
    assert!(lo < 0.5 * lengths[lengths.len() - 2], "{lengths:?}");
    // a first step far too long is rejected; the budget counts rejected steps too
    let mut q = DenseProblem::new(pr(-50.0), |_, _| M1::new(-50.0));
    let mut s = Settings::new(1e-8, V1::new(1e-8));
    s.max_steps = 6;
    let mut it = Integrator::new();
    it.h_next = Some(1.0);
    let mut y = V1::new(1.0);
    match it.advance(&mut q, &s, 0.0, 2.0, &mut y) {
        Err((Failure::TooManySteps { steps, .. }, st)) => {
            assert!(st.rejected > 0, "{st:?}");
            assert_eq!(steps, 6);
            assert_eq!(st.accepted + st.rejected, 6, "{st:?}");
        }
        other => panic!("expected the step budget to stop it, got {other:?}"),
    }
}

#[test]
fn the_step_controller_follows_its_formula_at_every_bound() {
    // accepted: 0.9·err^(−1/(q+1)), clamped to [0.2, 5], no growth right after a rejection
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    assert!(close(
        growth_factor(0.5, 2, false),
        0.9 * 0.5f64.powf(-1.0 / 3.0)
    ));
    assert!(close(
        growth_factor(0.5, 3, false),
        0.9 * 0.5f64.powf(-0.25)
    ));
    assert_eq!(growth_factor(1e-12, 2, false), 5.0);
    assert_eq!(growth_factor(0.5, 2, true), 1.0);
    assert_eq!(growth_factor(1e3, 2, false), 0.2);
    // rejected: the same formula in [0.2, 0.9]; 0.25 for a non-finite error
    assert!(close(shrink_factor(2.0, 2), 0.9 * 2.0f64.powf(-1.0 / 3.0)));
    assert!(close(shrink_factor(2.0, 3), 0.9 * 2.0f64.powf(-0.25)));
    assert_eq!(shrink_factor(0.5, 2), 0.9);
    assert_eq!(shrink_factor(1e6, 2), 0.2);
    assert_eq!(shrink_factor(f64::NAN, 2), 0.25);
    assert_eq!(shrink_factor(f64::INFINITY, 2), 0.25);
    // inside an interval: shrink at once, grow only by 20 % or more
    assert_eq!(inside_interval(1.0, 1.0, 0.9), 0.9);
    assert_eq!(inside_interval(1.0, 1.0, 1.1), 1.0);
    assert_eq!(inside_interval(1.0, 1.0, 1.2), 1.2);
    assert_eq!(inside_interval(0.7, 1.0, 1.0), 0.7);
    // the step limit, beyond rounding
    assert!(exceeds_limit(0.1, 0.01));
    assert!(!exceeds_limit(0.01 * (1.0 + 5e-10), 0.01));
    assert!(exceeds_limit(0.01 * (1.0 + 2e-9), 0.01));
    assert!(!exceeds_limit(0.005, 0.01));
}

#[test]
fn quantize_keeps_the_grid_and_leaves_what_is_not_a_step() {
    for k in -8..=8 {
        let g = (k as f64 / 4.0).exp2();
        assert_eq!(quantize(g), g, "grid point 2^({k}/4)");
        assert_eq!(quantize(g * 1.1), g);
    }
    assert_eq!(quantize(1.0), 1.0);
    assert_eq!(quantize(-1.0), -1.0);
    assert!(quantize(f64::NAN).is_nan());
    assert_eq!(quantize(f64::INFINITY), f64::INFINITY);
}

#[test]
fn the_error_norm_is_the_rms_over_the_states_of_each_error_in_its_own_scale() {
    type V2 = SVector<f64, 2>;
    let mut s = Settings::new(0.1, V2::new(1.0, 1.0));
    s.atol = V2::new(1.0, 2.0);
    // scales atol + rtol·max(|y0|, |y1|): 1 + 0.1·10 = 2 and 2 + 0.1·20 = 4
    let (y0, y1) = (V2::new(10.0, -5.0), V2::new(-4.0, 20.0));
    let e = V2::new(2.0, 12.0);
    let v = error_norm(&s, &e, &y0, &y1);
    let want = ((1.0f64 + 9.0) / 2.0).sqrt();
    assert!((v - want).abs() < 1e-15, "{v} vs {want}");
    assert_eq!(
        error_norm(&s, &V2::new(f64::NAN, 0.0), &y0, &y1),
        f64::INFINITY
    );
}

#[test]
fn every_stage_is_one_right_hand_side() {
    // fixed steps from a given size: no starting-step estimate, no rejection; ROS34PW2 has
    // four stages, ROS2 two, each one evaluation of f
    for (method, stages) in [(Method::Ros34pw2, 4), (Method::Ros2, 2)] {
        let mut p = DenseProblem::new(pr(-5.0), |_, _| M1::new(-5.0));
        let mut s = Settings::new(0.5, V1::new(1e9));
        s.method = method;
        s.max_step = 0.125;
        let mut it = Integrator::new();
        it.h_next = Some(0.125);
        let mut y = V1::new(1.0);
        let st = it.advance(&mut p, &s, 0.0, 1.0, &mut y).unwrap();
        assert_eq!((st.accepted, st.rejected), (8, 0));
        assert_eq!(st.rhs_evaluations, 8 * stages, "{method:?}: {st:?}");
    }
}

#[test]
fn dense_lu_agrees_with_nalgebras_lu_and_refuses_a_singular_matrix() {
    type M3 = SMatrix<f64, 3, 3>;
    type V3 = SVector<f64, 3>;
    // a pivot must move (a zero in the corner), and every elimination loop runs
    let a = M3::new(0.0, 2.0, 1.0, 4.0, -1.0, 3.0, 2.0, 5.0, -2.0);
    let b = V3::new(1.0, -2.0, 3.0);
    let mine = DenseLu::new(a).unwrap().solve(&b);
    let theirs = a.lu().solve(&b).unwrap();
    assert!((mine - theirs).norm() < 1e-13, "{mine} vs {theirs}");
    assert!((a * mine - b).norm() < 1e-13);
    let singular = M3::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0);
    assert!(DenseLu::new(singular).is_none());
    assert!(DenseLu::new(M3::from_element(f64::NAN)).is_none());
}

#[test]
fn the_starting_step_follows_hairer_norsett_wanner() {
    // §II.4 of Solving ODEs I: d0 = ‖y‖, d1 = ‖f(t, y)‖ in the error scale; h0 = 0.01·d0/d1
    // (1e-6 when either is below 1e-5), one explicit Euler step to estimate d2 = ‖f′‖, and
    // h1 = (0.01 / max(d1, d2))^(1/(q+1)); the start is min(100·h0, h1), capped by the span
    // and the largest step
    type V2 = SVector<f64, 2>;
    type M2 = SMatrix<f64, 2, 2>;
    let expected =
        |f: &dyn Fn(f64, &V2) -> V2, s: &Settings<2>, q: u32, t: f64, span: f64, y: V2| {
            let sc = V2::new(
                s.atol[0] + s.rtol * y[0].abs(),
                s.atol[1] + s.rtol * y[1].abs(),
            );
            let norm = |v: V2| (((v[0] / sc[0]).powi(2) + (v[1] / sc[1]).powi(2)) / 2.0).sqrt();
            let f0 = f(t, &y);
            let (d0, d1) = (norm(y), norm(f0));
            let h0 = if d0 < 1e-5 || d1 < 1e-5 {
                1e-6
            } else {
                0.01 * d0 / d1
            };
            let h0 = h0.min(span).min(s.max_step);
            let d2 = norm(f(t + h0, &(y + f0 * h0)) - f0) / h0;
            let dm = d1.max(d2);
            let h1 = if dm <= 1e-15 {
                (h0 * 1e-3).max(1e-6)
            } else {
                (0.01 / dm).powf(1.0 / (q as f64 + 1.0))
            };
            (100.0 * h0).min(h1).min(span).min(s.max_step).max(1e-12)
        };
    let mut s = Settings::new(1e-3, V2::new(1e-6, 1e-4));
    let f = |t: f64, y: &V2| V2::new(-2.0 * y[0] + t, -0.5 * y[1] * y[1]);
    for (y, span, max_step, q) in [
        (V2::new(1.0, 4.0), 10.0, f64::INFINITY, 2), // h1 decides
        (V2::new(1.0, 4.0), 1e-4, f64::INFINITY, 3), // the span caps it
        (V2::new(1.0, 4.0), 10.0, 2e-3, 2),          // the largest step caps it
        (V2::new(0.0, 0.0), 10.0, f64::INFINITY, 2), // y = 0: h0 = 1e-6, then 100·h0
    ] {
        s.max_step = max_step;
        let mut p = DenseProblem::new(f, |_, _| M2::zeros());
        let mut st = Stats::default();
        let got = initial_step(&mut p, &s, q, 0.5, span, &y, &mut st).unwrap();
        let want = expected(&f, &s, q, 0.5, span, y);
        assert!(
            (got - want).abs() <= 1e-14 * want,
            "{y} {span} {max_step}: {got} vs {want}"
        );
        assert_eq!(st.rhs_evaluations, 2);
    }
    // f not finite (y = 0 in f = 1/y): h0 = 1e-6, and no rate to trust: the start is h0·1e-3
    let mut pole = DenseProblem::new(|_, y: &V2| V2::new(1.0 / y[0], 0.0), |_, _| M2::zeros());
    let h = initial_step(
        &mut pole,
        &s,
        2,
        0.0,
        10.0,
        &V2::zeros(),
        &mut Stats::default(),
    );
    assert_eq!(h.unwrap(), 1e-9);
    // f = 0: no rate to go by, the start is max(h0·1e-3, 1e-6)
    s.max_step = f64::INFINITY;
    let mut still = DenseProblem::new(|_, _: &V2| V2::zeros(), |_, _| M2::zeros());
    let h = initial_step(
        &mut still,
        &s,
        2,
        0.0,
        10.0,
        &V2::new(1.0, 1.0),
        &mut Stats::default(),
    );
    assert_eq!(h.unwrap(), 1e-6);
}

/// A ball dropped from height 1 m under g = 9.81 m/s², bouncing with restitution e: its
/// flight is a parabola, so the cubic Hermite interpolant is exact and the located bounces
/// must agree with the closed form t_k = t₀·(1 + 2e(1 − e^(k−1))/(1 − e)), t₀ = sqrt(2/g).
struct Ball {
    e: f64,
    lu: Option<DenseLu<2>>,
}

impl Problem<2> for Ball {
    fn rhs(&mut self, _t: f64, y: &SVector<f64, 2>) -> Result<SVector<f64, 2>, String> {
        Ok(SVector::<f64, 2>::new(y[1], -9.81))
    }
    fn prepare(
        &mut self,
        _t: f64,
        _y: &SVector<f64, 2>,
        hg: f64,
        _refresh: bool,
    ) -> Result<bool, String> {
        self.lu = DenseLu::new(SMatrix::<f64, 2, 2>::new(1.0, -hg, 0.0, 1.0));
        Ok(true)
    }
    fn solve(&self, b: &SVector<f64, 2>) -> SVector<f64, 2> {
        self.lu.as_ref().unwrap().solve(b)
    }
    fn event(
        &mut self,
        t0: f64,
        y0: &SVector<f64, 2>,
        t1: f64,
        y1: &SVector<f64, 2>,
    ) -> Result<Option<(f64, SVector<f64, 2>)>, String> {
        // the height, positive in flight (a ball just bounced starts at 0 and rises)
        if !(y1[0] <= 0.0 && y0[0] >= 0.0 && y1[1] < 0.0) {
            return Ok(None);
        }
        let (f0, f1) = (self.rhs(t0, y0)?, self.rhs(t1, y1)?);
        let at = |t: f64| hermite((t0, y0, &f0), (t1, y1, &f1), t);
        let g0 = if y0[0] > 0.0 {
            y0[0]
        } else {
            f64::MIN_POSITIVE
        };
        let te = first_crossing(|t| at(t)[0], (t0, g0), (t1, y1[0]), 1e-13);
        Ok(Some((te, at(te))))
    }
}

#[test]
fn located_events_stop_the_step_where_the_closed_form_puts_them() {
    let e = 0.8;
    let mut p = Ball { e, lu: None };
    let s = Settings::new(1e-6, SVector::<f64, 2>::repeat(1e-6));
    let mut it = Integrator::new();
    let mut y = SVector::<f64, 2>::new(1.0, 0.0);
    let mut t = 0.0;
    let t0 = (2.0 / 9.81f64).sqrt();
    let mut bounces = vec![];
    while t < 3.0 && bounces.len() < 6 {
        let st = it.advance(&mut p, &s, t, 3.0, &mut y).unwrap();
        match st.event {
            Some(te) => {
                assert!(te > t && te < 3.0, "event at {te} inside ({t}, 3)");
                t = te;
                bounces.push(te);
                // the new mode: the ball leaves the floor at e times its speed
                y = SVector::<f64, 2>::new(0.0, -p.e * y[1]);
                it.restart();
            }
            None => t = 3.0,
        }
    }
    assert!(bounces.len() >= 5, "bounces {bounces:?}");
    for (k, tb) in bounces.iter().enumerate() {
        let want = t0 * (1.0 + 2.0 * e * (1.0 - e.powi(k as i32)) / (1.0 - e));
        assert!(
            (tb - want).abs() < 1e-9,
            "bounce {k}: at {tb}, closed form {want}"
        );
    }
}

#[test]
fn the_crossing_is_found_on_the_far_side_within_the_tolerance() {
    // cos t − 0.5 crosses at π/3; a cubic, a function flat at its root, a jump
    type Case<'a> = (&'a dyn Fn(f64) -> f64, f64, f64, f64);
    let cases: [Case; 4] = [
        (
            &|t: f64| t.cos() - 0.5,
            0.0,
            2.0,
            std::f64::consts::FRAC_PI_3,
        ),
        (&|t: f64| 0.3 - t * t * t, 0.0, 1.0, 0.3f64.cbrt()),
        (&|t: f64| -(t - 0.7).powi(3), 0.0, 1.0, 0.7),
        (&|t: f64| if t < 0.25 { 1.0 } else { -1.0 }, 0.0, 1.0, 0.25),
    ];
    for (g, a, b, root) in cases {
        let mut calls = 0;
        let te = first_crossing(
            |t| {
                calls += 1;
                g(t)
            },
            (a, g(a)),
            (b, g(b)),
            1e-12,
        );
        assert!(g(te) <= 0.0, "far side: g({te}) = {}", g(te));
        assert!(te - root < 1e-11 && te >= root - 1e-11, "{te} vs {root}");
        assert!(calls < 120, "{calls} evaluations");
    }
}

#[test]
fn no_event_leaves_the_integration_unchanged() {
    // the default hook: the same steps and result as before events existed
    let mut p = DenseProblem::new(pr(-50.0), |_, _| M1::new(-50.0));
    let s = Settings::new(1e-6, V1::new(1e-6));
    let mut y = V1::new(1.0);
    let st = Integrator::new()
        .advance(&mut p, &s, 0.0, 2.0, &mut y)
        .unwrap();
    assert_eq!(st.event, None);
    assert!((y[0] - 2f64.cos()).abs() < 1e-4);
}
