//! Every way a URDF can be unfit for a model is an error naming the file,
//! the element (with its line) and what was expected; none panics. And what
//! the loader must ignore or leave out, it does.

use dualarm_spatial::{Model, UrdfError, UrdfOptions};

const INERTIAL: &str = r#"<inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#;

/// base -> a (revolute j1) -> b (revolute j2) -> hand (fixed) -> finger (prismatic, mimic),
/// with `extra` spliced in before `</robot>`.
fn robot(extra: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<robot name="two">
  <link name="base"/>
  <link name="a">{INERTIAL}</link>
  <link name="b">{INERTIAL}</link>
  <link name="hand">{INERTIAL}</link>
  <link name="finger">{INERTIAL}</link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="2"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.3 0 0" rpy="0 1.5707963 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="2"/></joint>
  <joint name="hand_joint" type="fixed"><parent link="b"/><child link="hand"/><origin xyz="0.2 0 0"/></joint>
  <joint name="finger_joint" type="prismatic"><parent link="hand"/><child link="finger"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="10" velocity="0.1"/><mimic joint="j2"/></joint>
{extra}
</robot>"#
    )
}

fn load(text: &str, base: Option<&str>, tip: Option<&str>) -> Result<Model, UrdfError> {
    Model::from_urdf_str(text, "bad.urdf", &UrdfOptions::chain(base, tip))
}

/// The error of `text`, checked to name the file, `element` and `expected`.
fn error(text: &str, base: Option<&str>, tip: Option<&str>, element: &str, expected: &str) {
    let e = load(text, base, tip).expect_err("this URDF must be refused");
    let line = e.to_string();
    assert!(line.starts_with("bad.urdf: "), "{line}");
    assert!(e.element.contains(element), "the element should name {element}: {line}");
    assert!(e.message.contains(expected), "the message should say {expected:?}: {line}");
    assert!(!line.contains('\n'), "one line: {line}");
}

#[test]
fn the_template_loads_and_stops_before_the_fingers() {
    let m = load(&robot(""), None, None).unwrap();
    let names: Vec<&str> = m.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["j1", "j2"]);
    assert_eq!(m.frames()[m.tip_frame()].name, "hand");
    // the hand is merged into b, the finger (past a moving joint) is not part of the model
    assert!((m.joints()[1].inertia.mass - 2.0).abs() < 1e-15);
    assert!(m.frame_id("finger").is_none());
}

#[test]
fn missing_inertial_on_a_moving_body() {
    let t = robot("").replace(&format!("<link name=\"b\">{INERTIAL}</link>"), "<link name=\"b\"/>");
    error(&t, None, Some("b"), "<link name=\"b\"> (line 5)", "no <inertial>");
}

#[test]
fn zero_mass_on_a_moving_body() {
    let t = robot("")
        .replace(&format!("<link name=\"a\">{INERTIAL}</link>"), &format!("<link name=\"a\">{}</link>", INERTIAL.replace("value=\"1\"", "value=\"0\"")));
    error(&t, None, Some("b"), "<link name=\"a\">", "positive mass");
}

#[test]
fn negative_mass() {
    let t = robot("")
        .replace(&format!("<link name=\"a\">{INERTIAL}</link>"), &format!("<link name=\"a\">{}</link>", INERTIAL.replace("value=\"1\"", "value=\"-1\"")));
    error(&t, None, Some("b"), "<link name=\"a\"> (line 4) > <inertial> (line 4) > <mass>", "mass >= 0");
}

#[test]
fn a_closed_loop() {
    let t = robot(r#"<joint name="loop" type="fixed"><parent link="base"/><child link="b"/></joint>"#);
    error(&t, None, Some("b"), "<joint name=\"loop\">", "closed loop");
}

#[test]
fn a_cycle_without_a_root() {
    let t = robot(r#"<joint name="back" type="fixed"><parent link="finger"/><child link="base"/></joint>"#);
    error(&t, None, None, "<robot name=\"two\">", "loop");
}

#[test]
fn an_unknown_joint_type() {
    let t = robot("").replace("name=\"j2\" type=\"revolute\"", "name=\"j2\" type=\"ball\"");
    error(&t, None, None, "<joint name=\"j2\"> (line 9)", "unknown joint type \"ball\"");
}

#[test]
fn a_floating_joint_on_the_chain() {
    let t = robot("").replace("name=\"j2\" type=\"revolute\"", "name=\"j2\" type=\"floating\"");
    error(&t, None, Some("b"), "<joint name=\"j2\">", "floating or planar");
}

#[test]
fn a_mimic_joint_on_the_chain() {
    error(&robot(""), None, Some("finger"), "<joint name=\"finger_joint\"> (line 11)", "<mimic>");
}

#[test]
fn a_tip_link_not_on_a_chain_from_the_base() {
    let t = robot(
        &(r#"<link name="side">"#.to_owned() + INERTIAL + r#"</link><joint name="js" type="continuous"><parent link="base"/><child link="side"/></joint>"#),
    );
    // the tip is in another branch than the base
    error(&t, Some("a"), Some("side"), "<link name=\"side\">", "not below the base link \"a\"");
    // two branches leave the base: the tip must be chosen
    error(&t, None, None, "<link name=\"base\">", "several moving branches");
}

#[test]
fn an_unknown_tip_or_base() {
    error(&robot(""), None, Some("nowhere"), "<robot name=\"two\">", "no link named \"nowhere\" (the tip link");
    error(&robot(""), Some("nowhere"), None, "<robot name=\"two\">", "no link named \"nowhere\" (the base link");
}

#[test]
fn no_moving_joint_between_base_and_tip() {
    error(&robot(""), Some("b"), Some("hand"), "<link name=\"hand\">", "no moving joint");
}

#[test]
fn bad_numbers() {
    let t = robot("").replace("<origin xyz=\"0.3 0 0\" rpy", "<origin xyz=\"0.3 0\" rpy");
    error(&t, None, None, "<joint name=\"j2\"> (line 9) > <origin> (line 9)", "three numbers");
    let t = robot("").replace("<origin xyz=\"0.3 0 0\" rpy", "<origin xyz=\"0.3 nan 0\" rpy");
    error(&t, None, None, "<origin>", "`nan` is not a finite number");
    let t = robot("").replace("effort=\"10\" velocity=\"2\"/></joint>\n  <joint name=\"j2\"", "effort=\"lots\" velocity=\"2\"/></joint>\n  <joint name=\"j2\"");
    error(&t, None, None, "<joint name=\"j1\"> (line 8) > <limit>", "effort=\"lots\": expected a finite number");
    let t = robot("")
        .replace(&format!("<link name=\"a\">{INERTIAL}</link>"), &format!("<link name=\"a\">{}</link>", INERTIAL.replace("izz=\"0.01\"", "izz=\"x\"")));
    error(&t, None, None, "<inertia>", "izz=\"x\"");
    let t = robot("").replace(
        "lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/></joint>\n  <joint name=\"j2\"",
        "lower=\"1\" upper=\"-1\" effort=\"10\" velocity=\"2\"/></joint>\n  <joint name=\"j2\"",
    );
    error(&t, None, None, "<limit>", "lower <= upper");
    let t = robot("").replace(
        "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/></joint>\n  <joint name=\"hand",
        "<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/></joint>\n  <joint name=\"hand",
    );
    error(&t, None, None, "<axis>", "non-zero axis");
}

#[test]
fn structural_mistakes() {
    let t = robot("").replace("<child link=\"b\"/>", "<child link=\"bee\"/>");
    error(&t, None, None, "<joint name=\"j2\">", "child link \"bee\" is not defined");
    let t = robot("").replace("<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/></joint>\n  <joint name=\"j2\"", "</joint>\n  <joint name=\"j2\"");
    error(&t, None, None, "<joint name=\"j1\">", "needs <limit");
    let t = robot(r#"<link name="a"/>"#);
    error(&t, None, None, "<link name=\"a\">", "a second link of this name");
    error("<robot name=\"x\"><link name=\"a\"></robot>", None, None, "the document", "not well-formed XML");
    error("<model/>", None, None, "<model>", "expected the root element <robot>");
    let e = Model::from_urdf_file("/nonexistent/robot.urdf", &UrdfOptions::default()).unwrap_err();
    assert_eq!(e.file, "/nonexistent/robot.urdf");
    assert!(e.message.contains("cannot be read"), "{e}");
}

#[test]
fn ros2_control_gazebo_transmission_and_meshes_are_ignored() {
    let extra = r#"
  <ros2_control name="sys" type="system"><hardware><plugin>x/y</plugin></hardware><joint name="j1"><command_interface name="effort"/></joint></ros2_control>
  <transmission name="t1"><type>transmission_interface/SimpleTransmission</type><joint name="j1"><hardwareInterface>EffortJointInterface</hardwareInterface></joint></transmission>
  <gazebo reference="a"><material>Gazebo/Grey</material></gazebo>
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>"#;
    let t = robot(extra)
        .replace("<link name=\"base\"/>", "<link name=\"base\"><visual><geometry><mesh filename=\"package://nowhere/base.dae\"/></geometry></visual></link>");
    let with = load(&t, None, None).unwrap();
    let without = load(&robot(""), None, None).unwrap();
    assert_eq!(with, without);
}
