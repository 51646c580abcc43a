//! Harmonics of a measured speed trace (docs/model.md, "Harmonics of a measured trace";
//! docs/formats.md, "Trace CSV"): a synthetic trace with known harmonics, a mean, uneven
//! sampling (seeded jitter) over a non-integer number of periods gives its harmonics back to
//! 1e-3 relative (amplitudes) and 1e-3 rad (phases), from the speed and from the exactly
//! integrated angle; the residual is the part left out; every CSV error names its line and its
//! column; the CLI prints the result and exits 2 on bad input.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg as Pcg64;
use rattlelab::analysis::trace::{harmonics_from_csv, TraceHarmonics};
use rattlelab::doc::trace::{parse_trace, TraceOptions, TraceSettings};
use rattlelab::error::ParamError;
use rattlelab::model::excitation::{Excitation, Harmonic};
use std::f64::consts::TAU;
use std::io::Write;
use std::process::{Command, Stdio};

const T: f64 = 0.08;
const MEAN: f64 = 157.0;
/// (order, amplitude rad/s, phase rad): several orders, amplitudes and phases.
const KNOWN: [(u32, f64, f64); 4] = [(1, 6.0, 0.3), (2, 3.0, -2.1), (4, 1.5, 2.9), (6, 0.8, -0.7)];

const NAMES: [&str; 6] = [
    "period",
    "rpm",
    "strokes",
    "threshold",
    "min_amplitude",
    "max_order",
];

fn options(s: TraceSettings) -> TraceOptions {
    s.validate("", NAMES).unwrap()
}

fn with_period(max_order: f64, threshold: f64) -> TraceOptions {
    options(TraceSettings {
        period: Some(T),
        max_order: Some(max_order),
        threshold: Some(threshold),
        ..Default::default()
    })
}

/// Ω(t) of `harmonics` about `MEAN`, rad/s, and its exact integral θ(t) with θ(0) = 1 rad.
fn omega(h: &[(u32, f64, f64)], t: f64) -> f64 {
    MEAN + h
        .iter()
        .map(|&(k, a, p)| a * (TAU * f64::from(k) / T * t + p).sin())
        .sum::<f64>()
}
fn angle(h: &[(u32, f64, f64)], t: f64) -> f64 {
    let at = |t: f64| {
        MEAN * t
            - h.iter()
                .map(|&(k, a, p)| {
                    let w = TAU * f64::from(k) / T;
                    a / w * (w * t + p).cos()
                })
                .sum::<f64>()
    };
    1.0 + at(t) - at(0.0)
}

/// Times from 0.013 s over 7.37 periods, 400 a period on average, each displaced by up to ±40 %
/// of the mean spacing (seeded).
fn times(seed: u64) -> Vec<f64> {
    let mut rng = Pcg64::seed_from_u64(seed);
    let n = (7.37 * 400.0) as usize;
    let dt = 7.37 * T / n as f64;
    (0..n)
        .map(|i| 0.013 + (i as f64 + 0.8 * (rng.random::<f64>() - 0.5)) * dt)
        .collect()
}

fn csv(column: &str, t: &[f64], f: impl Fn(f64) -> f64) -> String {
    let mut s = format!("t_s,{column},torque_nm\n");
    for &x in t {
        s.push_str(&format!("{x},{},12.5\n", f(x)));
    }
    s
}

fn wrap(d: f64) -> f64 {
    (d + TAU / 2.0).rem_euclid(TAU) - TAU / 2.0
}

/// Asserts that `r` lists exactly `h` to 1e-3 relative in amplitude and 1e-3 rad in phase.
fn assert_recovered(r: &TraceHarmonics, h: &[(u32, f64, f64)]) {
    let orders: Vec<u32> = r.harmonics.iter().map(|x| x.order).collect();
    let want: Vec<u32> = h.iter().map(|x| x.0).collect();
    assert_eq!(orders, want, "{r:?}");
    for (got, &(k, a, p)) in r.harmonics.iter().zip(h) {
        assert!(
            ((got.amplitude - a) / a).abs() < 1e-3,
            "order {k}: H {} vs {a}",
            got.amplitude
        );
        assert!(
            wrap(got.phase - p).abs() < 1e-3,
            "order {k}: φ {} vs {p}",
            got.phase
        );
    }
    assert!(((r.mean_rad_per_s - MEAN) / MEAN).abs() < 1e-6, "{r:?}");
    assert_eq!(r.period, T);
    assert_eq!(r.periods_used, 7, "7.37 periods hold 7 whole ones");
}

#[test]
fn known_harmonics_come_back_from_an_unevenly_sampled_speed_trace() {
    for seed in [1, 2, 3] {
        let t = times(seed);
        let text = csv("omega_rad_per_s", &t, |x| omega(&KNOWN, x));
        let (_, r, _) = harmonics_from_csv(&text, &with_period(12.0, 0.01)).unwrap();
        assert_recovered(&r, &KNOWN);
        assert_eq!(r.samples, t.len());
        // Band-limited: what is left is the interpolation error only.
        assert!(r.residual_fraction < 1e-4, "{r:?}");
    }
}

#[test]
fn known_harmonics_come_back_from_the_exactly_integrated_angle() {
    for seed in [4, 5] {
        let t = times(seed);
        let text = csv("angle_rad", &t, |x| angle(&KNOWN, x));
        let (_, r, omega_at) = harmonics_from_csv(&text, &with_period(12.0, 0.01)).unwrap();
        assert_recovered(&r, &KNOWN);
        assert!(r.residual_fraction < 1e-3, "{r:?}");
        // The differentiated trace is the speed (the spline's slope, O(h³)).
        for (i, &x) in t.iter().enumerate() {
            assert!((omega_at[i] - omega(&KNOWN, x)).abs() < 0.05, "t = {x}");
        }
    }
}

#[test]
fn the_harmonics_are_the_scenarios_excitation() {
    // Pasted into a scenario, Ω(t) = Σ H_k sin(2πk t / T + φ_k) is the trace about its mean.
    let t = times(6);
    let text = csv("omega_rad_per_s", &t, |x| omega(&KNOWN, x));
    let (_, r, _) = harmonics_from_csv(&text, &with_period(12.0, 0.01)).unwrap();
    let h = r
        .harmonics
        .iter()
        .map(|h| Harmonic {
            order: h.order,
            amplitude: h.amplitude,
            phase: h.phase,
        })
        .collect();
    let e = Excitation::new(r.period, h).unwrap();
    for &x in t.iter().step_by(97) {
        let want = omega(&KNOWN, x) - MEAN;
        assert!((e.angular_velocity(x) - want).abs() < 1e-2, "t = {x}");
    }
}

/// RMS over the samples of the harmonic `(k, a, p)` alone, rad/s.
fn sample_rms(t: &[f64], h: (u32, f64, f64)) -> f64 {
    let s: f64 = t.iter().map(|&x| (omega(&[h], x) - MEAN).powi(2)).sum();
    (s / t.len() as f64).sqrt()
}

#[test]
fn a_harmonic_above_max_order_is_the_residual() {
    let t = times(7);
    let extra = (9, 0.5, 1.0);
    let mut all = KNOWN.to_vec();
    all.push(extra);
    let text = csv("omega_rad_per_s", &t, |x| omega(&all, x));
    let (_, r, _) = harmonics_from_csv(&text, &with_period(8.0, 0.01)).unwrap();
    assert_eq!(r.max_order, 8);
    assert_recovered(&r, &KNOWN);
    let known = sample_rms(&t, extra);
    assert!(
        ((r.residual_rms - known) / known).abs() < 1e-2,
        "residual {} vs the left-out harmonic's RMS {known}",
        r.residual_rms
    );
    let signal = (t
        .iter()
        .map(|&x| (omega(&all, x) - MEAN).powi(2))
        .sum::<f64>()
        / t.len() as f64)
        .sqrt();
    assert!((r.residual_fraction - r.residual_rms / signal).abs() < 1e-3 * r.residual_fraction);
}

#[test]
fn a_harmonic_below_the_threshold_is_the_residual() {
    let t = times(8);
    // 0.5 % of the largest (6 rad/s): under the default 1 % threshold.
    let small = (3, 0.03, 0.4);
    let mut all = KNOWN.to_vec();
    all.push(small);
    let text = csv("omega_rad_per_s", &t, |x| omega(&all, x));
    let (_, r, _) = harmonics_from_csv(&text, &with_period(12.0, 0.01)).unwrap();
    assert_recovered(&r, &KNOWN);
    let known = sample_rms(&t, small);
    assert!(((r.residual_rms - known) / known).abs() < 1e-2, "{r:?}");
    // With no threshold it is listed, and the residual is gone.
    let (_, r0, _) = harmonics_from_csv(&text, &with_period(12.0, 0.0)).unwrap();
    let h3 = r0.harmonics.iter().find(|h| h.order == 3).unwrap();
    assert!(((h3.amplitude - 0.03) / 0.03).abs() < 1e-3, "{h3:?}");
    assert_eq!(
        r0.harmonics.len(),
        12,
        "threshold 0 lists every order analysed"
    );
    assert!(r0.residual_rms < 1e-2 * known);
    // An absolute threshold drops what is under it as well.
    let abs = options(TraceSettings {
        period: Some(T),
        max_order: Some(12.0),
        threshold: Some(0.0),
        min_amplitude: Some(1.0),
        ..Default::default()
    });
    let (_, ra, _) = harmonics_from_csv(&text, &abs).unwrap();
    let orders: Vec<u32> = ra.harmonics.iter().map(|h| h.order).collect();
    assert_eq!(orders, vec![1, 2, 4]);
}

#[test]
fn the_period_comes_from_rpm_as_one_engine_cycle() {
    let rpm = |rpm: f64, strokes: Option<f64>| {
        TraceSettings {
            rpm: Some(rpm),
            strokes,
            ..Default::default()
        }
        .validate("", NAMES)
    };
    // docs/model.md, Excitation: T = 120 / rpm for four strokes; 60 / rpm for two.
    assert_eq!(rpm(1500.0, None).unwrap().period, 0.08);
    assert_eq!(rpm(1500.0, Some(2.0)).unwrap().period, 0.04);
    assert_eq!(rpm(1500.0, Some(3.0)).unwrap_err().field(), "strokes");
    assert_eq!(rpm(0.0, None).unwrap_err().field(), "rpm");
    let both = TraceSettings {
        period: Some(T),
        rpm: Some(1500.0),
        ..Default::default()
    };
    assert!(matches!(
        both.validate("", NAMES),
        Err(ParamError::Conflict { .. })
    ));
    let none = TraceSettings::default().validate("options.", NAMES);
    assert_eq!(none.unwrap_err().field(), "options.period");
    // The same trace analysed with T given and with T from rpm.
    let t = times(9);
    let text = csv("omega_rad_per_s", &t, |x| omega(&KNOWN, x));
    let a = harmonics_from_csv(&text, &rpm(1500.0, None).unwrap())
        .unwrap()
        .1;
    let b = harmonics_from_csv(&text, &with_period(32.0, 0.01))
        .unwrap()
        .1;
    assert_eq!(a, b);
}

/// The field of the error `text` gives, with T = 0.08 s.
fn error_field(text: &str) -> String {
    match harmonics_from_csv(text, &with_period(8.0, 0.01)) {
        Err(e) => e.field().to_string(),
        Ok(r) => panic!("accepted: {:?}", r.1),
    }
}

/// A valid body of `rows` samples 1 ms apart.
fn rows(from: usize, to: usize) -> String {
    (from..to)
        .map(|i| format!("{},{}\n", i as f64 * 1e-3, 100.0 + (i as f64).sin()))
        .collect()
}

#[test]
fn every_csv_error_names_its_line_and_column() {
    let body = rows(0, 100); // 0 … 99 ms: more than one period of 80 ms
                             // Missing columns, named on the header's line (line 2 after a comment).
    let f = error_field(&format!("# bench 3\nt,omega_rad_per_s\n{body}"));
    assert_eq!(f, "line 2, column t_s");
    assert_eq!(
        error_field(&format!("t_s,speed\n{body}")),
        "line 1, column omega_rad_per_s"
    );
    assert_eq!(
        error_field(&format!("t_s,omega_rad_per_s,angle_rad\n{body}")),
        "line 1, column angle_rad"
    );
    assert_eq!(
        error_field(&format!("t_s,t_s,omega_rad_per_s\n{body}")),
        "line 1, column t_s"
    );
    assert_eq!(error_field(""), "line 1, column t_s");
    // Bad values: lines counted as an editor does (header 1, first row 2, blank lines too).
    let head = "t_s,omega_rad_per_s\n";
    let bad = |row: &str| format!("{head}{}\n{row}\n{}", rows(0, 3).trim_end(), rows(4, 100));
    assert_eq!(
        error_field(&bad("0.003,abc")),
        "line 5, column omega_rad_per_s"
    );
    assert_eq!(
        error_field(&bad("0.003,NaN")),
        "line 5, column omega_rad_per_s"
    );
    assert_eq!(
        error_field(&bad("0.003,inf")),
        "line 5, column omega_rad_per_s"
    );
    assert_eq!(error_field(&bad("x,100")), "line 5, column t_s");
    assert_eq!(error_field(&bad("0.003")), "line 5, column omega_rad_per_s");
    assert_eq!(error_field(&bad("0.002,100")), "line 5, column t_s");
    assert_eq!(error_field(&bad("0.001,100")), "line 5, column t_s");
    let e = harmonics_from_csv(&bad("0.003,NaN"), &with_period(8.0, 0.01)).unwrap_err();
    assert!(matches!(e, ParamError::NotFinite { .. }), "{e:?}");
    let e = harmonics_from_csv(&bad("0.002,100"), &with_period(8.0, 0.01)).unwrap_err();
    assert!(e.to_string().contains("must increase"), "{e}");
    // Shorter than one period (79 ms < 80 ms): named at the last row's time.
    assert_eq!(
        error_field(&format!("{head}{}", rows(0, 80))),
        "line 81, column t_s"
    );
    // Too few samples for the spline, and too few a period to resample (3 a period).
    assert_eq!(
        error_field(&format!("{head}0,1\n0.1,2\n0.2,3\n")),
        "line 4, column t_s"
    );
    let sparse: String = (0..10)
        .map(|i| format!("{},{}\n", f64::from(i) * 0.03, i))
        .collect();
    let e = harmonics_from_csv(&format!("{head}{sparse}"), &with_period(8.0, 0.01)).unwrap_err();
    assert_eq!(e.field(), "line 11, column t_s");
    assert!(e.to_string().contains("too few to resample"), "{e}");
    // Blank lines, comments, quoted names and other columns are fine.
    let ok = format!("# rig 4\n\n\"t_s\", volts ,omega_rad_per_s\n{}", {
        (0..100)
            .map(|i| format!("{}, x ,{}\n", f64::from(i) * 1e-3, 100))
            .collect::<String>()
    });
    let trace = parse_trace(&ok).unwrap();
    assert_eq!(trace.t.len(), 100);
    assert_eq!(trace.lines[0], 4);
}

#[test]
fn the_cli_prints_the_harmonics_and_exits_2_on_bad_input() {
    let t = times(10);
    let text = csv("omega_rad_per_s", &t, |x| omega(&KNOWN, x));
    let run = |args: &[&str], stdin: &str| {
        let mut child = Command::new(env!("CARGO_BIN_EXE_rattlelab"))
            .args(args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // The options are checked before the file is read: a refused run may close stdin.
        let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
        child.wait_with_output().unwrap()
    };
    let out = run(
        &["excitation", "-", "--rpm", "1500", "--max-order", "12"],
        &text,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["period"], 0.08);
    let h = v["harmonics"].as_array().unwrap();
    assert_eq!(h.len(), KNOWN.len());
    for (got, &(k, a, _)) in h.iter().zip(&KNOWN) {
        assert_eq!(got["order"], k);
        assert!((got["amplitude"].as_f64().unwrap() - a).abs() < 1e-3 * a);
    }
    for key in [
        "mean_rad_per_s",
        "residual_rms",
        "residual_fraction",
        "periods_used",
        "samples",
    ] {
        assert!(v.get(key).is_some(), "{key}");
    }
    // The harmonics paste into a scenario's excitation as they are.
    let mut scenario: serde_json::Value =
        serde_json::from_str(rattlelab::doc::presets::preset("table1").unwrap()).unwrap();
    scenario["excitation"]["period"] = v["period"].clone();
    scenario["excitation"]["harmonics"] = v["harmonics"].clone();
    assert!(rattlelab::Scenario::from_json(&scenario.to_string()).is_ok());
    // Bad input: exit 2, the line and the column on stderr, nothing on stdout.
    let mut lines: Vec<&str> = text.lines().collect();
    lines[2] = "0,1,1"; // before the first row's time
    let bad = lines.join("\n");
    let e = run(&["excitation", "-", "--period", "0.08"], &bad);
    assert_eq!(e.status.code(), Some(2));
    assert!(e.stdout.is_empty());
    let msg = String::from_utf8_lossy(&e.stderr);
    assert!(msg.contains("line 3, column t_s"), "{msg}");
    let e = run(&["excitation", "-", "--period=-1"], &text);
    assert_eq!(e.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&e.stderr).contains("--period"));
}

#[test]
fn the_spline_reproduces_a_cubic_and_a_hand_built_trace_is_checked() {
    use rattlelab::analysis::trace::{trace_harmonics, Spline};
    use rattlelab::doc::trace::{Trace, TraceColumn};
    // Not-a-knot ends reproduce any cubic exactly, on uneven knots, value and slope.
    let x = [0.0, 0.3, 0.35, 0.9, 1.4, 1.45, 2.2];
    let p = |t: f64| 2.0 - 1.5 * t + 0.7 * t * t - 0.4 * t * t * t;
    let dp = |t: f64| -1.5 + 1.4 * t - 1.2 * t * t;
    let s = Spline::new(&x, x.iter().map(|&t| p(t)).collect()).unwrap();
    let mut hint = 0;
    for k in 0..=44 {
        let t = 0.05 * f64::from(k);
        let (v, d) = s.eval(t, &mut hint);
        assert!(
            (v - p(t)).abs() < 1e-12 && (d - dp(t)).abs() < 1e-11,
            "t = {t}"
        );
    }
    assert!(Spline::new(&x[..3], vec![1.0, 2.0, 3.0]).is_none());
    assert!(Spline::new(&[0.0, 1.0, 1.0, 2.0], vec![0.0; 4]).is_none());
    // A trace built by hand is checked, not trusted.
    let short = Trace {
        t: vec![0.0, 0.1],
        values: vec![1.0, 2.0],
        column: TraceColumn::Omega,
        lines: vec![2, 3],
    };
    assert_eq!(
        trace_harmonics(&short, &with_period(4.0, 0.01))
            .unwrap_err()
            .field(),
        "trace"
    );
    let mut uneven = short.clone();
    uneven.t = vec![0.0, 0.1, 0.2, 0.3, 0.4];
    assert_eq!(
        trace_harmonics(&uneven, &with_period(4.0, 0.01))
            .unwrap_err()
            .field(),
        "trace"
    );
}
