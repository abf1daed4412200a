//! A scenario as a MuJoCo model (MJCF, MuJoCo's XML format): the same arms,
//! object and grasp, for cross-checks against an independent engine and for
//! users who simulate in MuJoCo (docs/mujoco.md). A pure function: it returns
//! the text and writes nothing.
//!
//! The model lies in MuJoCo's x–y plane, which is the scenario's vertical
//! plane: `<option gravity="0 -g 0">`, every hinge about z.
//!
//! * Each arm is a chain of three bodies with hinge joints `q1..q3` (left) and
//!   `q4..q6` (right), named as the columns of `timeseries.csv`: joint 1 at the
//!   arm's base, `q_1` absolute from +x, the others relative (docs/model.md#conventions-and-frames). Link k's body carries its exact mass m_k at its centre of
//!   mass r_k along the link and its moment of inertia I_k about z; the two
//!   out-of-plane moments, which a planar motion never excites, are set to I_k
//!   too (MuJoCo needs positive moments that satisfy the triangle inequality).
//!   A motor per joint, `tau1..tau6`, gear 1: `ctrl` is τ in N m; unlimited,
//!   or clamped to ±L (`ctrlrange`) with `actuators.torque_limit` = L. The
//!   drives' rate limit and lag act per control period here, which no MuJoCo
//!   motor does: a scenario with `actuators.rate_limit` or
//!   `actuators.time_constant` is refused, naming the key.
//! * The object is one body on the joints `x`, `y` (slides) and `theta` (a
//!   hinge about its centre): `qpos` holds z = (x, y, θ) directly. Mass M, and
//!   J about z.
//! * The rigid plant (`plant.kind = "rigid"`) becomes two weld equalities,
//!   each between the site at an arm's tip (oriented along its last link) and
//!   the site at its contact on the object, `r_i = (−1)^i (L/2) u + Y_i n`,
//!   rotated by the tip angle α_i: a weld holds the tip on the contact with
//!   `φ_i = θ + α_i`. Contacts are disabled.
//! * The pad plant (`plant.kind = "friction"`) becomes contact geoms instead:
//!   each pad's two contact points (at ±w across the tip,
//!   docs/model.md#the-finger-pad-plant) as small spheres whose surfaces touch the face at
//!   the grasp, and the object's box; both with the Coulomb coefficient μ of
//!   `plant.friction.friction`, elliptic cones. No welds.
//!
//! MuJoCo's constraints are soft: a weld lets its sites part in proportion to
//! the load, set by `solref = (timeconst, dampratio)` and `solimp`
//! ([`MjcfOptions`]); docs/mujoco.md gives the consequences and the defaults'
//! reasons. The keyframe `start` puts the system at the scenario's start pose
//! (`trajectory.start + sim.initial_offset`, on the rigid grasp), at rest.

use std::fmt::Write as _;

use nalgebra::Vector3;

use crate::actuators::Actuators;
use crate::error::{positive, ParamError};
use crate::experiment::BuildError;
use crate::scenario::{PlantKind, Scenario};

/// The engine settings the export writes: the things MuJoCo needs that a
/// scenario does not say (docs/mujoco.md, *Settings*).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MjcfOptions {
    /// MuJoCo's time step, s (default: the scenario's `sim.dt`, or the reference 1 ms when it leaves the step out).
    pub timestep: f64,
    /// The welds' `solref` time constant, s (default 2 × timestep: the stiffest
    /// weld MuJoCo accepts without turning its `refsafe` guard off).
    pub weld_timeconst: f64,
    /// The welds' `solref` damping ratio (default 1, critical).
    pub weld_dampratio: f64,
    /// The welds' `solimp` (d0, d_width, width, midpoint, power); default
    /// (0.99, 0.99, 0.001, 0.5, 2): a constant impedance close to 1, stiffer
    /// than MuJoCo's default (0.9, 0.95, ...).
    pub weld_solimp: [f64; 5],
    /// The pads' contact `solref` time constant, s (default 2 × timestep).
    pub contact_timeconst: f64,
    /// Noslip iterations (MuJoCo's post-processing that removes the creep
    /// of frictional holds, docs/mujoco.md); default 0 (off), as MuJoCo's.
    pub noslip_iterations: u32,
    /// `impratio`, the ratio of frictional to normal impedance (default 10,
    /// which keeps frictional holds from creeping fast; MuJoCo's default is 1).
    pub impratio: f64,
}

impl MjcfOptions {
    /// The defaults for `scenario` (its step).
    pub fn for_scenario(scenario: &Scenario) -> Self {
        Self::with_timestep(scenario.sim.dt.unwrap_or(crate::sim::step::REFERENCE_STEP))
    }

    /// The defaults for a MuJoCo step `timestep`, s.
    pub fn with_timestep(timestep: f64) -> Self {
        Self {
            timestep,
            weld_timeconst: 2.0 * timestep,
            weld_dampratio: 1.0,
            weld_solimp: [0.99, 0.99, 0.001, 0.5, 2.0],
            contact_timeconst: 2.0 * timestep,
            noslip_iterations: 0,
            impratio: 10.0,
        }
    }

    fn validate(&self) -> Result<(), ParamError> {
        positive("mjcf.timestep", self.timestep, "s")?;
        positive("mjcf.weld_timeconst", self.weld_timeconst, "s")?;
        positive("mjcf.weld_dampratio", self.weld_dampratio, "")?;
        positive("mjcf.contact_timeconst", self.contact_timeconst, "s")?;
        positive("mjcf.impratio", self.impratio, "")?;
        let [d0, dw, width, mid, power] = self.weld_solimp;
        for (i, d) in [d0, dw].iter().enumerate() {
            if !(d.is_finite() && *d > 0.0 && *d < 1.0) {
                return Err(ParamError::new(format!("mjcf.weld_solimp[{i}]"), d, "an impedance in (0, 1)"));
            }
        }
        positive("mjcf.weld_solimp[2]", width, "m")?;
        if !(mid.is_finite() && (0.0..=1.0).contains(&mid)) {
            return Err(ParamError::new("mjcf.weld_solimp[3]", mid, "a midpoint in [0, 1]"));
        }
        if !(power.is_finite() && power >= 1.0) {
            return Err(ParamError::new("mjcf.weld_solimp[4]", power, "a power >= 1"));
        }
        Ok(())
    }
}

/// Radius of the spheres that stand for a pad's two contact points, m.
pub const PAD_SPHERE_RADIUS: f64 = 0.005;
/// Half the out-of-plane depth of the drawn bodies, m (geometry only).
const DEPTH: f64 = 0.02;
/// Radius of the drawn links, m (geometry only: links collide with nothing).
const LINK_RADIUS: f64 = 0.02;

/// Text safe inside an XML attribute.
fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// The quaternion (w, x, y, z) of a rotation by `angle` about z.
fn quat_z(angle: f64) -> [f64; 4] {
    let (s, c) = (0.5 * angle).sin_cos();
    [c, 0.0, 0.0, s]
}

/// `scenario` as MJCF with the default [`MjcfOptions`] (`dualarm export mjcf`).
pub fn to_mjcf(scenario: &Scenario) -> Result<String, BuildError> {
    to_mjcf_with(scenario, &MjcfOptions::for_scenario(scenario))
}

/// `scenario` as MJCF with the engine settings `options`. Fails with the first
/// invalid field, or when the start pose cannot be grasped.
pub fn to_mjcf_with(scenario: &Scenario, options: &MjcfOptions) -> Result<String, BuildError> {
    options.validate()?;
    let model = scenario.dual_arm()?;
    let path = scenario.quintic()?;
    let pads = scenario.plant.kind == PlantKind::Friction;
    if pads {
        scenario.plant.friction.validate("plant.friction")?;
    }
    if let Some(a) = &scenario.actuators {
        // validated as a run validates them (the period does not matter here)
        Actuators::new(a, 1.0)?;
        for (given, key) in [(a.rate_limit.is_some(), "actuators.rate_limit"), (a.time_constant.is_some(), "actuators.time_constant")] {
            if given {
                return Err(ParamError::new(
                    key,
                    "(given)",
                    "left out of a MuJoCo export: the drives act per control period, no MuJoCo motor does (actuators.torque_limit is exported as ctrlrange)",
                )
                .into());
            }
        }
    }
    let z0 = path.start() + Vector3::from(scenario.sim.initial_offset);
    let q0 = model.joint_angles(&z0).map_err(BuildError::Start)?;
    let o = options;
    let g = model.grasp;
    let pad = scenario.plant.friction;

    // `write!` into a String cannot fail: its results are discarded with `let _`.
    let mut x = String::new();
    let _ = writeln!(x, "<!-- dualarm scenario `{}` as MuJoCo MJCF (dualarm export mjcf; docs/mujoco.md) -->", xml_escape(&scenario.name).replace("--", "- -"));
    let _ = writeln!(x, "<mujoco model=\"{}\">", xml_escape(&scenario.name));
    let _ = writeln!(x, "  <compiler angle=\"radian\" inertiafromgeom=\"false\" autolimits=\"true\"/>");
    let cone = if pads { " cone=\"elliptic\"" } else { "" };
    let _ = writeln!(
        x,
        "  <option timestep=\"{}\" gravity=\"0 {} 0\" integrator=\"RK4\"{cone} impratio=\"{}\" noslip_iterations=\"{}\">",
        o.timestep,
        -model.object.gravity(),
        o.impratio,
        o.noslip_iterations
    );
    if !pads {
        let _ = writeln!(x, "    <flag contact=\"disable\"/>");
    }
    let _ = writeln!(x, "  </option>");
    let _ = writeln!(x, "  <default>");
    let _ = writeln!(x, "    <joint damping=\"0\" armature=\"0\" frictionloss=\"0\"/>");
    let _ = writeln!(x, "    <geom contype=\"0\" conaffinity=\"0\" density=\"0\"/>");
    let _ = writeln!(x, "    <motor gear=\"1\" ctrllimited=\"false\"/>");
    let _ = writeln!(x, "  </default>");
    let _ = writeln!(x, "  <worldbody>");

    let sides = ["left", "right"];
    for (i, arm) in model.arms.iter().enumerate() {
        let base = arm.base();
        let mut indent = String::from("    ");
        let _ = writeln!(x, "{indent}<!-- arm {} ({}) -->", i + 1, sides[i]);
        for (k, link) in arm.links().iter().enumerate() {
            let n = 3 * i + k + 1;
            let pos = if k == 0 { format!("{} {} 0", base.x, base.y) } else { format!("{} 0 0", arm.links()[k - 1].length) };
            let _ = writeln!(x, "{indent}<body name=\"{}_link{}\" pos=\"{pos}\">", sides[i], k + 1);
            indent.push_str("  ");
            let _ = writeln!(x, "{indent}<joint name=\"q{n}\" type=\"hinge\" axis=\"0 0 1\" pos=\"0 0 0\"/>");
            let _ = writeln!(x, "{indent}<inertial pos=\"{} 0 0\" mass=\"{}\" diaginertia=\"{i_} {i_} {i_}\"/>", link.com, link.mass, i_ = link.inertia);
            let _ = writeln!(x, "{indent}<geom type=\"capsule\" fromto=\"0 0 0 {} 0 0\" size=\"{LINK_RADIUS}\" rgba=\"0.5 0.55 0.6 1\"/>", link.length);
            if k == 2 {
                let _ = writeln!(x, "{indent}<site name=\"{}_tip\" pos=\"{} 0 0\" size=\"0.01\"/>", sides[i], link.length);
                if pads {
                    let w = pad.half_width;
                    let c = link.length - PAD_SPHERE_RADIUS;
                    let _ = writeln!(
                        x,
                        "{indent}<geom name=\"{}_pad_box\" type=\"box\" pos=\"{} 0 0\" size=\"{} {w} {DEPTH}\" rgba=\"0.2 0.2 0.2 1\"/>",
                        sides[i],
                        link.length - PAD_SPHERE_RADIUS,
                        PAD_SPHERE_RADIUS
                    );
                    for (j, sigma) in [-1.0, 1.0].iter().enumerate() {
                        let _ = writeln!(
                            x,
                            "{indent}<geom name=\"{}_pad{}\" type=\"sphere\" pos=\"{c} {} 0\" size=\"{PAD_SPHERE_RADIUS}\" contype=\"1\" conaffinity=\"1\" condim=\"3\" friction=\"{} 0 0\" solref=\"{} 1\" rgba=\"0.9 0.3 0.2 1\"/>",
                            sides[i],
                            j + 1,
                            sigma * w,
                            pad.friction,
                            o.contact_timeconst
                        );
                    }
                }
            }
        }
        for _ in 0..3 {
            indent.truncate(indent.len() - 2);
            let _ = writeln!(x, "{indent}</body>");
        }
    }

    let obj = &model.object;
    let _ = writeln!(x, "    <!-- the object: z = (x, y, theta) -->");
    let _ = writeln!(x, "    <body name=\"object\" pos=\"0 0 0\">");
    let _ = writeln!(x, "      <joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>");
    let _ = writeln!(x, "      <joint name=\"y\" type=\"slide\" axis=\"0 1 0\"/>");
    let _ = writeln!(x, "      <joint name=\"theta\" type=\"hinge\" axis=\"0 0 1\" pos=\"0 0 0\"/>");
    let _ = writeln!(x, "      <inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{j} {j} {j}\"/>", obj.mass(), j = obj.inertia());
    let face = if pads {
        format!(" contype=\"1\" conaffinity=\"1\" condim=\"3\" friction=\"{} 0 0\" solref=\"{} 1\"", pad.friction, o.contact_timeconst)
    } else {
        String::new()
    };
    let _ = writeln!(
        x,
        "      <geom name=\"object_box\" type=\"box\" size=\"{} {} {DEPTH}\" rgba=\"0.3 0.5 0.8 0.8\"{face}/>",
        0.5 * obj.width(),
        0.5 * obj.height()
    );
    for (i, side) in sides.iter().enumerate() {
        let s = crate::grasp::side_sign(i);
        let qt = quat_z(g.tip_angles[i]);
        let _ = writeln!(
            x,
            "      <site name=\"object_{side}_contact\" pos=\"{} {} 0\" quat=\"{} {} {} {}\" size=\"0.01\"/>",
            s * g.half_width,
            g.offsets[i],
            qt[0],
            qt[1],
            qt[2],
            qt[3]
        );
    }
    let _ = writeln!(x, "    </body>");
    let _ = writeln!(x, "  </worldbody>");

    if !pads {
        let [a, b, c, d, e] = o.weld_solimp;
        let _ = writeln!(x, "  <equality>");
        for side in sides {
            let _ = writeln!(
                x,
                "    <weld name=\"{side}_grasp\" site1=\"{side}_tip\" site2=\"object_{side}_contact\" solref=\"{} {}\" solimp=\"{a} {b} {c} {d} {e}\"/>",
                o.weld_timeconst, o.weld_dampratio
            );
        }
        let _ = writeln!(x, "  </equality>");
    }

    let _ = writeln!(x, "  <actuator>");
    let limit = scenario.actuators.and_then(|a| a.torque_limit).map(|l| l.values());
    for n in 1..=6 {
        let range = limit.map_or(String::new(), |l| format!(" ctrllimited=\"true\" ctrlrange=\"{} {}\"", -l[n - 1], l[n - 1]));
        let _ = writeln!(x, "    <motor name=\"tau{n}\" joint=\"q{n}\"{range}/>");
    }
    let _ = writeln!(x, "  </actuator>");

    let qpos: Vec<String> = q0.iter().flat_map(|q| q.iter()).chain(z0.iter()).map(|v| v.to_string()).collect();
    let _ = writeln!(x, "  <keyframe>");
    let _ = writeln!(x, "    <key name=\"start\" qpos=\"{}\"/>", qpos.join(" "));
    let _ = writeln!(x, "  </keyframe>");
    let _ = writeln!(x, "</mujoco>");
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_exports_welds_and_exact_parameters() {
        let s = Scenario::default();
        let xml = to_mjcf(&s).unwrap();
        assert!(xml.contains("gravity=\"0 -9.8 0\""));
        assert_eq!(xml.matches("<weld ").count(), 2);
        assert_eq!(xml.matches("<motor name=").count(), 6);
        assert!(xml.contains("<inertial pos=\"0.5 0 0\" mass=\"1.5\" diaginertia=\"0.125 0.125 0.125\"/>"), "{xml}");
        assert!(xml.contains("<flag contact=\"disable\"/>"));
        assert!(!xml.contains("pad1"));
    }

    #[test]
    fn pad_plant_exports_pads_with_the_scenario_friction() {
        let mut s = Scenario::default();
        s.plant.kind = PlantKind::Friction;
        s.plant.friction.friction = 0.7;
        let xml = to_mjcf(&s).unwrap();
        assert_eq!(xml.matches("<weld ").count(), 0);
        assert_eq!(xml.matches("friction=\"0.7 0 0\"").count(), 5, "four pad points and the object");
    }

    #[test]
    fn names_are_escaped_and_errors_name_the_field() {
        let mut s = Scenario { name: "a<b\"&".into(), ..Scenario::default() };
        assert!(to_mjcf(&s).unwrap().contains("model=\"a&lt;b&quot;&amp;\""));
        s.object.mass = -1.0;
        assert!(to_mjcf(&s).unwrap_err().to_string().contains("object.mass"));
        let s = Scenario::default();
        let o = MjcfOptions { weld_timeconst: 0.0, ..MjcfOptions::for_scenario(&s) };
        assert!(to_mjcf_with(&s, &o).unwrap_err().to_string().contains("mjcf.weld_timeconst"));
    }
}
