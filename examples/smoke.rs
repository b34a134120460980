use egress::scenario::{build, ScenarioSpec};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mut spec = ScenarioSpec::default_for(&args[1], &args[2]);
    for kv in &args[3..] { spec.set(kv).unwrap(); }
    let sc = match build(&spec, "smoke") { Ok(s) => s, Err(e) => { eprintln!("{e}"); return; } };
    for n in &sc.notes { println!("note: {n}"); }
    let t0 = std::time::Instant::now();
    let r = match egress::multibody::run(&sc.assembly, &sc.settings) { Ok(r) => r, Err(e) => { eprintln!("ERR {e}"); return; } };
    let el = t0.elapsed();
    println!("steps {} wall {:?}", r.len(), el);
    let m: f64 = sc.assembly.desc().bodies.iter().map(|b| b.mass).sum();
    for i in (0..r.len()).step_by(r.len().max(20)/20) {
        let pan: f64 = r.plane_force_n.iter().zip(&r.plane_names).map(|(f, _)| f[i].z).sum();
        println!("t {:.3} cg {:+.4} {:+.4} {:+.4} vel {:.4} Fz_total {:+.1} (weight {:.1}) belts {:?}", r.time_s[i], r.cg_m[i].x, r.cg_m[i].y, r.cg_m[i].z, r.cg_vel_m_s[i].norm(), pan, m*9.80665, r.belt_tension_n.iter().map(|b| b[i].round()).collect::<Vec<_>>());
    }
    let last = r.len() - 1;
    for (b, name) in r.body_names.iter().enumerate() {
        let p0 = r.bodies[b][0].position; let p1 = r.bodies[b][last].position;
        let (_, a0, _) = r.bodies[b][0].rotation.euler_angles(); let (_, a1, _) = r.bodies[b][last].rotation.euler_angles();
        println!("  {name:4} dpos {:+.4} {:+.4} {:+.4}  pitch {:+.1} -> {:+.1} deg  w0 {:.3}", p1.x-p0.x, p1.y-p0.y, p1.z-p0.z, a0.to_degrees(), a1.to_degrees(), r.bodies[b][0].omega.norm());
    }
    for (k, name) in r.plane_names.iter().enumerate() { let f = r.plane_force_n[k][0]; if f.norm() > 0.0 { println!("  plane {name}: {:.1?}", f.as_slice()); } }
}
#[allow(dead_code)]
fn unused() {}
