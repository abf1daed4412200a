//! The report opens in headless Chromium without a console error; after a
//! scripted press of play the animation's drawn state changes; a screenshot is
//! written for the test log.

#[allow(dead_code)]
#[path = "../src/report/mod.rs"]
mod report;
mod report_support;

use report_support::browser;
use report_support::*;

#[test]
fn the_report_plays_in_headless_chromium() {
    let dir = out_dir("report_browser");
    write_run_folder(&dir, &reference(3.0));
    let files = report::write_run_report(&dir).expect("report");
    let url = browser::file_url(&files.html, "selftest");

    // The page's self-test presses play, waits 0.8 s, compares the drawn
    // state (frame, object pose, canvas pixels), pauses, and writes its verdict.
    let r = browser::run(&dir, "profile-dom", &url, &["--virtual-time-budget=5000", "--dump-dom"]);
    let verdict = browser::selftest_verdict(&r.stdout).unwrap_or_else(|| {
        panic!("no self-test verdict in the DOM; chromium's log:\n{}", r.stderr);
    });
    println!("{verdict}");
    assert!(verdict.starts_with("SELFTEST PASS"), "{verdict}");
    assert!(verdict.ends_with("errors: none"), "{verdict}");
    let console = browser::console_lines(&r.stderr);
    assert!(console.is_empty(), "the page wrote to the console:\n{}", console.join("\n"));

    let shot = dir.join("report_screenshot.png");
    let _ = std::fs::remove_file(&shot);
    let r = browser::run(&dir, "profile-shot", &url, &["--virtual-time-budget=5000", "--window-size=1100,1500", &format!("--screenshot={}", shot.display())]);
    let (w, h) = check_png(&shot).unwrap_or_else(|e| panic!("{e}; chromium's log:\n{}", r.stderr));
    assert_eq!((w, h), (1100, 1500));
    println!("screenshot of the report: {} ({w}×{h})", shot.display());
}

#[test]
fn the_compare_report_plays_in_headless_chromium() {
    let dir = out_dir("report_browser_compare");
    let mut runs = Vec::new();
    for (label, w0) in [("w0=6", 6.0), ("w0=0", 0.0)] {
        let mut sc = reference(1.0);
        sc.controller.rbf.w0 = w0;
        let sub = dir.join(label);
        std::fs::create_dir_all(&sub).unwrap();
        write_run_folder(&sub, &sc);
        runs.push((label.to_string(), sub));
    }
    let files = report::write_compare_report(&dir, &runs).expect("compare report");
    let r = browser::run(&dir, "profile-dom", &browser::file_url(&files.html, "selftest"), &["--virtual-time-budget=5000", "--dump-dom"]);
    let verdict = browser::selftest_verdict(&r.stdout).unwrap_or_else(|| panic!("no self-test verdict; chromium's log:\n{}", r.stderr));
    println!("{verdict}");
    assert!(verdict.starts_with("SELFTEST PASS") && verdict.ends_with("errors: none"), "{verdict}");
    assert!(browser::console_lines(&r.stderr).is_empty(), "{}", r.stderr);
}
