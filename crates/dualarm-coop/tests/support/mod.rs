//! The reference pair the tests share: two Pandas of PyPI
//! `example-robot-data` 1 m apart holding a 2 kg box
//! (docs/spatial-cooperation.md#the-reference-pair). A test that does not
//! find the robot descriptions fails with one line saying what to install.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

use dualarm_coop::pair::{panda_pair, start_state, PANDA_LEVEL_SEED};
use dualarm_coop::so3;
use dualarm_coop::{ClosedChain, CoopModel, SpatialQuintic};
use dualarm_spatial::Se3;
use nalgebra::Vector3;

const INSTALL: &str = "the cooperative tests need example-robot-data: run scripts/setup/30-python.sh (scripts/test.sh does; \
     it installs example-robot-data==6.0.0 into target/py-venv), or set DUALARM_PYTHON_VENV to a venv that has it \
     or DUALARM_ROBOTS to its robots folder";

/// example-robot-data's `robots` folder: `$DUALARM_ROBOTS`, else that of the
/// venv `$DUALARM_PYTHON_VENV` (default target/py-venv, as dualarm-spatial's tests).
pub fn robots() -> PathBuf {
    if let Some(r) = std::env::var_os("DUALARM_ROBOTS") {
        let r = PathBuf::from(r);
        assert!(r.is_dir(), "DUALARM_ROBOTS = {} is not a folder; {INSTALL}", r.display());
        return r;
    }
    let venv = match std::env::var_os("DUALARM_PYTHON_VENV") {
        Some(v) => PathBuf::from(v),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/py-venv"),
    };
    let python = venv.join("bin/python");
    assert!(python.is_file(), "no Python at {}: {INSTALL}", python.display());
    let out = Command::new(&python)
        .args(["-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"])
        .output()
        .unwrap_or_else(|e| panic!("cannot run the venv's Python: {e}; {INSTALL}"));
    let r = Path::new(String::from_utf8_lossy(&out.stdout).trim()).join("cmeel.prefix/share/example-robot-data/robots");
    assert!(r.is_dir(), "example-robot-data not found at {}: {INSTALL}", r.display());
    r
}

/// The Panda URDF.
pub fn panda_urdf() -> PathBuf {
    robots().join("panda_description/urdf/panda.urdf")
}

/// Box size, m: 10 cm between the grasps, 20 × 20 cm across.
pub const SIZE: [f64; 3] = [0.1, 0.2, 0.2];
/// Each finger locked at 2 cm from the hand's centre line.
pub const OPENING: f64 = 0.02;

/// The reference pair's model (2 kg box).
pub fn model() -> CoopModel {
    panda_pair(&panda_urdf(), 1.0, OPENING, 2.0, SIZE).unwrap()
}

/// The start pose of the box: 0.5 m above the floor midway.
pub fn start_pose() -> Se3 {
    Se3::new(so3::exp(&Vector3::zeros()), Vector3::new(0.5, 0.0, 0.5))
}

/// The reference move: 10 cm sideways, 10 cm up, turned 0.2 rad about the
/// grasp line and 0.15 rad about the vertical, in `duration` s.
pub fn path(duration: f64) -> SpatialQuintic {
    let end = Se3::new(so3::exp(&Vector3::new(0.2, 0.0, 0.15)), Vector3::new(0.5, 0.1, 0.6));
    SpatialQuintic::new(start_pose(), end, duration).unwrap()
}

/// The state at rest holding the box at the start pose.
pub fn start(model: &CoopModel) -> Vec<f64> {
    start_state(model, &start_pose(), [&PANDA_LEVEL_SEED, &PANDA_LEVEL_SEED]).unwrap()
}

/// The closed chain of the model and its start state.
pub fn chain() -> (CoopModel, ClosedChain, Vec<f64>) {
    let m = model();
    let c = ClosedChain::new(&m).unwrap();
    let x = start(&m);
    (m, c, x)
}

/// The redundant arms' posture: the start state's joint angles of each arm.
pub fn posture(x: &[f64]) -> [Vec<f64>; 2] {
    [x[..7].to_vec(), x[7..14].to_vec()]
}
