//! Reading a URDF file into its links and joints (roxmltree; the elements
//! the dynamics need: `<link>` with `<inertial>`, `<joint>` with `<origin>`,
//! `<axis>`, `<limit>`, `<mimic>`). Everything else — `<visual>`,
//! `<collision>`, meshes, `<transmission>`, `<gazebo>`, `<ros2_control>`,
//! `<dynamics>` — is ignored. Every failure is a [`UrdfError`] naming the
//! file, the element (with its line) and what was expected.

use nalgebra::{Matrix3, Vector3};

use crate::se3::Se3;

/// A URDF that cannot be read or turned into a model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}: {element}: {message}")]
pub struct UrdfError {
    /// The file (as given).
    pub file: String,
    /// The element, e.g. ``<joint name="panda_joint3"> (line 93)``.
    pub element: String,
    /// What is wrong and what was expected.
    pub message: String,
}

/// A joint type as the URDF spells it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum RawKind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
}

#[derive(Debug, Clone)]
pub(crate) struct RawInertial {
    /// Placement of the inertial frame (centre of mass, principal-or-not axes) in the link.
    pub origin: Se3,
    pub mass: f64,
    /// Inertia about the centre of mass in the inertial frame's axes.
    pub inertia: Matrix3<f64>,
}

#[derive(Debug, Clone)]
pub(crate) struct RawLink {
    pub name: String,
    pub element: String,
    pub inertial: Option<RawInertial>,
}

#[derive(Debug, Clone)]
pub(crate) struct RawLimit {
    pub lower: f64,
    pub upper: f64,
    pub effort: f64,
    pub velocity: f64,
}

#[derive(Debug, Clone)]
pub(crate) struct RawJoint {
    pub name: String,
    pub element: String,
    pub kind: RawKind,
    pub parent: String,
    pub child: String,
    pub origin: Se3,
    pub axis: Vector3<f64>,
    pub limit: Option<RawLimit>,
    pub mimic: bool,
}

#[derive(Debug, Clone)]
pub(crate) struct RawRobot {
    pub name: String,
    pub links: Vec<RawLink>,
    pub joints: Vec<RawJoint>,
}

struct Ctx<'a> {
    file: &'a str,
    doc: &'a roxmltree::Document<'a>,
}

impl Ctx<'_> {
    fn err(&self, element: impl Into<String>, message: impl Into<String>) -> UrdfError {
        UrdfError { file: self.file.to_string(), element: element.into(), message: message.into() }
    }
    fn line(&self, node: roxmltree::Node) -> u32 {
        self.doc.text_pos_at(node.range().start).row
    }
    /// ``<tag name="x"> (line N)``, or ``<tag> (line N)`` inside `within`.
    fn describe(&self, node: roxmltree::Node, within: Option<&str>) -> String {
        let tag = node.tag_name().name();
        let own = match node.attribute("name") {
            Some(n) => format!("<{tag} name=\"{n}\"> (line {})", self.line(node)),
            None => format!("<{tag}> (line {})", self.line(node)),
        };
        match within {
            Some(w) => format!("{w} > {own}"),
            None => own,
        }
    }
}

fn child<'a, 'i>(node: roxmltree::Node<'a, 'i>, tag: &str) -> Option<roxmltree::Node<'a, 'i>> {
    node.children().find(|c| c.is_element() && c.tag_name().name() == tag)
}

fn number(ctx: &Ctx, element: &str, attr: &str, text: &str) -> Result<f64, UrdfError> {
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(ctx.err(element, format!("attribute {attr}=\"{text}\": expected a finite number"))),
    }
}

fn required_number(ctx: &Ctx, node: roxmltree::Node, element: &str, attr: &str) -> Result<f64, UrdfError> {
    match node.attribute(attr) {
        Some(t) => number(ctx, element, attr, t),
        None => Err(ctx.err(element, format!("missing attribute {attr} (a number)"))),
    }
}

fn triple(ctx: &Ctx, node: roxmltree::Node, element: &str, attr: &str, default: [f64; 3]) -> Result<[f64; 3], UrdfError> {
    let Some(text) = node.attribute(attr) else { return Ok(default) };
    let parts: Vec<&str> = text.split_whitespace().collect();
    if parts.len() != 3 {
        return Err(ctx.err(element, format!("attribute {attr}=\"{text}\": expected three numbers separated by spaces")));
    }
    let mut out = [0.0; 3];
    for (k, p) in parts.iter().enumerate() {
        out[k] = match p.parse::<f64>() {
            Ok(x) if x.is_finite() => x,
            _ => return Err(ctx.err(element, format!("attribute {attr}=\"{text}\": `{p}` is not a finite number"))),
        };
    }
    Ok(out)
}

fn origin(ctx: &Ctx, parent: roxmltree::Node, within: &str) -> Result<Se3, UrdfError> {
    match child(parent, "origin") {
        None => Ok(Se3::identity()),
        Some(o) => {
            let e = ctx.describe(o, Some(within));
            let xyz = triple(ctx, o, &e, "xyz", [0.0; 3])?;
            let rpy = triple(ctx, o, &e, "rpy", [0.0; 3])?;
            Ok(Se3::from_xyz_rpy(xyz, rpy))
        }
    }
}

fn inertial(ctx: &Ctx, node: roxmltree::Node, within: &str) -> Result<RawInertial, UrdfError> {
    let e = ctx.describe(node, Some(within));
    let origin = origin(ctx, node, &e)?;
    let mass_node = child(node, "mass").ok_or_else(|| ctx.err(&e, "missing <mass value=\"...\"/>"))?;
    let me = ctx.describe(mass_node, Some(&e));
    let mass = required_number(ctx, mass_node, &me, "value")?;
    if mass < 0.0 {
        return Err(ctx.err(me, format!("value=\"{mass}\": expected a mass >= 0 kg")));
    }
    let inode = child(node, "inertia").ok_or_else(|| ctx.err(&e, "missing <inertia ixx ixy ixz iyy iyz izz/>"))?;
    let ie = ctx.describe(inode, Some(&e));
    let mut v = [0.0; 6];
    for (k, a) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"].iter().enumerate() {
        v[k] = required_number(ctx, inode, &ie, a)?;
    }
    // physical consistency is not checked (Pinocchio does not either): real
    // descriptions carry moments of -5e-20 (iCub) or a tensor with a negative
    // eigenvalue on a link fixed to the base (TIAGo's antennas)
    let [ixx, ixy, ixz, iyy, iyz, izz] = v;
    Ok(RawInertial { origin, mass, inertia: Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz) })
}

fn joint(ctx: &Ctx, node: roxmltree::Node) -> Result<RawJoint, UrdfError> {
    let e = ctx.describe(node, None);
    let name = node.attribute("name").ok_or_else(|| ctx.err(&e, "missing attribute name"))?.to_string();
    let ty = node.attribute("type").ok_or_else(|| ctx.err(&e, "missing attribute type (revolute, continuous, prismatic or fixed)"))?;
    let kind = match ty {
        "revolute" => RawKind::Revolute,
        "continuous" => RawKind::Continuous,
        "prismatic" => RawKind::Prismatic,
        "fixed" => RawKind::Fixed,
        "floating" => RawKind::Floating,
        "planar" => RawKind::Planar,
        other => return Err(ctx.err(&e, format!("unknown joint type \"{other}\": expected revolute, continuous, prismatic, fixed, floating or planar"))),
    };
    let link_ref = |tag: &str| -> Result<String, UrdfError> {
        let n = child(node, tag).ok_or_else(|| ctx.err(&e, format!("missing <{tag} link=\"...\"/>")))?;
        n.attribute("link").map(str::to_string).ok_or_else(|| ctx.err(ctx.describe(n, Some(&e)), "missing attribute link"))
    };
    let parent = link_ref("parent")?;
    let child_link = link_ref("child")?;
    let origin = origin(ctx, node, &e)?;
    let axis = match child(node, "axis") {
        None => Vector3::new(1.0, 0.0, 0.0),
        Some(a) => {
            let ae = ctx.describe(a, Some(&e));
            let xyz = triple(ctx, a, &ae, "xyz", [1.0, 0.0, 0.0])?;
            let v = Vector3::new(xyz[0], xyz[1], xyz[2]);
            if matches!(kind, RawKind::Revolute | RawKind::Continuous | RawKind::Prismatic) && v.norm() < 1e-12 {
                return Err(ctx.err(ae, "xyz=\"0 0 0\": expected a non-zero axis"));
            }
            v
        }
    };
    let limit = match child(node, "limit") {
        None => None,
        Some(l) => {
            let le = ctx.describe(l, Some(&e));
            let opt = |a: &str, d: f64| -> Result<f64, UrdfError> {
                match l.attribute(a) {
                    Some(t) => number(ctx, &le, a, t),
                    None => Ok(d),
                }
            };
            let lim = RawLimit {
                lower: opt("lower", 0.0)?,
                upper: opt("upper", 0.0)?,
                effort: opt("effort", f64::INFINITY)?,
                velocity: opt("velocity", f64::INFINITY)?,
            };
            if matches!(kind, RawKind::Revolute | RawKind::Prismatic) && lim.lower > lim.upper {
                return Err(ctx.err(le, format!("lower=\"{}\" upper=\"{}\": expected lower <= upper", lim.lower, lim.upper)));
            }
            if lim.effort < 0.0 || lim.velocity < 0.0 {
                return Err(ctx.err(le, format!("effort=\"{}\" velocity=\"{}\": expected values >= 0", lim.effort, lim.velocity)));
            }
            Some(lim)
        }
    };
    if matches!(kind, RawKind::Revolute | RawKind::Prismatic) && limit.is_none() {
        return Err(ctx.err(&e, format!("a {ty} joint needs <limit lower upper effort velocity/>")));
    }
    let mimic = child(node, "mimic").is_some();
    Ok(RawJoint { name, element: e, kind, parent, child: child_link, origin, axis, limit, mimic })
}

/// Parses URDF text; `file` names it in errors.
pub(crate) fn parse(text: &str, file: &str) -> Result<RawRobot, UrdfError> {
    let doc = roxmltree::Document::parse(text).map_err(|e| UrdfError {
        file: file.to_string(),
        element: "the document".to_string(),
        message: format!("not well-formed XML: {e}"),
    })?;
    let ctx = Ctx { file, doc: &doc };
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(ctx.err(ctx.describe(root, None), "expected the root element <robot>"));
    }
    let name = root.attribute("name").unwrap_or("").to_string();
    let mut links: Vec<RawLink> = Vec::new();
    let mut joints: Vec<RawJoint> = Vec::new();
    for node in root.children().filter(|n| n.is_element()) {
        match node.tag_name().name() {
            "link" => {
                let e = ctx.describe(node, None);
                let name = node.attribute("name").ok_or_else(|| ctx.err(&e, "missing attribute name"))?.to_string();
                if let Some(prev) = links.iter().find(|l| l.name == name) {
                    return Err(ctx.err(&e, format!("a second link of this name (the first is {})", prev.element)));
                }
                let inertial = match child(node, "inertial") {
                    Some(i) => Some(inertial(&ctx, i, &e)?),
                    None => None,
                };
                links.push(RawLink { name, element: e, inertial });
            }
            "joint" => {
                let j = joint(&ctx, node)?;
                if let Some(prev) = joints.iter().find(|o| o.name == j.name) {
                    return Err(ctx.err(&j.element, format!("a second joint of this name (the first is {})", prev.element)));
                }
                joints.push(j);
            }
            _ => {}
        }
    }
    if links.is_empty() {
        return Err(ctx.err(ctx.describe(root, None), "no <link> elements"));
    }
    Ok(RawRobot { name, links, joints })
}
