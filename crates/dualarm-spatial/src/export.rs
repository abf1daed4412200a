//! A model written back as URDF: the chain alone (moving joints, the merged
//! bodies' inertias, the extra frames as fixed links; no geometry), for
//! another program to load exactly the same arm (the dynibo bench).

use std::fmt::Write;

use nalgebra::Matrix3;

use crate::model::Model;
use crate::se3::Se3;

/// Roll, pitch, yaw with `R = Rz(yaw) Ry(pitch) Rx(roll)`.
pub fn rpy_from_matrix(r: &Matrix3<f64>) -> [f64; 3] {
    let pitch = (-r[(2, 0)]).atan2((r[(0, 0)] * r[(0, 0)] + r[(1, 0)] * r[(1, 0)]).sqrt());
    let yaw = r[(1, 0)].atan2(r[(0, 0)]);
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    [roll, pitch, yaw]
}

fn origin(m: &Se3) -> String {
    let [r, p, y] = rpy_from_matrix(&m.rotation);
    let t = &m.translation;
    format!("<origin xyz=\"{:?} {:?} {:?}\" rpy=\"{r:?} {p:?} {y:?}\"/>", t.x, t.y, t.z)
}

/// The URDF text of `model` (floats written to round-trip).
pub fn to_urdf(model: &Model) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\"?>\n<robot name=\"{}\">", model.name());
    let _ = writeln!(s, "  <link name=\"{}\"/>", model.base_name());
    let mut parent = model.base_name().to_string();
    for j in model.joints() {
        let i = &j.inertia;
        let c = i.com();
        let ic = i.inertia_at_com();
        let _ = writeln!(
            s,
            "  <link name=\"{}\"><inertial><origin xyz=\"{:?} {:?} {:?}\"/><mass value=\"{:?}\"/><inertia ixx=\"{:?}\" ixy=\"{:?}\" ixz=\"{:?}\" iyy=\"{:?}\" iyz=\"{:?}\" izz=\"{:?}\"/></inertial></link>",
            j.body_name, c.x, c.y, c.z, i.mass, ic[(0, 0)], ic[(0, 1)], ic[(0, 2)], ic[(1, 1)], ic[(1, 2)], ic[(2, 2)]
        );
        let l = &j.limits;
        let bound = |x: f64| if x.is_finite() { x } else { 1e30_f64.copysign(x) };
        let _ = writeln!(
            s,
            "  <joint name=\"{}\" type=\"{}\"><parent link=\"{parent}\"/><child link=\"{}\"/>{}<axis xyz=\"{:?} {:?} {:?}\"/><limit lower=\"{:?}\" upper=\"{:?}\" effort=\"{:?}\" velocity=\"{:?}\"/></joint>",
            j.name,
            j.kind.urdf_name(),
            j.body_name,
            origin(&j.placement),
            j.axis.x,
            j.axis.y,
            j.axis.z,
            bound(l.lower),
            bound(l.upper),
            bound(l.effort),
            bound(l.velocity)
        );
        parent = j.body_name.clone();
    }
    for f in model.frames().iter().skip(1 + model.nv()) {
        let p = match f.parent {
            Some(j) => &model.joints()[j].body_name,
            None => model.base_name(),
        };
        let _ = writeln!(s, "  <link name=\"{}\"/>", f.name);
        let _ =
            writeln!(s, "  <joint name=\"{}_frame\" type=\"fixed\"><parent link=\"{p}\"/><child link=\"{}\"/>{}</joint>", f.name, f.name, origin(&f.placement));
    }
    s.push_str("</robot>\n");
    s
}
