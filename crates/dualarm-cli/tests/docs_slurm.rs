//! The Slurm job array of docs/sweeps.md is the script the cluster test runs
//! (scripts/tests/40-slurm.sh submits examples/slurm/sweep_array.sh): the
//! page quotes the file verbatim.

#[test]
fn the_sweeps_page_quotes_the_slurm_script_verbatim() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let script = std::fs::read_to_string(root.join("examples/slurm/sweep_array.sh")).unwrap();
    let page = std::fs::read_to_string(root.join("docs/sweeps.md")).unwrap();
    assert!(page.contains(&format!("```bash\n{script}```")), "docs/sweeps.md must quote examples/slurm/sweep_array.sh verbatim in a ```bash block");
    let test = std::fs::read_to_string(root.join("scripts/tests/40-slurm.sh")).unwrap();
    assert!(test.contains("examples/slurm/sweep_array.sh"), "the cluster test submits the page's script");
}
