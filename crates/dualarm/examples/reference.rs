//! Runs the reference scenario with the library alone and prints its summary:
//! `cargo run --release -p dualarm --example reference [kind] [deviation] [w0] [variant]`.

use dualarm::record::{Recorder, Summary};
use dualarm::Scenario;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let mut sc = Scenario::default();
    if let Some(kind) = args.get(1) {
        sc.controller.kind = serde_plain(kind)?;
    }
    if let Some(dev) = args.get(2) {
        sc.model.deviation = dev.parse()?;
    }
    if let Some(w0) = args.get(3) {
        sc.controller.rbf.w0 = w0.parse()?;
    }
    if let Some(v) = args.get(4) {
        sc.controller.variant = serde_plain(v)?;
    }
    let mut ex = sc.build()?;
    let mut rec = Recorder::with_capacity(ex.steps);
    let result = ex.run(&mut rec);
    let s = Summary::of(&rec.samples);
    println!("{:?}\n{s:#?}", result.err());
    Ok(())
}

fn serde_plain<T: serde::de::DeserializeOwned>(s: &str) -> Result<T, Box<dyn std::error::Error>> {
    use serde::de::IntoDeserializer;
    let d: serde::de::value::StrDeserializer<serde::de::value::Error> = s.into_deserializer();
    Ok(T::deserialize(d)?)
}
