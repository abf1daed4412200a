//! The report module on a run folder made with the library: every figure file
//! exists, each PNG is valid, each SVG is well formed and carries its axis
//! labels; the page is self-contained; output is byte-identical on a rebuild;
//! bad folders get clear errors.

#[allow(dead_code)]
#[path = "../src/report/mod.rs"]
mod report;
mod report_support;

use report_support::*;

#[test]
fn every_run_figure_exists_is_valid_and_labelled() {
    let dir = out_dir("report_files_run");
    write_run_folder(&dir, &reference(3.0));
    let files = report::write_run_report(&dir).expect("report");
    assert!(files.figures.len() >= 2 * RUN_FIGURE_LABELS.len(), "{:?}", files.figures);
    for (stem, labels) in RUN_FIGURE_LABELS {
        let (w, h) = check_png(&dir.join(format!("{stem}.png"))).unwrap();
        assert!(w >= 600 && h >= 300, "{stem}.png is {w}×{h}");
        check_svg(&dir.join(format!("{stem}.svg")), labels).unwrap();
    }
    // the figures beyond the paper that the reference run has columns for
    check_svg(&dir.join("adaptation.svg"), &["‖Ŵ‖ [-]", "estimated M [kg]", "estimated J [kg m²]", "true M", "true J"]).unwrap();
    check_svg(&dir.join("singularity.svg"), &["σ_min(J_i) [m]"]).unwrap();
    for f in &files.figures {
        match f.extension().and_then(|e| e.to_str()) {
            Some("png") => drop(check_png(f).unwrap()),
            Some("svg") => check_svg(f, &["t [s]"]).unwrap(),
            other => panic!("unexpected figure file {f:?} ({other:?})"),
        }
    }
    println!("figures of the reference run: {}", dir.display());
}

#[test]
fn the_page_is_self_contained_and_rebuilds_identically() {
    let dir = out_dir("report_files_page");
    write_run_folder(&dir, &reference(0.5));
    let first = report::write_run_report(&dir).unwrap();
    let html = std::fs::read_to_string(&first.html).unwrap();
    for needle in ["<canvas id=\"scene\"", "id=\"play\"", "id=\"slider\"", "id=\"run-data\"", "5.000 mm", "0.6000 mm", "0.01500 rad", "<svg"] {
        assert!(html.contains(needle), "report.html lacks {needle:?}");
    }
    // nothing fetched: no external script, style, image or font
    for bad in ["src=\"http", "href=\"http", "src=\"//", "@import", "url("] {
        assert!(!html.contains(bad), "report.html refers outside itself: {bad:?}");
    }
    // every figure's SVG is inline
    assert_eq!(html.matches("<svg").count(), first.figures.len() / 2);
    let before: Vec<Vec<u8>> = first.figures.iter().chain([&first.html]).map(|f| std::fs::read(f).unwrap()).collect();
    let again = report::rebuild(&dir).unwrap();
    assert_eq!(again, first);
    let after: Vec<Vec<u8>> = again.figures.iter().chain([&again.html]).map(|f| std::fs::read(f).unwrap()).collect();
    assert!(before == after, "a rebuild changed the output");
    // no temporary file left behind
    let leftovers: Vec<_> = std::fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).filter(|e| e.file_name().to_string_lossy().contains(".tmp-")).collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn a_compare_folder_gets_overlays_and_a_page() {
    let dir = out_dir("report_files_compare");
    let mut labels = Vec::new();
    for (label, kind) in [("paper", "paper"), ("eq14", "eq14")] {
        let mut sc = reference(1.0);
        sc.controller.kind = serde_json::from_value(serde_json::Value::String(kind.into())).unwrap();
        let sub = dir.join(label);
        std::fs::create_dir_all(&sub).unwrap();
        write_run_folder(&sub, &sc);
        labels.push((label.to_string(), sub));
    }
    let files = report::rebuild(&dir).expect("a compare folder is detected");
    for stem in ["compare_errors", "compare_normal_forces", "compare_torques"] {
        check_png(&dir.join(format!("{stem}.png"))).unwrap();
    }
    check_svg(&dir.join("compare_errors.svg"), &["e_x [mm]", "e_y [mm]", "e_θ [rad]", "t [s]", "paper", "eq14"]).unwrap();
    check_svg(&dir.join("compare_normal_forces.svg"), &["f1 [N]", "f2 [N]"]).unwrap();
    check_svg(&dir.join("compare_torques.svg"), &["τ1 [N m]", "τ6 [N m]"]).unwrap();
    let html = std::fs::read_to_string(&files.html).unwrap();
    assert!(html.contains("id=\"variant\"") && html.contains(">eq14<"));
    assert_eq!(report::write_compare_report(&dir, &labels).unwrap(), files);
}

#[test]
fn bad_folders_get_errors_that_name_the_problem() {
    let missing = out_dir("report_files_bad").join("nope");
    let e = report::rebuild(&missing).unwrap_err().to_string();
    assert!(e.contains("nope"), "{e}");

    let empty = out_dir("report_files_empty");
    let e = report::rebuild(&empty).unwrap_err().to_string();
    assert!(e.contains("not a run folder"), "{e}");

    let dir = out_dir("report_files_badcsv");
    write_run_folder(&dir, &reference(0.05));
    let csv = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    let mut lines: Vec<String> = csv.lines().map(String::from).collect();
    let mut fields: Vec<&str> = lines[3].split(',').collect();
    fields[2] = "oops";
    lines[3] = fields.join(",");
    std::fs::write(dir.join("timeseries.csv"), lines.join("\n")).unwrap();
    let e = report::write_run_report(&dir).unwrap_err().to_string();
    assert!(e.contains("line 4") && e.contains("`y`") && e.contains("oops"), "{e}");

    let header = csv.replacen("theta_d,", "theta_desired,", 1);
    std::fs::write(dir.join("timeseries.csv"), header).unwrap();
    let e = report::write_run_report(&dir).unwrap_err().to_string();
    assert!(e.contains("missing column `theta_d`"), "{e}");
}
