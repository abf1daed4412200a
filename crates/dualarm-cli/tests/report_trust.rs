//! Issue 21's figure and report classes through the real binary: the PNG is
//! the SVG rasterised (one drawing), Fig. 7 and the contact forces get a panel
//! after the start transient, the traction ceiling is drawn, a compare gets a
//! log |e| panel, a dropped run's plots default to the time it was held and
//! its tables (CLI and report) take the rows of one table, while held.

mod report_support;

use report_support::*;

#[test]
fn the_png_is_the_svg_rasterised() {
    let dir = out_dir("report_trust_png");
    dualarm(&["run", "--set", "sim.duration=0.3", "--out", arg(&dir)], 0);
    for stem in ["fig4_x", "fig7_resultant", "traction"] {
        let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap();
        let png = std::fs::read(dir.join(format!("{stem}.png"))).unwrap();
        assert_eq!(dualarm_report::plot::rasterize(&svg).unwrap(), png, "{stem}.png is not {stem}.svg rasterised");
    }
    // the start transient gets its own column; the traction ceiling is marked
    check_svg(&dir.join("fig7_resultant.svg"), &["F_x [N], t ≥ 0.1 s", "M_z [N m], t ≥ 0.1 s"]).unwrap();
    check_svg(&dir.join("contact_forces.svg"), &["f_i [N], t ≥ 0.1 s"]).unwrap();
    check_svg(&dir.join("traction.svg"), &["clip at"]).unwrap();
}

#[test]
fn a_compare_has_a_log_error_panel() {
    let dir = out_dir("report_trust_compare");
    dualarm(&["compare", "--vary", "controller.kind=paper,computed-torque", "--set", "sim.duration=0.2", "--out", arg(&dir)], 0);
    check_png(&dir.join("compare_errors_log.png")).unwrap();
    check_svg(&dir.join("compare_errors_log.svg"), &["log₁₀ |e_x / 1 m|", "kind=paper", "kind=computed-torque"]).unwrap();
}

#[test]
fn a_dropped_run_shows_the_time_held_and_its_figures_while_held() {
    let dir = out_dir("report_trust_drop");
    let out = dualarm(&["run", "--set", "plant.kind=friction", "--set", "controller.squeeze=off", "--set", "sim.duration=0.5", "--out", arg(&dir)], 0);
    let table = String::from_utf8_lossy(&out.stdout).into_owned();
    let summary: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let td = summary["dropped_at"].as_f64().expect("the object is dropped");
    // the largest error is the tracking while held, not the free fall after
    let e_y = summary["max_abs_error"]["y"].as_f64().unwrap();
    assert!(e_y < 1e-2, "max |e_y| = {e_y} m: the free fall after the drop was counted");
    assert!(table.contains("held") && table.contains(&format!("dropped at {td:.4} s")), "{table}");
    assert!(table.contains("not compared"), "the pad plant is not the paper's scenario:\n{table}");
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    for row in ["max |λ1|/(μ f1)", "max cone ratio 1", "max slip 1", "held", "dropped at"] {
        assert!(html.contains(row), "the report lacks the CLI's row {row:?}");
    }
    assert!(html.contains("The object was dropped early"), "the page says its plots show the time held");
    assert!(!html.contains("-0.000e0"), "a signed zero is printed");
    // the time plots end shortly after the drop (half the time held again), not at the end of the fall
    let end = ((td + (0.5 * td).max(2e-3)) * 1e9).round() / 1e9;
    assert!(html.contains(&format!("0 s ≤ t ≤ {end} s")), "the plots do not show 0 … {end} s");
}
