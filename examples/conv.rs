fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mut spec = egress::scenario::ScenarioSpec::default_for(&args[1], &args[2]);
    for kv in &args[3..] { spec.set(kv).unwrap(); }
    let c = egress::scenario::convergence::convergence(&spec).unwrap();
    println!("{}", serde_json::to_string_pretty(&c).unwrap());
}
