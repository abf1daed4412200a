//! The loader on every URDF of example-robot-data 6.0.0: each gives a model
//! or an error naming its file, never a panic; and the chains the docs and
//! the CLI use are cut as documented (docs/spatial.md#how-a-sub-chain-is-cut).

mod support;

use std::path::{Path, PathBuf};

use dualarm_spatial::{Model, UrdfOptions};

fn urdfs(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            urdfs(&p, out);
        } else if p.extension().is_some_and(|e| e == "urdf") {
            out.push(p);
        }
    }
}

#[test]
fn every_description_loads_or_is_refused_with_its_file_named() {
    let mut files = Vec::new();
    urdfs(&support::robots(), &mut files);
    assert!(files.len() >= 60, "example-robot-data 6.0.0 has 69 URDFs; found {}", files.len());
    let (mut ok, mut refused) = (0, 0);
    for f in &files {
        match std::panic::catch_unwind(|| Model::from_urdf_file(f, &UrdfOptions::default())) {
            Ok(Ok(m)) => {
                ok += 1;
                assert!(m.nv() >= 1);
            }
            Ok(Err(e)) => {
                refused += 1;
                assert_eq!(e.file, f.display().to_string());
                assert!(!e.to_string().contains('\n'));
            }
            Err(_) => panic!("the loader panicked on {}", f.display()),
        }
    }
    println!("{} URDFs: {ok} give a model with the default chain, {refused} ask for a base or tip or are refused", files.len());
}

#[test]
fn panda_default_chain_ends_at_the_hand_before_the_fingers() {
    let m = Model::from_urdf_file(support::robot("panda_description/urdf/panda.urdf"), &UrdfOptions::default()).unwrap();
    assert_eq!(m.nv(), 7);
    assert_eq!(m.frames()[m.tip_frame()].name, "panda_hand");
    assert!(m.frame_id("panda_hand_tcp").is_some(), "a frame fixed to the hand is kept");
    assert!(m.frame_id("panda_leftfinger").is_none(), "fingers past the tip are not part of the model");
    // a chain into the mimicking finger is refused, into the other finger it is a chain of 8
    let e = Model::from_urdf_file(support::robot("panda_description/urdf/panda.urdf"), &UrdfOptions::chain(None, Some("panda_rightfinger"))).unwrap_err();
    assert!(e.element.contains("panda_finger_joint2") && e.message.contains("<mimic>"), "{e}");
    let m = Model::from_urdf_file(support::robot("panda_description/urdf/panda.urdf"), &UrdfOptions::chain(None, Some("panda_leftfinger"))).unwrap();
    assert_eq!(m.nv(), 8);
}

#[test]
fn baxter_asks_which_arm_and_cuts_one() {
    let path = support::robot("baxter_description/urdf/baxter.urdf");
    let e = Model::from_urdf_file(&path, &UrdfOptions::default()).unwrap_err();
    assert!(e.element.contains("<link name=\"torso\">") && e.message.contains("several moving branches"), "{e}");
    let right = Model::from_urdf_file(&path, &UrdfOptions::chain(Some("torso"), Some("right_hand_link"))).unwrap();
    let names: Vec<&str> = right.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["right_s0", "right_s1", "right_e0", "right_e1", "right_w0", "right_w1", "right_w2"]);
    assert!(right.frames().iter().all(|f| !f.name.starts_with("left_upper") && f.name != "head"), "the other arm and the head are not part of it");
}
