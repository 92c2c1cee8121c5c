//! `debris run` with the euler loading tier (`scenes/demo-euler.toml`, shortened): the fluid's
//! energy budget closes (conservation), the TNT placed is the scene's, and a run stopped at a
//! cycle and resumed from its checkpoint writes the same bytes as one never stopped.

mod common;

use common::{debris, text};

use std::path::Path;

/// The euler demo to 0.6 ms on 0.1 m cells.
fn short_euler(dir: &Path) -> std::path::PathBuf {
    let demo = std::fs::read_to_string("scenes/demo-euler.toml").unwrap();
    let start = demo.find("[run]").unwrap();
    let end = start + demo[start..].find("\n[throw]").unwrap();
    let head = demo[..start].replace("cell_size = 0.075", "cell_size = 0.1");
    let rest = demo[end..].replace("[output]\n", "[output]\npictures = false\n");
    let p = dir.join("euler.toml");
    let run = "[run]\nend_time = 0.0006\noutput_interval = 0.0002\n";
    std::fs::write(&p, format!("{head}{run}\n{rest}")).unwrap();
    p
}

#[test]
fn an_euler_run_closes_its_fluid_budget_and_resumes_with_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let scene = short_euler(dir.path());
    let scene = scene.to_str().unwrap();
    let (whole, parts) = (dir.path().join("whole"), dir.path().join("parts"));
    let o = debris(&["run", scene, "--out", whole.to_str().unwrap()], "2");
    assert!(o.status.success(), "{}", text(&o));
    let t = text(&o);
    assert!(
        t.contains("load: euler tier") && t.contains("residuals: fluid"),
        "{t}"
    );

    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(whole.join("summary.json")).unwrap())
            .unwrap();
    let f = &s["fluid"];
    // Half of the scene's 160 kg in the half model's grid, to the charge's mass scaling.
    let tnt = f["tnt_in_grid_kg"].as_f64().unwrap();
    assert!((tnt - 80.0).abs() < 1e-9, "{tnt}");
    // Conservation: the fluid's energy and its cells' banks, less what left it through the
    // open faces and the walls, less floors, is its initial energy.
    let r = f["relative_residual"]["fluid"].as_f64().unwrap();
    assert!(r < 1e-11, "{f}");
    let e = &f["energy_j"];
    assert!(e["work_on_walls"].as_f64().unwrap() > 0.0, "{f}");
    assert!(f["fluid_steps"].as_u64().unwrap() > 10, "{f}");
    assert_eq!(s["charges"]["tier"], "euler");
    let gauges = s["pressure_gauges"].as_array().unwrap();
    assert_eq!(gauges.len(), 3);

    let p = parts.to_str().unwrap();
    let o = debris(&["run", scene, "--out", p, "--stop-at-cycle", "40"], "2");
    assert!(!o.status.success());
    assert!(text(&o).contains("cycle 40"), "{}", text(&o));
    let o = debris(&["run", scene, "--out", p, "--resume"], "1");
    assert!(o.status.success(), "{}", text(&o));
    for file in ["summary.json", "pressure.csv", "fragments.csv", "run.log"] {
        assert_eq!(
            std::fs::read(whole.join(file)).unwrap(),
            std::fs::read(parts.join(file)).unwrap(),
            "{file}"
        );
    }
}
