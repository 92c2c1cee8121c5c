//! `debris run` on a structure given as an LS-DYNA keyword deck (`scenes/deck-slab.toml`):
//! the fragments carry the deck's mass ρ V, the same slab given by the built-in generator gives
//! the same fragments and landings, and what the run does not read is refused by file and line.

mod common;

use common::text;
use std::path::{Path, PathBuf};
use std::process::Output;

/// `debris ARGS` on two threads.
fn debris(args: &[&str]) -> Output {
    common::debris(args, "2")
}

/// `scenes/deck-slab.toml` with its deck path made absolute and no pictures, in `dir`.
fn deck_scene(dir: &Path) -> PathBuf {
    let deck = std::fs::canonicalize("scenes/deck-slab.k").unwrap();
    let scene = std::fs::read_to_string("scenes/deck-slab.toml")
        .unwrap()
        .replace(
            "deck = \"deck-slab.k\"",
            &format!("deck = {:?}", deck.display().to_string()),
        )
        .replace("[output]\n", "[output]\npictures = false\n");
    let p = dir.join("deck.toml");
    std::fs::write(&p, scene).unwrap();
    p
}

/// The same slab from the generator: `[structure.slab]` of the deck's size and place, plain
/// concrete of the c40 preset (the deck's moduli are written from it), the same pulse, run and
/// throw.
fn generator_scene(dir: &Path) -> PathBuf {
    let scene = std::fs::read_to_string(deck_scene(dir)).unwrap();
    let start = scene.find("[structure]").unwrap();
    let end = scene.find("[pulse]").unwrap();
    let slab = "[structure]\nelement_size = 0.05\nhalf = false\n\n[structure.slab]\n\
                size = [1.0, 0.5, 0.1]\nelevation = 3.0\nreinforced_layers = 0\n\n\
                [materials]\nconcrete = { preset = \"c40\" }\n\n";
    let p = dir.join("slab.toml");
    std::fs::write(&p, format!("{}{slab}{}", &scene[..start], &scene[end..])).unwrap();
    p
}

fn column(csv: &str, name: &str) -> Vec<f64> {
    let mut lines = csv.lines();
    let k = lines
        .next()
        .unwrap()
        .split(',')
        .position(|h| h == name)
        .unwrap();
    lines
        .map(|l| l.split(',').nth(k).unwrap().parse().unwrap())
        .collect()
}

#[test]
fn a_deck_slab_keeps_its_mass_and_breaks_as_the_generated_slab() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("deck"), dir.path().join("generated"));
    let deck = deck_scene(dir.path());
    let o = debris(&["run", deck.to_str().unwrap(), "--out", a.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    let t = text(&o);
    assert!(t.contains("400 elements"), "{t}");
    let fragments = std::fs::read_to_string(a.join("fragments.csv")).unwrap();
    let masses = column(&fragments, "mass");
    assert!(
        masses.len() > 1,
        "the slab broke: {} fragments",
        masses.len()
    );
    // ρ V from the deck's cards: RO = 2400 kg/m³ on the box 1.0 × 0.5 × 0.1 m of its nodes.
    let mass: f64 = masses.iter().sum();
    let deck_mass = 2400.0 * 1.0 * 0.5 * 0.1;
    assert!(
        ((mass - deck_mass) / deck_mass).abs() < 1e-12,
        "{mass} kg against {deck_mass} kg"
    );

    let slab = generator_scene(dir.path());
    let o = debris(&["run", slab.to_str().unwrap(), "--out", b.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    assert_same_fragments_and_landings(&a, &b);
}

/// The fragments and landings of the deck run in `a` and the generated slab's in `b` are the
/// same bytes.
fn assert_same_fragments_and_landings(a: &Path, b: &Path) {
    for file in ["fragments.csv", "throw/landings.csv"] {
        let (x, y) = (
            std::fs::read(a.join(file)).unwrap(),
            std::fs::read(b.join(file)).unwrap(),
        );
        assert!(
            x == y,
            "{file} differs between the deck and the generated slab"
        );
    }
}

#[test]
fn a_keyword_the_run_does_not_read_is_refused_with_its_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let text_k = std::fs::read_to_string("scenes/deck-slab.k").unwrap();
    let at = text_k.find("*NODE\n").unwrap();
    let line = text_k[..at].lines().count() + 1;
    let k = dir.path().join("spc.k");
    let deck = format!(
        "{}*BOUNDARY_PRESCRIBED_MOTION_SET\n1,3,2,5\n{}",
        &text_k[..at],
        &text_k[at..]
    );
    std::fs::write(&k, deck).unwrap();
    let scene = std::fs::read_to_string(deck_scene(dir.path())).unwrap();
    let start = scene.find("deck = ").unwrap();
    let end = start + scene[start..].find('\n').unwrap();
    let s = dir.path().join("spc.toml");
    std::fs::write(
        &s,
        format!("{}deck = \"spc.k\"{}", &scene[..start], &scene[end..]),
    )
    .unwrap();
    let o = debris(&[
        "run",
        s.to_str().unwrap(),
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let want = format!(
        "{}:{line}: *BOUNDARY_PRESCRIBED_MOTION_SET is not read by debris",
        k.display()
    );
    assert!(text(&o).contains(&want), "{}", text(&o));
}

#[test]
fn a_deck_needs_a_pulse_or_euler_charges() {
    let dir = tempfile::tempdir().unwrap();
    let scene = std::fs::read_to_string(deck_scene(dir.path())).unwrap();
    let start = scene.find("[pulse]").unwrap();
    let end = scene.find("[run]").unwrap();
    let check = |load: &str| {
        let p = dir.path().join("load.toml");
        std::fs::write(&p, format!("{}{load}{}", &scene[..start], &scene[end..])).unwrap();
        let o = debris(&["scene", "check", p.to_str().unwrap()]);
        (o.status.code(), text(&o))
    };
    let (code, t) = check("");
    assert_eq!(code, Some(2), "{t}");
    assert!(t.contains("a deck needs a load"), "{t}");
    let (code, t) = check("[charges]\ntnt_mass = 1.0\npositions = [[0.0, 0.0, 2.0]]\n\n");
    assert_eq!(code, Some(2), "{t}");
    assert!(
        t.contains("the empirical tier loads a generated magazine"),
        "{t}"
    );
}

/// The ids of the deck's nodes on its faces x = −0.5 m and x = 0.5 m (from its `*NODE` cards:
/// `id,x,y,z`).
fn x_face_nodes(deck: &str) -> Vec<u64> {
    let start = deck.find("*NODE\n").unwrap() + "*NODE\n".len();
    let block = &deck[start..start + deck[start..].find('*').unwrap()];
    block
        .lines()
        .filter(|l| !l.trim().is_empty())
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let x: f64 = f[1].trim().parse().unwrap();
            ((x.abs() - 0.5).abs() < 1e-9).then(|| f[0].trim().parse().unwrap())
        })
        .collect()
}

/// `scenes/deck-slab.k` with `cards` before its `*NODE`, as the deck of a copy of the deck
/// scene, both in `dir`; returns the scene.
fn deck_with(dir: &Path, name: &str, cards: &str) -> PathBuf {
    let text_k = std::fs::read_to_string("scenes/deck-slab.k").unwrap();
    let at = text_k.find("*NODE\n").unwrap();
    let k = dir.join(format!("{name}.k"));
    std::fs::write(&k, format!("{}{cards}{}", &text_k[..at], &text_k[at..])).unwrap();
    let scene = std::fs::read_to_string(deck_scene(dir)).unwrap();
    let start = scene.find("deck = ").unwrap();
    let end = start + scene[start..].find('\n').unwrap();
    let s = dir.join(format!("{name}.toml"));
    std::fs::write(
        &s,
        format!(
            "{}deck = {:?}{}",
            &scene[..start],
            k.display().to_string(),
            &scene[end..]
        ),
    )
    .unwrap();
    s
}

/// Supports on a deck: `*BOUNDARY_SPC_SET` with DOFZ = 1 on the nodes of the slab's two x
/// faces against the generated slab with `supports = ["x-", "x+"]` (z fixed on the nodes of
/// those faces): the same fragments and landings, byte for byte.
#[test]
fn a_deck_slab_on_spc_supports_breaks_as_the_generated_slab_on_the_same_supports() {
    let dir = tempfile::tempdir().unwrap();
    let ids = x_face_nodes(&std::fs::read_to_string("scenes/deck-slab.k").unwrap());
    // 20 × 10 × 2 elements of 0.05 m, 8 own nodes each: on each x face the 10 × 2 elements'
    // 4 nodes there.
    assert_eq!(ids.len(), 2 * 10 * 2 * 4);
    let list: Vec<String> = ids
        .chunks(8)
        .map(|c| c.iter().map(u64::to_string).collect::<Vec<_>>().join(","))
        .collect();
    let cards = format!(
        "*SET_NODE_LIST\n900\n{}\n*BOUNDARY_SPC_SET\n900,0,0,0,1,0,0,0\n",
        list.join("\n")
    );
    let deck = deck_with(dir.path(), "spc", &cards);
    let generated = dir.path().join("generated.toml");
    let slab = std::fs::read_to_string(generator_scene(dir.path()))
        .unwrap()
        .replace(
            "elevation = 3.0\n",
            "elevation = 3.0\nsupports = [\"x-\", \"x+\"]\n",
        );
    std::fs::write(&generated, slab).unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for (scene, out) in [(&deck, &a), (&generated, &b)] {
        let o = debris(&[
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", text(&o));
    }
    assert_same_fragments_and_landings(&a, &b);
}

/// A rotational constraint (DOFRX = 1: solid nodes have none) and a local coordinate system
/// (CID ≠ 0) are refused with the card's file and line; so is a set the deck does not have.
#[test]
fn spc_cards_debris_cannot_honour_are_refused_with_their_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let text_k = std::fs::read_to_string("scenes/deck-slab.k").unwrap();
    let line = text_k[..text_k.find("*NODE\n").unwrap()].lines().count() + 2;
    for (name, card, want) in [
        (
            "rot",
            "1,0,0,0,1,1,0,0",
            "DOFRX = 1: the nodes of solid elements have no rotational",
        ),
        (
            "cid",
            "1,3,0,0,1",
            "CID = 3 (a local coordinate system) is not supported",
        ),
        (
            "set",
            "77,0,0,0,1",
            "*BOUNDARY_SPC_SET 77: no *SET_NODE_LIST 77 in the deck",
        ),
    ] {
        let scene = deck_with(dir.path(), name, &format!("*BOUNDARY_SPC_SET\n{card}\n"));
        let out = dir.path().join(name);
        let o = debris(&[
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", text(&o));
        let k = dir.path().join(format!("{name}.k"));
        assert!(
            text(&o).contains(&format!("{}:{line}: ", k.display())) && text(&o).contains(want),
            "{name}: {}",
            text(&o)
        );
    }
}

/// The euler tier on a deck: the deck slab 0.4 m above a 1 kg TNT cube, a 0.1 m grid from the
/// ground to 0.3 m beyond the slab, to 0.6 ms. As on a generated magazine
/// (`tests/euler_run.rs`): all the TNT is in the grid and the fluid's energy budget closes
/// (its energy and its cells' banks, less what left it through the open faces and the walls,
/// less floors, is its initial energy); the fluid did work on the slab.
#[test]
fn a_deck_under_euler_charges_closes_its_fluid_budget() {
    let dir = tempfile::tempdir().unwrap();
    let scene = std::fs::read_to_string(deck_scene(dir.path())).unwrap();
    let start = scene.find("[pulse]").unwrap();
    let end = scene.find("[throw]").unwrap();
    let load = "[charges]\ntier = \"euler\"\ntnt_mass = 1.0\npositions = [[0.0, 0.0, 2.6]]\n\n\
                [charges.euler]\ncell_size = 0.1\nmargin = 0.3\n\n\
                [run]\nend_time = 0.0006\noutput_interval = 0.0002\n\n";
    let p = dir.path().join("euler.toml");
    std::fs::write(&p, format!("{}{load}{}", &scene[..start], &scene[end..])).unwrap();
    let out = dir.path().join("o");
    let o = debris(&["run", p.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("load: euler tier"), "{}", text(&o));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let f = &s["fluid"];
    let tnt = f["tnt_in_grid_kg"].as_f64().unwrap();
    assert!((tnt - 1.0).abs() < 1e-9, "{tnt}");
    let r = f["relative_residual"]["fluid"].as_f64().unwrap();
    assert!(r < 1e-11, "{f}");
    assert!(
        f["energy_j"]["work_on_walls"].as_f64().unwrap() > 0.0,
        "{f}"
    );
    assert!(f["fluid_steps"].as_u64().unwrap() > 10, "{f}");
    assert_eq!(s["charges"]["tier"], "euler");
}
