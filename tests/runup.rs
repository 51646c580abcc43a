//! The run-up (docs/model.md section 4, "Run-up"; docs/formats.md, "Run-up document"): each
//! rpm's results equal independent `simulate` runs of the idler scenario built at that rpm from
//! the engine form through the gearbox document; the engine converts at each rpm; the order
//! tables interpolate linearly in rpm, exactly at the nodes and constant outside; any split of
//! the rpm values over workers, merged, equals one run; bad documents name the field; the CLI
//! exits 2 on them.

use rattlelab::analysis::metrics::Metrics;
use rattlelab::doc::gearbox::{EngineFile, EngineOrderFile, GearboxFile};
use rattlelab::doc::parse_file;
use rattlelab::doc::presets::{lookup, preset, GEARBOX_PRESETS, RUNUP_PRESETS};
use rattlelab::doc::runup::interpolate;
use rattlelab::doc::scenario::ScenarioFile;
use rattlelab::noise::runup::{merge, point, points, run, Runup, RunupFile};
use rattlelab::noise::sound_pressure_level;
use rattlelab::solver::simulate;
use std::f64::consts::TAU;
use std::process::Command;

/// A short run-up of the Table 2 gearbox: order 2 from a two-node table (8 rad/s at 1000 rpm,
/// 4 rad/s at 2000 rpm), order 4 at 1 % of the mean speed; speeds 2 and 5; rpm 900 … 2100 in 4.
fn short_doc() -> serde_json::Value {
    serde_json::json!({
        "gearbox": "table2-gearbox",
        "engine": { "cylinders": 4, "strokes": 4, "orders": [
            { "order": 2, "table": [ { "rpm": 1000, "amplitude": 8.0 },
                                     { "rpm": 2000, "amplitude": 4.0 } ] },
            { "order": 4, "amplitude_percent": 1.0, "phase": 0.3 } ] },
        "rpm": { "from": 900, "to": 2100, "steps": 4 },
        "speeds": [2, 5],
        "run": { "transient_periods": 20, "record_periods": 10 },
        "campbell": { "signal": "impacts", "bins": 9, "max_frequency_hz": 200 }
    })
}

fn runup(doc: &serde_json::Value) -> Runup {
    Runup::from_json(&doc.to_string()).expect("valid run-up")
}

fn error_of(doc: &serde_json::Value) -> String {
    Runup::from_json(&doc.to_string())
        .expect_err("invalid run-up")
        .to_string()
}

/// Order 2's amplitude of [`short_doc`] at `rpm`, written out: 8 rad/s up to 1000 rpm, 4 from
/// 2000, the straight line between.
fn order2_amplitude(rpm: f64) -> f64 {
    if rpm <= 1000.0 {
        8.0
    } else if rpm >= 2000.0 {
        4.0
    } else {
        8.0 + (4.0 - 8.0) * (rpm - 1000.0) / 1000.0
    }
}

/// The gearbox document at `rpm` built by hand: the preset, the run settings, the engine form.
fn gearbox_at(rpm: f64) -> rattlelab::model::gearbox::Gearbox {
    let mut g: GearboxFile =
        parse_file(lookup(GEARBOX_PRESETS, "table2-gearbox").unwrap()).expect("preset");
    g.run.transient_periods = Some(20.0);
    g.run.record_periods = Some(10.0);
    g.excitation = None;
    g.engine = Some(EngineFile {
        rpm,
        cylinders: 4.0,
        strokes: Some(4.0),
        orders: Some(vec![
            EngineOrderFile {
                order: 2.0,
                amplitude: Some(order2_amplitude(rpm)),
                amplitude_percent: None,
                phase: 0.0,
            },
            EngineOrderFile {
                order: 4.0,
                amplitude: None,
                amplitude_percent: Some(1.0),
                phase: 0.3,
            },
        ]),
        firing_amplitude: None,
    });
    g.validate().expect("valid gearbox")
}

#[test]
fn every_rpm_equals_independent_simulate_runs_of_its_idlers() {
    let r = runup(&short_doc());
    let whole = run(&r, &mut |_, _| true).expect("runs");
    assert_eq!(whole.rpm, vec![900.0, 1300.0, 1700.0, 2100.0]);
    for p in &whole.points {
        let g = gearbox_at(p.rpm);
        // The engine form: T = 60 · 2 / rpm, engine orders 2 and 4 as harmonics 4 and 8.
        assert_eq!(p.period_s, 120.0 / p.rpm);
        let h = g.excitation().harmonics();
        assert_eq!((h[0].order, h[1].order), (4, 8));
        assert_eq!(h[0].amplitude, order2_amplitude(p.rpm));
        assert_eq!(h[1].amplitude, 1.0 / 100.0 * (TAU * p.rpm / 60.0));
        assert_eq!(p.speeds.iter().map(|s| s.speed).collect::<Vec<_>>(), [2, 5]);
        let mut worst = (0usize, 0usize, f64::NEG_INFINITY);
        for s in &p.speeds {
            assert_eq!(s.idlers.len(), 4, "every stage but the engaged one");
            let mut energy = 0.0;
            for i in &s.idlers {
                assert_ne!(i.stage, s.speed);
                let sc = g.idler_scenario(i.stage, s.speed);
                let sim = simulate(&sc).expect("independent run");
                let level = sound_pressure_level(g.k(), sim.summary.max_abs_intensity, g.l_basic());
                assert_eq!(i.metrics, Metrics::of(&sim, &sc).with_spl(level));
                assert_eq!(i.level_db, Some(level));
                energy += 10f64.powf(0.1 * level);
                if i.metrics.dissipated_power_w > worst.2 {
                    worst = (s.speed, i.stage, i.metrics.dissipated_power_w);
                }
            }
            // Paper (13): the energetic sum of the speed's levels.
            let total = s.total_db.expect("a gearbox has totals");
            assert!((total - 10.0 * energy.log10()).abs() < 1e-12, "{total}");
        }
        assert_eq!(
            (p.worst.speed, p.worst.stage, p.worst.dissipated_power_w),
            worst
        );
        let totals = p.speeds.iter().map(|s| s.total_db.unwrap());
        assert_eq!(p.worst.total_db, Some(totals.fold(f64::MIN, f64::max)));
    }
}

#[test]
fn a_scenario_run_up_equals_simulate_of_the_scenario_with_the_engine() {
    let mut doc = short_doc();
    let o = doc.as_object_mut().unwrap();
    o.remove("gearbox");
    o.remove("speeds");
    o.insert("scenario".into(), "table1".into());
    let r = runup(&doc);
    let whole = run(&r, &mut |_, _| true).expect("runs");
    for p in &whole.points {
        let mut f: ScenarioFile = parse_file(preset("table1").unwrap()).unwrap();
        f.run.transient_periods = Some(20.0);
        f.run.record_periods = Some(10.0);
        f.excitation.period = None;
        f.excitation.harmonics = None;
        f.excitation.engine = Some(EngineFile {
            rpm: p.rpm,
            cylinders: 4.0,
            strokes: None,
            orders: Some(vec![
                EngineOrderFile {
                    order: 2.0,
                    amplitude: Some(order2_amplitude(p.rpm)),
                    amplitude_percent: None,
                    phase: 0.0,
                },
                EngineOrderFile {
                    order: 4.0,
                    amplitude: None,
                    amplitude_percent: Some(1.0),
                    phase: 0.3,
                },
            ]),
            firing_amplitude: None,
        });
        let sc = f.validate().expect("valid scenario");
        let sim = simulate(&sc).expect("runs");
        let [s] = &p.speeds[..] else {
            panic!("one speed")
        };
        assert_eq!((s.speed, s.total_db), (0, None));
        assert_eq!(s.idlers[0].metrics, Metrics::of(&sim, &sc));
        assert_eq!(s.idlers[0].level_db, None);
    }
}

#[test]
fn tables_interpolate_linearly_exact_at_the_nodes_and_constant_outside() {
    let nodes = [(1000.0, 8.0), (1500.0, 5.0), (3000.0, 2.0)];
    for (rpm, a) in nodes {
        assert_eq!(interpolate(&nodes, rpm), a);
    }
    assert_eq!(interpolate(&nodes, 500.0), 8.0);
    assert_eq!(interpolate(&nodes, 9000.0), 2.0);
    // A quarter of the way from 1500 to 3000 rpm: 5 − 3/4.
    assert!((interpolate(&nodes, 1875.0) - 4.25).abs() < 1e-15);
    assert!((interpolate(&nodes, 1250.0) - 6.5).abs() < 1e-15);
    assert_eq!(interpolate(&[(2000.0, 3.0)], 10.0), 3.0);
    // Through the document: the engine form at a node carries the node's value, between the
    // nodes the line; a `%` table gives `amplitude_percent`.
    let mut doc = short_doc();
    doc["engine"]["orders"][1] = serde_json::json!({ "order": 4, "table": [
        { "rpm": 1000, "amplitude_percent": 2.0 }, { "rpm": 3000, "amplitude_percent": 1.0 } ] });
    let r = runup(&doc);
    let e = r.engine_at(1000.0);
    let o = e.orders.as_ref().unwrap();
    assert_eq!(
        (o[0].amplitude, o[1].amplitude_percent),
        (Some(8.0), Some(2.0))
    );
    let o = r.engine_at(2000.0).orders.unwrap();
    assert_eq!(
        (o[0].amplitude, o[1].amplitude_percent),
        (Some(4.0), Some(1.5))
    );
    assert_eq!(r.engine_at(1500.0).orders.unwrap()[0].amplitude, Some(6.0));
    assert_eq!(
        r.engine_at(100.0).orders.unwrap()[1].amplitude_percent,
        Some(2.0)
    );
}

#[test]
fn any_split_of_the_rpm_values_merges_to_one_run() {
    let r = runup(&short_doc());
    let whole = run(&r, &mut |_, _| true).expect("runs");
    let one = |i: usize| point(&r, i).expect("point");
    let singles = (0..4).rev().map(|i| vec![one(i)]).collect::<Vec<_>>();
    assert_eq!(merge(&r, singles).expect("merges"), whole);
    let a = points(&r, 0, 1, &mut |_, _| true).expect("chunk");
    let b = points(&r, 1, 4, &mut |_, _| true).expect("chunk");
    let empty = points(&r, 2, 2, &mut |_, _| true).expect("empty chunk");
    assert!(empty.is_empty());
    assert_eq!(merge(&r, vec![b.clone(), empty, a.clone()]).unwrap(), whole);
    // Every index exactly once, at its own rpm.
    let e = merge(&r, vec![b.clone()]).expect_err("index 0 missing");
    assert!(e.to_string().contains("chunks"), "{e}");
    let e = merge(&r, vec![a.clone(), a.clone(), b.clone()]).expect_err("twice");
    assert!(e.to_string().contains("chunks"), "{e}");
    let mut moved = a.clone();
    moved[0].point.rpm = 1000.0;
    let e = merge(&r, vec![moved, b]).expect_err("another rpm");
    assert!(e.to_string().contains("chunks"), "{e}");
    assert!(points(&r, 3, 5, &mut |_, _| true).is_err());
    assert!(points(&r, 3, 2, &mut |_, _| true).is_err());
    // Cancelling stops the run.
    let e = run(&r, &mut |_, _| false).expect_err("cancelled");
    assert!(e.to_string().contains("cancelled"), "{e}");
    // The Campbell rows: one per rpm on the common grid, 0 … 200 Hz in 9.
    let c = &whole.campbell;
    assert_eq!(
        c.frequency_hz,
        (0..9).map(|j| 25.0 * j as f64).collect::<Vec<_>>()
    );
    assert_eq!(c.amplitude.len(), 4);
    assert!(c.amplitude.iter().all(|row| row.len() == 9));
    assert_eq!((c.unit.as_str(), c.orders.clone()), ("N", vec![2.0, 4.0]));
    // The default idler is each rpm's loudest.
    for (p, idler) in whole.points.iter().zip(&c.idlers) {
        assert_eq!(*idler, [p.worst.speed, p.worst.stage]);
    }
}

#[test]
fn bad_documents_name_the_field() {
    let cases: Vec<(&str, serde_json::Value, &str)> = vec![
        ("/engine/rpm", serde_json::json!(1500), "engine"),
        ("/rpm/from", serde_json::json!(-5), "rpm.from"),
        ("/rpm/to", serde_json::json!(1e9), "rpm.to"),
        ("/rpm/steps", serde_json::json!(2.5), "rpm.steps"),
        ("/rpm/steps", serde_json::json!(100_000), "rpm.steps"),
        (
            "/engine/orders/0/table/1/rpm",
            serde_json::json!(900),
            "engine.orders[0].table[1].rpm",
        ),
        (
            "/engine/orders/0/table/1/amplitude",
            serde_json::json!(-1),
            "engine.orders[0].table[1].amplitude",
        ),
        (
            "/engine/orders/0/amplitude",
            serde_json::json!(3),
            "engine.orders[0]",
        ),
        (
            "/engine/orders/1/order",
            serde_json::json!(2.25),
            "engine.orders[1].order",
        ),
        ("/engine/strokes", serde_json::json!(3), "engine.strokes"),
        ("/speeds/0", serde_json::json!(9), "speeds[0]"),
        (
            "/campbell/idler",
            serde_json::json!({"speed": 2, "stage": 2}),
            "campbell.idler.stage",
        ),
        (
            "/campbell/idler",
            serde_json::json!({"speed": 1, "stage": 2}),
            "campbell.idler.speed",
        ),
        ("/campbell/bins", serde_json::json!(1), "campbell.bins"),
        ("/scenario", serde_json::json!("table1"), "scenario"),
        ("/gearbox", serde_json::json!("nope"), "gearbox"),
        (
            "/run/record_periods",
            serde_json::json!(0),
            "gearbox.run.record_periods",
        ),
    ];
    for (path, value, field) in cases {
        let mut doc = short_doc();
        let (parent, key) = path.rsplit_once('/').unwrap();
        let obj = doc.pointer_mut(parent).expect(parent);
        match obj {
            serde_json::Value::Object(m) => {
                m.insert(key.into(), value);
            }
            serde_json::Value::Array(a) => a[key.parse::<usize>().unwrap()] = value,
            _ => unreachable!(),
        }
        let e = error_of(&doc);
        assert!(e.contains(field), "{path}: {e}");
    }
    // An order needs an amplitude in one form.
    let mut doc = short_doc();
    doc["engine"]["orders"][1] = serde_json::json!({ "order": 4 });
    assert!(error_of(&doc).contains("engine.orders[1].amplitude"));
    // The job limit: the steps a run-up of this work may have.
    let mut doc = short_doc();
    doc["run"] = serde_json::json!({ "transient_periods": 10000, "record_periods": 1000 });
    doc["rpm"]["steps"] = 10000.into();
    assert!(error_of(&doc).contains("rpm.steps"));
}

#[test]
fn the_preset_validates_and_states_its_orders() {
    let (name, text) = RUNUP_PRESETS[0];
    assert_eq!(name, "runup-table2");
    let f: RunupFile = parse_file(text).expect("parses");
    assert!(f.notes.as_deref().is_some_and(|n| n.len() > 200));
    let r = f.validate().expect("valid");
    assert_eq!((r.rpm()[0], *r.rpm().last().unwrap()), (800.0, 3000.0));
    // At 1500 rpm the firing order (2) is the gearbox preset's H = 2π rad/s at T = 80 ms.
    let g = r.gearbox_at(1500.0).unwrap().unwrap();
    assert_eq!(g.excitation().period(), 0.08);
    let h = g.excitation().harmonics();
    assert_eq!(h[0].order, 4);
    assert!((h[0].amplitude - TAU).abs() < 1e-12, "{}", h[0].amplitude);
}

#[test]
fn the_cli_prints_csv_with_units_and_exits_2_on_bad_input() {
    let dir = std::env::temp_dir().join(format!("rattlelab-runup-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut doc = short_doc();
    doc["rpm"]["steps"] = 2.into();
    let good = dir.join("good.json");
    std::fs::write(&good, doc.to_string()).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .args(["runup", good.to_str().unwrap(), "--csv"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("rpm,period_s,speed,stage,name,impact_rate_Hz,"));
    assert!(header.contains("dissipated_power_W") && header.contains("level_dB"));
    // 2 rpm × 2 speeds × 4 idlers.
    assert_eq!(lines.count(), 16);
    doc["rpm"]["from"] = (-1).into();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, doc.to_string()).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .args(["runup", bad.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("rpm.from"));
    std::fs::remove_dir_all(&dir).ok();
}
