//! What limits the implicit design (docs/digital-control.md, *The implicit
//! design*): the critical rate the bound of `dualarm::sampled_stability`
//! predicts for forward Euler and for the implicit design, for eq. (19) with
//! and without its network and object model (the kinds `paper`,
//! `paper-no-nn` and `eq14`), with the reference deviation and with the
//! exact model.
//!
//! ```sh
//! cargo run --release -p dualarm --example implicit_bound
//! ```
//!
//! The implicit design itself is refused in scenarios until it is validated,
//! so this asks the library's bound directly; no run is made.

use dualarm::control::discretization::Discretization;
use dualarm::sampled_stability::critical_rate;
use dualarm::scenario::ControllerKind;
use dualarm::Scenario;

fn main() {
    println!("| controller | deviation | forward Euler Hz | implicit Hz |");
    println!("|---|---|---|---|");
    for (label, kind) in [
        ("paper (network and object model)", ControllerKind::Paper),
        ("paper-no-nn (object model)", ControllerKind::PaperNoNn),
        ("eq14 (neither)", ControllerKind::Eq14),
    ] {
        for deviation in [0.3, 0.0] {
            let mut sc = Scenario::default();
            sc.controller.kind = kind;
            sc.model.deviation = deviation;
            let ex = sc.build().expect("the reference builds");
            let rate = |d| critical_rate(&ex, 200, 0, d).expect("the bound covers eq. (19)").rate;
            let (euler, implicit) = (rate(Discretization::Euler), rate(Discretization::Implicit));
            let show = |r: f64| if r == 0.0 { "stable down to 1 Hz".to_string() } else { format!("{r:.1}") };
            println!("| {label} | {deviation} | {} | {} |", show(euler), show(implicit));
        }
    }
}
