//! `profile ALGORITHM CALLS`: runs one algorithm on the Panda CALLS times,
//! for a profiler (`valgrind --tool=callgrind`: instructions per call do not
//! depend on the machine's load, unlike the criterion times of benches/panda.rs).
//! Needs DUALARM_ROBOTS (example-robot-data's robots folder).
use dualarm_spatial::*;
use std::hint::black_box;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (Some(algo), Some(calls)) = (args.first(), args.get(1).and_then(|c| c.parse::<usize>().ok())) else {
        eprintln!("usage: profile rnea|crba|aba|jacobian|regressor|fk CALLS (with DUALARM_ROBOTS set)");
        std::process::exit(2);
    };
    let Some(robots) = std::env::var_os("DUALARM_ROBOTS") else {
        eprintln!("set DUALARM_ROBOTS to example-robot-data's robots folder");
        std::process::exit(2);
    };
    let path = std::path::Path::new(&robots).join("panda_description/urdf/panda.urdf");
    let model = match Model::from_urdf_file(&path, &UrdfOptions::chain(Some("panda_link0"), Some("panda_hand"))) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    let mut data = Data::new(&model);
    let n = model.nv();
    let q: Vec<f64> = (0..n).map(|i| 0.3 * (i as f64 + 1.0).sin()).collect();
    let v: Vec<f64> = (0..n).map(|i| 0.4 * (0.23 * (i + 1) as f64).cos()).collect();
    let a: Vec<f64> = (0..n).map(|i| 0.3 * (0.41 * (i + 1) as f64).sin()).collect();
    let tip = model.tip_frame();
    let mut sum = 0.0;
    for _ in 0..calls {
        sum += match algo.as_str() {
            "rnea" => rnea(&model, &mut data, black_box(&q), &v, &a)[0],
            "crba" => crba(&model, &mut data, black_box(&q))[(0, 0)],
            "aba" => aba(&model, &mut data, black_box(&q), &v, &a)[0],
            "jacobian" => frame_jacobian(&model, &mut data, black_box(&q), tip, Reference::LocalWorldAligned)[(0, 0)],
            "regressor" => joint_torque_regressor(&model, &mut data, black_box(&q), &v, &a)[(0, 0)],
            "fk" => {
                forward_kinematics(&model, &mut data, black_box(&q));
                data.placements[n - 1].translation.x
            }
            other => {
                eprintln!("unknown algorithm {other}");
                std::process::exit(2);
            }
        };
    }
    println!("{sum}");
}
