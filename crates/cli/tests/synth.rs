//! The `synth` subcommand end to end: a tiny render succeeds, bad input exits non-zero with a clear message and
//! leaves no output folder.

use std::process::Command;

fn synth(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_factored-neus"))
        .arg("--quiet")
        .arg("synth")
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn tiny_render_succeeds_and_bad_input_fails_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ok");
    let out_str = out.to_str().unwrap();
    let tiny = [
        "--views",
        "2",
        "--test-views",
        "1",
        "--resolution",
        "16",
        "--spp",
        "2",
    ];
    let (ok, stderr) = synth(&[&["--preset", "diffuse", "--out", out_str][..], &tiny].concat());
    assert!(ok, "{stderr}");
    assert!(out.join("transforms_train.json").is_file() && out.join("gt/mesh.ply").is_file());

    let bad_toml = dir.path().join("bad.toml");
    std::fs::write(&bad_toml, "[geometry]\nshape = \"blob\"\nshininess = 2\n").unwrap();
    let missing = dir.path().join("missing.obj");
    let failing: [(Vec<&str>, &str); 4] = [
        (vec!["--preset", "chrome"], "unknown preset"),
        (
            vec![
                "--preset",
                "glossy-mesh",
                "--mesh",
                missing.to_str().unwrap(),
            ],
            "missing.obj",
        ),
        (vec!["--scene", bad_toml.to_str().unwrap()], "shininess"),
        (
            vec!["--preset", "diffuse", "--scene", bad_toml.to_str().unwrap()],
            "cannot be used with",
        ),
    ];
    for (args, expected) in failing {
        let target = dir.path().join("never");
        let (ok, stderr) =
            synth(&[&args[..], &["--out", target.to_str().unwrap()], &tiny].concat());
        assert!(!ok, "{args:?} succeeded");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
        assert!(!target.exists(), "{args:?} left an output folder");
    }
}
