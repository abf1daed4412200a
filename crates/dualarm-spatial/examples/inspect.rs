//! `cargo run -p dualarm-spatial --example inspect -- URDF [BASE] [TIP]`: the
//! report of `dualarm robot` without the CLI.
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: inspect URDF [BASE] [TIP]");
        std::process::exit(2);
    };
    let base = args.get(1).map(String::as_str).filter(|s| !s.is_empty());
    let tip = args.get(2).map(String::as_str);
    match dualarm_spatial::inspect::inspect(std::path::Path::new(path), base, tip, None) {
        Ok(r) => print!("{}", r.text()),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    }
}
