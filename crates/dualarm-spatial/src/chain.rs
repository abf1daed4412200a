//! A model from a URDF: the sub-chain from a base link to a tip link
//! (docs/spatial.md#how-a-sub-chain-is-cut).
//!
//! The moving joints on the path base → tip are the model's joints; fixed
//! joints on it fold into the next joint's placement. Every link attached to
//! a body of the chain through fixed joints only (a flange, a hand, a
//! sensor) is merged into that body's inertia and kept as a frame, as
//! Pinocchio does; links fixed to the base are frames of the base. Moving
//! joints that leave the path (the other arm, a head, fingers past the tip)
//! and everything beyond them are not part of the model.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::Vector3;

use crate::inertia::Inertia;
use crate::model::{Frame, JointKind, JointSpec, Limits, Model};
use crate::se3::Se3;
use crate::urdf::{parse, RawKind, RawRobot, UrdfError};

/// Which part of a URDF becomes the model, and where it stands.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfOptions {
    /// The base link; `None`: the URDF's root link.
    pub base: Option<String>,
    /// The tip link; `None`: follow the moving joints from the base while
    /// there is one way on, and stop where there is none or several (a
    /// `<mimic>` joint is no way on).
    pub tip: Option<String>,
    /// Gravity in the world frame, m/s²; default `(0, 0, −9.81)`.
    pub gravity: Vector3<f64>,
    /// The base link's placement in the world frame; default identity.
    pub base_placement: Se3,
    /// Moving joints held at a fixed position (rad or m), by name: each is
    /// treated as a fixed joint at that position, so what it carries (a
    /// gripper's fingers) joins the body it hangs from. Default none.
    pub locked: Vec<(String, f64)>,
}

impl Default for UrdfOptions {
    fn default() -> Self {
        Self { base: None, tip: None, gravity: Vector3::new(0.0, 0.0, -9.81), base_placement: Se3::identity(), locked: Vec::new() }
    }
}

impl UrdfOptions {
    /// The chain from `base` to `tip` (either `None` for the default).
    pub fn chain(base: Option<&str>, tip: Option<&str>) -> Self {
        Self { base: base.map(str::to_string), tip: tip.map(str::to_string), ..Self::default() }
    }

    /// The same options with joint `name` locked at `value` (rad or m).
    pub fn lock(mut self, name: &str, value: f64) -> Self {
        self.locked.push((name.to_string(), value));
        self
    }
}

impl Model {
    /// The model of the chain `options.base → options.tip` of the URDF at `path`.
    pub fn from_urdf_file(path: impl AsRef<Path>, options: &UrdfOptions) -> Result<Model, UrdfError> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let text =
            std::fs::read_to_string(path).map_err(|e| UrdfError { file: file.clone(), element: "the file".into(), message: format!("cannot be read: {e}") })?;
        Model::from_urdf_str(&text, &file, options)
    }

    /// The same from URDF text; `file` names it in errors.
    pub fn from_urdf_str(text: &str, file: &str, options: &UrdfOptions) -> Result<Model, UrdfError> {
        let robot = parse(text, file)?;
        build(&robot, file, options)
    }
}

struct Tree<'a> {
    robot: &'a RawRobot,
    file: &'a str,
    link_index: HashMap<&'a str, usize>,
    /// The joint whose child each link is.
    parent_joint: Vec<Option<usize>>,
    /// The joints leaving each link.
    child_joints: Vec<Vec<usize>>,
}

impl<'a> Tree<'a> {
    fn new(robot: &'a RawRobot, file: &'a str) -> Result<Self, UrdfError> {
        let err = |element: &str, message: String| UrdfError { file: file.to_string(), element: element.to_string(), message };
        let link_index: HashMap<&str, usize> = robot.links.iter().enumerate().map(|(i, l)| (l.name.as_str(), i)).collect();
        let mut parent_joint = vec![None; robot.links.len()];
        let mut child_joints = vec![Vec::new(); robot.links.len()];
        for (j, joint) in robot.joints.iter().enumerate() {
            let p = *link_index
                .get(joint.parent.as_str())
                .ok_or_else(|| err(&joint.element, format!("parent link \"{}\" is not defined by any <link>", joint.parent)))?;
            let c = *link_index
                .get(joint.child.as_str())
                .ok_or_else(|| err(&joint.element, format!("child link \"{}\" is not defined by any <link>", joint.child)))?;
            if let Some(prev) = parent_joint[c] {
                let prev: &crate::urdf::RawJoint = &robot.joints[prev];
                return Err(err(
                    &joint.element,
                    format!("link \"{}\" is already the child of {}: a closed loop (URDF describes trees)", joint.child, prev.element),
                ));
            }
            parent_joint[c] = Some(j);
            child_joints[p].push(j);
        }
        let roots: Vec<usize> = (0..robot.links.len()).filter(|&l| parent_joint[l].is_none()).collect();
        let robot_el = format!("<robot name=\"{}\">", robot.name);
        match roots.len() {
            1 => {}
            0 => return Err(err(&robot_el, "every link is the child of a joint: the joints form a loop (expected a tree with one root link)".into())),
            _ => {
                let names: Vec<&str> = roots.iter().map(|&l| robot.links[l].name.as_str()).collect();
                return Err(err(&robot_el, format!("several root links ({}): expected one tree", names.join(", "))));
            }
        }
        Ok(Tree { robot, file, link_index, parent_joint, child_joints })
    }

    fn err(&self, element: &str, message: String) -> UrdfError {
        UrdfError { file: self.file.to_string(), element: element.to_string(), message }
    }

    fn link(&self, name: &str, role: &str) -> Result<usize, UrdfError> {
        self.link_index
            .get(name)
            .copied()
            .ok_or_else(|| self.err(&format!("<robot name=\"{}\">", self.robot.name), format!("no link named \"{name}\" (the {role} link asked for)")))
    }

    fn root(&self) -> usize {
        (0..self.robot.links.len()).find(|&l| self.parent_joint[l].is_none()).unwrap_or(0)
    }

    /// Whether joint `j` or anything below it moves.
    fn moves_below(&self, j: usize, depth: usize) -> bool {
        let joint = &self.robot.joints[j];
        if joint.kind != RawKind::Fixed {
            return true;
        }
        if depth > self.robot.joints.len() {
            return false;
        }
        let c = self.link_index[joint.child.as_str()];
        self.child_joints[c].iter().any(|&k| self.moves_below(k, depth + 1))
    }

    /// The default tip: down the only way on that has moving joints.
    fn default_tip(&self, base: usize) -> Result<usize, UrdfError> {
        let mut link = base;
        let mut moved = false;
        for _ in 0..=self.robot.joints.len() {
            let ways: Vec<usize> = self.child_joints[link].iter().copied().filter(|&j| self.moves_below(j, 0)).collect();
            match ways.len() {
                0 => return Ok(link),
                1 => {
                    let joint = &self.robot.joints[ways[0]];
                    if joint.mimic && joint.kind != RawKind::Fixed {
                        return Ok(link);
                    }
                    moved |= joint.kind != RawKind::Fixed;
                    link = self.link_index[joint.child.as_str()];
                }
                _ => {
                    if !moved {
                        let names: Vec<&str> = ways.iter().map(|&j| self.robot.joints[j].name.as_str()).collect();
                        return Err(self.err(
                            &self.robot.links[link].element,
                            format!(
                                "several moving branches leave this link before any moving joint (through joints {}): choose the tip link",
                                names.join(", ")
                            ),
                        ));
                    }
                    return Ok(link);
                }
            }
        }
        Err(self.err(&self.robot.links[base].element, "the joints below this link form a loop".into()))
    }

    /// The joints from `base` down to `tip`, in order.
    fn path(&self, base: usize, tip: usize) -> Result<Vec<usize>, UrdfError> {
        let mut path = Vec::new();
        let mut link = tip;
        while link != base {
            let Some(j) = self.parent_joint[link] else {
                return Err(self.err(
                    &self.robot.links[tip].element,
                    format!(
                        "the tip link is not below the base link \"{}\": expected a link reached from the base through joints",
                        self.robot.links[base].name
                    ),
                ));
            };
            if path.len() > self.robot.joints.len() {
                return Err(self.err(&self.robot.links[tip].element, "the joints above this link form a loop".into()));
            }
            path.push(j);
            link = self.link_index[self.robot.joints[j].parent.as_str()];
        }
        path.reverse();
        Ok(path)
    }

    /// The inertia of `link` in its own frame (zero without `<inertial>`).
    fn link_inertia(&self, link: usize) -> Inertia {
        match &self.robot.links[link].inertial {
            None => Inertia::zero(),
            Some(i) => {
                let r = &i.origin.rotation;
                Inertia::from_com(i.mass, i.origin.translation, r * i.inertia * r.transpose())
            }
        }
    }

    /// Links attached to `anchor` through fixed joints only, with their
    /// placements in the anchor's frame (the anchor excluded).
    fn fixed_attached(&self, anchor: usize) -> Vec<(usize, Se3)> {
        let mut out = Vec::new();
        let mut stack = vec![(anchor, Se3::identity())];
        while let Some((link, t)) = stack.pop() {
            if out.len() > self.robot.links.len() {
                break;
            }
            for &j in self.child_joints[link].iter().rev() {
                let joint = &self.robot.joints[j];
                if joint.kind == RawKind::Fixed {
                    let c = self.link_index[joint.child.as_str()];
                    let tc = t.compose(&joint.origin);
                    out.push((c, tc));
                    stack.push((c, tc));
                }
            }
        }
        out
    }
}

/// `robot` with each joint of `locked` turned into a fixed joint at its
/// position: `origin · exp(S q)` (the position checked against its limits).
fn lock_joints(robot: &RawRobot, file: &str, locked: &[(String, f64)]) -> Result<RawRobot, UrdfError> {
    let mut out = robot.clone();
    for (name, value) in locked {
        let robot_el = format!("<robot name=\"{}\">", robot.name);
        let err = |element: &str, message: String| UrdfError { file: file.to_string(), element: element.to_string(), message };
        let Some(joint) = out.joints.iter_mut().find(|j| &j.name == name) else {
            return Err(err(&robot_el, format!("no joint named \"{name}\" (a joint asked to be locked)")));
        };
        let axis = joint.axis.try_normalize(0.0).unwrap_or(joint.axis);
        let motion = match joint.kind {
            RawKind::Revolute | RawKind::Continuous => {
                let (s, c) = value.sin_cos();
                let k = crate::se3::skew(&axis);
                Se3::new(nalgebra::Matrix3::identity() + k * s + k * k * (1.0 - c), Vector3::zeros())
            }
            RawKind::Prismatic => Se3::from_translation(axis * *value),
            _ => {
                return Err(err(
                    &joint.element,
                    format!("cannot be locked: it is a {:?} joint (expected revolute, continuous or prismatic)", joint.kind).to_lowercase(),
                ))
            }
        };
        if let (Some(l), false) = (&joint.limit, joint.kind == RawKind::Continuous) {
            if !(value.is_finite() && *value >= l.lower && *value <= l.upper) {
                return Err(err(&joint.element, format!("locked at {value}: expected a position within its limits [{}, {}]", l.lower, l.upper)));
            }
        } else if !value.is_finite() {
            return Err(err(&joint.element, format!("locked at {value}: expected a finite position")));
        }
        joint.origin = joint.origin.compose(&motion);
        joint.kind = RawKind::Fixed;
        joint.mimic = false;
    }
    Ok(out)
}

fn build(robot: &RawRobot, file: &str, options: &UrdfOptions) -> Result<Model, UrdfError> {
    let locked;
    let robot = if options.locked.is_empty() {
        robot
    } else {
        locked = lock_joints(robot, file, &options.locked)?;
        &locked
    };
    let tree = Tree::new(robot, file)?;
    let base = match &options.base {
        Some(b) => tree.link(b, "base")?,
        None => tree.root(),
    };
    let tip = match &options.tip {
        Some(t) => tree.link(t, "tip")?,
        None => tree.default_tip(base)?,
    };
    let path = tree.path(base, tip)?;
    let mut joints = Vec::new();
    let mut frames = Vec::new();
    let mut carry = Se3::identity();
    for &j in &path {
        let joint = &robot.joints[j];
        let kind = match joint.kind {
            RawKind::Fixed => {
                carry = carry.compose(&joint.origin);
                continue;
            }
            RawKind::Revolute => JointKind::Revolute,
            RawKind::Continuous => JointKind::Continuous,
            RawKind::Prismatic => JointKind::Prismatic,
            RawKind::Floating | RawKind::Planar => {
                return Err(
                    tree.err(&joint.element, "a floating or planar joint on the chain: expected revolute, continuous, prismatic or fixed joints".into())
                );
            }
        };
        if joint.mimic {
            return Err(tree.err(
                &joint.element,
                "a <mimic> joint on the chain base -> tip: expected independent joints (mimic joints are not supported; choose a tip before it)".into(),
            ));
        }
        let body = tree.link_index[joint.child.as_str()];
        let body_link = &robot.links[body];
        if body_link.inertial.is_none() {
            return Err(tree.err(&body_link.element, format!("no <inertial>: the body moved by joint \"{}\" needs a mass and an inertia", joint.name)));
        }
        let mut inertia = tree.link_inertia(body);
        let index = joints.len();
        for (link, t) in tree.fixed_attached(body) {
            inertia += tree.link_inertia(link).transformed(&t);
            frames.push(Frame { name: robot.links[link].name.clone(), parent: Some(index), placement: t });
        }
        if inertia.mass <= 0.0 {
            return Err(tree
                .err(&body_link.element, format!("mass 0 kg (with the links fixed to it): the body moved by joint \"{}\" needs a positive mass", joint.name)));
        }
        let limits = match &joint.limit {
            Some(l) => Limits { lower: l.lower, upper: l.upper, velocity: l.velocity, effort: l.effort },
            None => Limits::none(),
        };
        joints.push(JointSpec {
            name: joint.name.clone(),
            kind,
            placement: carry.compose(&joint.origin),
            axis: joint.axis,
            limits,
            body_name: body_link.name.clone(),
            inertia,
        });
        carry = Se3::identity();
    }
    if joints.is_empty() {
        return Err(tree.err(
            &robot.links[tip].element,
            format!("no moving joint between the base link \"{}\" and this tip link: expected a chain with at least one joint", robot.links[base].name),
        ));
    }
    for (link, t) in tree.fixed_attached(base) {
        frames.push(Frame { name: robot.links[link].name.clone(), parent: None, placement: t });
    }
    let as_urdf =
        |e: crate::model::ModelError| UrdfError { file: file.to_string(), element: format!("<robot name=\"{}\">", robot.name), message: e.to_string() };
    let model = Model::new(&robot.name, &robot.links[base].name, options.base_placement, options.gravity, joints, frames).map_err(as_urdf)?;
    let tip_frame = model.frame_id(&robot.links[tip].name).unwrap_or(model.tip_frame());
    model.with_tip_frame(tip_frame).map_err(as_urdf)
}
