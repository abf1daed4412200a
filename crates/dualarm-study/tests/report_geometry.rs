//! The drawings' geometry, checked on real runs: for every figure kind the
//! legends lie outside every plot area and cover no plotted point, and every
//! axis has distinct tick labels in one format; drawing a figure puts its plot
//! areas where the layout says (plotters is checked against the layout).

use std::path::{Path, PathBuf};

use dualarm_report::data::RunData;
use dualarm_report::figures::{compare_figures, run_figures};
use dualarm_report::plot::layout::{layout, Rect};
use dualarm_report::plot::{render, Figure};

/// Runs the built-in scenario with `sets` into a fresh folder under the target dir.
fn run(name: &str, sets: &[&str]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dualarm-geometry-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let scenario = dualarm_io::scenario::load(None, &sets).expect("scenario");
    let ex = dualarm_study::prepare(&scenario).expect("prepare").experiment;
    dualarm_study::run::run_into(ex, &dir, dualarm_study::run::RunOptions::default()).expect("run");
    dir
}

/// Checks one figure: legends vs plot areas and points, ticks; then draws it.
pub fn check_figure(fig: &Figure, out: &Path) {
    let l = layout(fig);
    let bounds = Rect { x0: 0, y0: 0, x1: l.width as i32, y1: l.height as i32 };
    let legends: Vec<Rect> = l.legend.iter().map(|g| g.rect).chain(l.panels.iter().filter_map(|p| p.legend.as_ref().map(|g| g.rect))).collect();
    let labelled = fig.panels.iter().map(|p| p.series.iter().filter(|s| !s.label.is_empty()).count()).max().unwrap_or(0);
    if labelled >= 2 || !fig.marks.is_empty() {
        assert!(!legends.is_empty(), "{}: a panel of {labelled} labelled series but no legend", fig.stem);
    }
    for (p, pl) in fig.panels.iter().zip(&l.panels) {
        assert!(
            pl.plot.x0 >= 0 && pl.plot.y0 >= 0 && pl.plot.x1 <= bounds.x1 && pl.plot.y1 <= bounds.y1,
            "{}: plot area {:?} outside the figure",
            fig.stem,
            pl.plot
        );
        for g in &legends {
            assert!(!g.overlaps(&pl.plot), "{}: legend {g:?} overlaps the plot area {:?} of `{}`", fig.stem, pl.plot, p.y_label);
        }
        for s in &p.series {
            for (&x, &y) in s.t.iter().zip(&s.y) {
                if !(x.is_finite() && y.is_finite()) {
                    continue;
                }
                assert!(
                    (pl.x.lo..=pl.x.hi).contains(&x) && (pl.y.lo..=pl.y.hi).contains(&y),
                    "{}: point ({x}, {y}) outside the axes of `{}`",
                    fig.stem,
                    p.y_label
                );
                let px = pl.px(x, y);
                assert!(pl.plot.contains(px), "{}: point ({x}, {y}) drawn at {px:?} outside {:?}", fig.stem, pl.plot);
                for g in &legends {
                    assert!(!g.contains(px), "{}: legend {g:?} covers the point ({x}, {y}) at {px:?} of `{}`", fig.stem, p.y_label);
                }
            }
        }
        for (axis, name) in [(&pl.x, "x"), (&pl.y, "y")] {
            let t = &axis.ticks;
            assert!(t.labels.len() >= 2, "{} `{}` {name}: {t:?}", fig.stem, p.y_label);
            let mut sorted = t.labels.clone();
            sorted.sort();
            sorted.dedup();
            assert_eq!(sorted.len(), t.labels.len(), "{} `{}` {name}: repeated tick labels {:?}", fig.stem, p.y_label, t.labels);
            for lab in &t.labels {
                let decimals = lab.split_once('.').map_or(0, |(_, f)| f.len());
                assert_eq!(decimals, t.decimals, "{} `{}` {name}: `{lab}` not in the axis' format {:?}", fig.stem, p.y_label, t.labels);
                assert!(!lab.contains('e') && lab.parse::<f64>().is_ok(), "{}: tick `{lab}`", fig.stem);
            }
        }
    }
    render(fig, out).unwrap_or_else(|e| panic!("{}: {e}", fig.stem));
}

#[test]
fn run_and_compare_figures_keep_legends_off_the_data() {
    let rigid = run("rigid", &["sim.duration=2.5"]);
    let dropped = run("dropped", &["plant.kind=friction", "sim.dt=1e-4", "sim.duration=0.05"]);
    let w0 = run("w0", &["sim.duration=2.5", "controller.rbf.w0=0"]);
    let (a, b, c) = (RunData::load(&rigid).unwrap(), RunData::load(&dropped).unwrap(), RunData::load(&w0).unwrap());
    let out = rigid.join("check");
    std::fs::create_dir_all(&out).unwrap();
    let figs_a = run_figures(&a);
    assert!(figs_a.iter().any(|f| f.stem == "fig4_x" && f.panels.len() == 3), "the tracking figures have a panel after the path");
    let figs_b = run_figures(&b);
    assert!(figs_b.iter().all(|f| f.marks.len() == 1), "every time plot of a dropped run marks the drop");
    let slip = figs_b.iter().find(|f| f.stem == "grasp_motion").expect("grasp_motion of the friction plant");
    let td = dualarm_report::figures::drop_time(&b).expect("dropped");
    for s in slip.panels.iter().flat_map(|p| &p.series) {
        assert!(s.t.iter().zip(&s.y).all(|(t, y)| *t < td || y.is_nan()), "slip/gap samples after the drop are masked");
    }
    let mut figs = figs_a;
    figs.extend(figs_b);
    figs.extend(compare_figures(&[("w0=6".into(), a.clone()), ("w0=0".into(), c), ("plant=friction".into(), b)]));
    figs.extend(run_figures(&a.window(2.1, 2.5)));
    for f in &figs {
        check_figure(f, &out);
    }
}

#[test]
fn a_value_keeps_its_colour_in_every_compare() {
    use dualarm_report::figures::variant_colors;
    let one = variant_colors(&["kind=paper", "kind=eq14", "kind=computed-torque"]);
    let two = variant_colors(&["kind=computed-torque", "kind=paper"]);
    assert_eq!(one[0], two[1]);
    assert_eq!(one[2], two[0]);
    // the variants of one compare never share a colour
    let many: Vec<String> = (0..10).map(|k| format!("w0={k}")).collect();
    let refs: Vec<&str> = many.iter().map(String::as_str).collect();
    let mut c = variant_colors(&refs);
    c.sort();
    c.dedup();
    assert_eq!(c.len(), 10);
}

#[test]
fn sweep_figures_keep_legends_off_the_data() {
    use dualarm_report::sweep::data::SweepData;
    let dir = std::env::temp_dir().join(format!("dualarm-geometry-{}-sweep", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let spec = dualarm_study::sweep::SweepSpec {
        source: dualarm_study::source::ScenarioSource::builtin(&["sim.dt=1e-4".into(), "sim.duration=0.012".into()]),
        grid: vec!["plant.kind=rigid,friction".into()],
        random: vec!["model.deviation=uniform(0,0.5)".into()],
        samples: 4,
        seed: 5,
        shard: None,
    };
    let prepared = dualarm_study::sweep::prepare_sweep(&spec).expect("sweep arguments");
    dualarm_study::sweep::open_sweep(prepared, &dir, Some(2)).expect("sweep folder").run(false, &|_, _| true).expect("sweep");
    let d = SweepData::load(&dir).unwrap();
    assert!(d.rows.iter().any(|r| r.status == "dropped"), "the friction cell drops the object");
    let mut figs = dualarm_report::sweep::figures::scatters(&d);
    assert!(figs[0].panels[0].series.iter().any(|s| s.label.starts_with("dropped (")), "dropped runs are drawn and counted");
    figs.push(dualarm_report::sweep::figures::histograms(&d));
    for f in &figs {
        check_figure(f, &dir);
    }
}
