mod support;
use dualarm_coop::closed_loop::CoopLoop;
#[test]
fn scratch() {
    let (m, chain, mut x) = support::chain();
    println!("q = {:?}", &x);
    println!("masses {} {}", m.arms[0].total_mass(), m.arms[1].total_mass());
    let mut lp = CoopLoop::new(chain, None);
    let e0 = lp.energy(&x);
    let mut dx = vec![0.0; x.len()];
    lp.evaluate(0.0, &x, &mut dx).unwrap();
    println!("wrench {:?}", lp.plant.wrench);
    println!("res {:e}", lp.plant.residual.norm());
    let mut t = 0.0;
    let mut worst: f64 = 0.0;
    for _ in 0..500 { let r = lp.step(t, &mut x, 1e-3).unwrap(); worst = worst.max(r.norm()); t += 1e-3; }
    println!("E {e0} -> {} worst res {worst:e}", lp.energy(&x));
}
