//! The `clay` binary, run as a user runs it: on real files and bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use clay_core::{Dims, Lattice, Params, Rule, npz, step};

fn clay(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_clay")).args(args).output().expect("run clay")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}
fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn random_lattice(sides: &[usize], t: u32, seed: u64) -> Lattice {
    let dims = Dims::from_sides(sides).unwrap();
    let mut z = seed;
    let mass = (0..dims.len())
        .map(|_| {
            z = clay_core::rule::splitmix64(z);
            (z % (2 * t as u64 + 1)) as u32
        })
        .collect();
    Lattice::from_parts(dims, mass, None).unwrap()
}

fn write(dir: &Path, name: &str, l: &Lattice) -> PathBuf {
    let p = dir.join(name);
    npz::save(&p, l).unwrap();
    p
}

#[test]
fn step_matches_the_core_for_any_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let l = random_lattice(&[33, 17], 100, 1);
    let input = write(dir.path(), "in.npz", &l);
    let mut want = l.clone();
    let p = Params::new(Rule::Prorata, 100).with_seed(9);
    step::run(&mut want, &p, 3, 5);
    for threads in ["1", "2", "3"] {
        let out = dir.path().join(format!("out{threads}.npz"));
        let o = clay(&[
            "step",
            "--in",
            input.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--rule",
            "prorata",
            "--threshold",
            "100",
            "--seed",
            "9",
            "--steps",
            "5",
            "--start-step",
            "3",
            "--threads",
            threads,
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert_eq!(npz::load(&out).unwrap().lattice, want);
        assert_eq!(stdout(&o).lines().last().unwrap(), format!("steps=5 total_mass={}", l.total_mass()));
    }
}

#[test]
fn stabilize_prints_the_spec_last_line() {
    let dir = tempfile::tempdir().unwrap();
    let l = random_lattice(&[8, 8, 8], 50, 2);
    let input = write(dir.path(), "in.npz", &l);
    let out = dir.path().join("out.npz");
    let mut want = l.clone();
    let run = step::stabilize(&mut want, &Params::new(Rule::Bingham, 50), 0, 100_000);
    assert!(run.stable);
    let stabilize = |extra: &[&str]| {
        let mut args = vec![
            "stabilize",
            "--in",
            input.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--rule",
            "bingham",
            "--threshold",
            "50",
        ];
        args.extend_from_slice(extra);
        clay(&args)
    };
    let o = stabilize(&[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stdout(&o).lines().last().unwrap(),
        format!("steps={} stable=true total_mass={}", run.steps, l.total_mass())
    );
    assert_eq!(npz::load(&out).unwrap().lattice, want);
    // A cap too small to stabilize is reported as such.
    let o = stabilize(&["--max-steps", "1"]);
    assert_eq!(stdout(&o).lines().last().unwrap(), format!("steps=1 stable=false total_mass={}", l.total_mass()));
}

/// Runs `clay step` on `input` with extra flags; expects failure whose
/// one-line message contains `needle`.
fn refused(input: &str, extra: &[&str], needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.npz");
    let mut args = vec!["step", "--in", input, "--out", out.to_str().unwrap()];
    if !extra.contains(&"--rule") {
        args.extend(["--rule", "bingham"]);
    }
    args.extend(["--threshold", "10"]);
    args.extend(extra);
    let o = clay(&args);
    assert!(!o.status.success(), "expected failure for {extra:?}");
    let err = stderr(&o);
    assert_eq!(err.trim().lines().count(), 1, "one-line error: {err}");
    assert!(err.contains(needle), "{needle:?} not in {err}");
    assert!(!out.exists(), "no output on failure");
}

#[test]
fn bad_input_exits_non_zero_with_a_one_line_error() {
    use ndarray::Array2;
    use ndarray_npy::NpzWriter;
    let dir = tempfile::tempdir().unwrap();
    let good = write(dir.path(), "good.npz", &random_lattice(&[4, 4], 10, 3));
    let good = good.to_str().unwrap();
    let bad = |name: &str, f: &dyn Fn(&mut NpzWriter<std::fs::File>)| {
        let p = dir.path().join(name);
        let mut w = NpzWriter::new(std::fs::File::create(&p).unwrap());
        f(&mut w);
        w.finish().unwrap();
        p.to_str().unwrap().to_string()
    };
    refused(dir.path().join("missing.npz").to_str().unwrap(), &[], "missing.npz");
    refused(&bad("float.npz", &|w| w.add_array("mass", &Array2::<f32>::zeros((3, 3))).unwrap()), &[], "`mass`");
    refused(
        &bad("shape.npz", &|w| {
            w.add_array("mass", &Array2::<u32>::zeros((3, 3))).unwrap();
            w.add_array("obstacle", &Array2::<u8>::zeros((3, 4))).unwrap();
        }),
        &[],
        "`obstacle`",
    );
    refused(
        &bad("obst.npz", &|w| {
            w.add_array("mass", &Array2::<u32>::from_elem((3, 3), 1)).unwrap();
            w.add_array("obstacle", &Array2::<u8>::from_elem((3, 3), 1)).unwrap();
        }),
        &[],
        "obstacle cell",
    );
    refused(
        &bad("big.npz", &|w| w.add_array("mass", &Array2::<u32>::from_elem((2, 2), 2_000_000_000)).unwrap()),
        &[],
        "exceeds",
    );
    refused(good, &["--rule", "viscous"], "unknown rule");
    refused(good, &["--alpha", "1.5"], "alpha");
    refused(good, &["--alpha", "0"], "alpha");
    refused(good, &["--threads", "0"], "threads");
}

#[test]
fn scenario_prints_the_table_and_writes_pictures() {
    let dir = tempfile::tempdir().unwrap();
    let o = clay(&["scenario", "press2d", "--size", "24", "--out", dir.path().to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for rule in ["arata", "bingham", "sorted", "prorata"] {
        let row = text.lines().find(|l| l.starts_with(rule)).unwrap_or_else(|| panic!("no row for {rule}: {text}"));
        assert_eq!(row.split_whitespace().nth(1), Some("6"), "6 unit moves: {row}");
        let state = npz::load(&dir.path().join(format!("press2d-{rule}.npz"))).unwrap().lattice;
        assert_eq!(state.total_mass(), 8 * 12 * 50);
        assert_png(&dir.path().join(format!("press2d-{rule}.png")));
    }
    assert_png(&dir.path().join("press2d-steps.png"));
    let o = clay(&["scenario", "cube-two-plates", "--size", "16", "--rule", "bingham"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).lines().any(|l| l.starts_with("bingham")));
    let o = clay(&["scenario", "press3d"]);
    assert!(!o.status.success() && stderr(&o).contains("unknown scenario"));
    let o = clay(&["scenario", "press2d", "--size", "4"]);
    assert!(!o.status.success() && stderr(&o).contains("size"));
}

fn assert_png(path: &Path) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let reader = decoder.read_info().unwrap();
    let info = reader.info();
    assert!(info.width >= 100 && info.height >= 100, "{}: {}x{}", path.display(), info.width, info.height);
}

#[test]
fn render_draws_a_state() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "s.npz", &random_lattice(&[10, 6, 4], 100, 4));
    let out = dir.path().join("s.png");
    let o = clay(&["render", input.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_png(&out);
}

#[test]
fn bench_prints_a_scaling_table_and_json() {
    let o = clay(&["bench", "--quick", "--workload", "dense-256", "--threads", "1,2", "--repeat", "1", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows: Vec<serde_json::Value> = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0]["threads"], 1);
    assert_eq!(rows[1]["threads"], 2);
    assert_eq!(rows[0]["speedup"], 1.0);
    for r in &rows {
        assert!(r["steps_per_s"].as_f64().unwrap() > 0.0 && r["barrier_steps_per_s"].as_f64().unwrap() > 0.0);
        assert!(r["token_over_barrier_paired"].as_f64().unwrap() > 0.0);
        assert_eq!(r["steps"], 100);
    }
    // One worker never waits for a token; two share a boundary.
    assert_eq!(rows[0]["token_waiting"], 0.0);
    let waiting = rows[1]["token_waiting"].as_f64().unwrap();
    assert!((0.0..1.0).contains(&waiting), "{waiting}");
    let o = clay(&["bench", "--quick", "--workload", "spot", "--threads", "1", "--repeat", "1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("speedup"));
    assert!(stdout(&o).contains("pools with the busy-cores policy"), "{}", stdout(&o));
    // Fixed width: every row says so and ran the workers asked for; the
    // plot is a PNG.
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("scaling.png");
    let o = clay(&[
        "bench",
        "--quick",
        "--workload",
        "press2d",
        "--threads",
        "1,2",
        "--repeat",
        "1",
        "--fixed-width",
        "--json",
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows: Vec<serde_json::Value> = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(rows.len(), 2);
    for r in &rows {
        assert_eq!(r["fixed_width"], true);
        assert_eq!(r["workers_at_end"], r["threads"]);
    }
    assert_png(&plot);
    let o = clay(&["bench", "--workload", "nope"]);
    assert!(!o.status.success() && stderr(&o).contains("unknown workload"));
    let o = clay(&["bench", "--threads", "0"]);
    assert!(!o.status.success() && stderr(&o).contains("threads"));
}

#[test]
fn demo_runs_server_client_and_viewer_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let o = clay(&["demo", "--out", dir.path().to_str().unwrap(), "--size", "32", "--moves", "4", "--threads", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("pressed 4 unit moves"), "{text}");
    let final_state = npz::load(&dir.path().join("final.npz")).unwrap().lattice;
    assert_eq!(final_state.total_mass(), 10 * 16 * 50, "the pressed clay keeps its mass");
    let frames: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with("frame-"))
        .collect();
    assert!(!frames.is_empty(), "frames were written");
    assert_png(&frames[0].path());
}

#[test]
fn remote_commands_report_connection_errors_in_one_line() {
    let o = clay(&["remote", "--addr", "http://127.0.0.1:1", "--session", "x", "--token", "y", "info"]);
    assert!(!o.status.success());
    assert_eq!(stderr(&o).trim().lines().count(), 1, "{}", stderr(&o));
    assert!(stderr(&o).contains("connecting to"), "{}", stderr(&o));
}

#[test]
fn export_writes_every_format() {
    let dir = tempfile::tempdir().unwrap();
    let mut cube = Lattice::new(Dims::new3(12, 12, 12).unwrap());
    for z in 0..6 {
        for y in 3..9 {
            for x in 3..9 {
                cube.set_mass([x, y, z], 100).unwrap();
            }
        }
    }
    let input = write(dir.path(), "cube.npz", &cube);
    let export = |format: &str, extra: &[&str]| {
        let out = dir.path().join(format!("cube.{format}"));
        let mut args = vec!["export", input.to_str().unwrap(), "--format", format, "--out", out.to_str().unwrap()];
        args.extend_from_slice(extra);
        (clay(&args), out)
    };
    for format in ["npz", "png", "vti", "stl", "obj", "ply"] {
        let (o, out) = export(format, &[]);
        assert!(o.status.success(), "{format}: {}", stderr(&o));
        let line = stdout(&o);
        let bytes = std::fs::read(&out).unwrap();
        assert!(line.starts_with(&format!("wrote {} ({format}, {} bytes)", out.display(), bytes.len())), "{line}");
        if ["stl", "obj", "ply"].contains(&format) {
            assert!(
                line.contains("watertight=yes") && line.contains("cells=216") && line.contains("level=50"),
                "{line}"
            );
        }
        if format == "stl" {
            let triangles: usize = line.split("triangles=").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
            assert_eq!(bytes.len(), 84 + 50 * triangles, "binary STL of {triangles} triangles");
        }
    }
    assert_eq!(npz::load(&dir.path().join("cube.npz")).unwrap().lattice, cube);
    assert_png(&dir.path().join("cube.png"));
    assert!(std::fs::read(dir.path().join("cube.vti")).unwrap().starts_with(b"<?xml"));
    // Above every mass, the surface is empty; level 0 and unknown formats are refused.
    let (o, _) = export("stl", &["--level", "101"]);
    assert!(o.status.success() && stdout(&o).contains("triangles=0"), "{}", stdout(&o));
    let (o, _) = export("obj", &["--level", "0"]);
    assert!(!o.status.success() && stderr(&o).contains("level"), "{}", stderr(&o));
    let (o, _) = export("gltf", &[]);
    assert!(!o.status.success() && stderr(&o).contains("gltf"), "{}", stderr(&o));
    // A 2D state has pictures and volumes but no surface.
    let flat = write(dir.path(), "flat.npz", &random_lattice(&[9, 7], 100, 2));
    let vti = dir.path().join("flat.vti");
    let o = clay(&["export", flat.to_str().unwrap(), "--format", "vti", "--out", vti.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let stl = dir.path().join("flat.stl");
    let o = clay(&["export", flat.to_str().unwrap(), "--format", "stl", "--out", stl.to_str().unwrap()]);
    assert!(!o.status.success() && stderr(&o).contains("3D"), "{}", stderr(&o));
    assert_eq!(stderr(&o).lines().count(), 1, "one-line error: {}", stderr(&o));
}

/// A zip archive of stored (uncompressed) entries, built byte by byte so
/// that its arrays can lie about their shapes.
fn stored_zip(entries: &[(&str, Vec<u8>)]) -> Vec<u8> {
    fn crc32(data: &[u8]) -> u32 {
        let mut c = !0u32;
        for &b in data {
            c ^= b as u32;
            for _ in 0..8 {
                c = if c & 1 != 0 { (c >> 1) ^ 0xEDB8_8320 } else { c >> 1 };
            }
        }
        !c
    }
    let (mut out, mut dir) = (Vec::new(), Vec::new());
    for (name, data) in entries {
        let offset = out.len() as u32;
        for (w, central) in [(&mut out, false), (&mut dir, true)] {
            w.extend_from_slice(&(if central { 0x0201_4b50u32 } else { 0x0403_4b50 }).to_le_bytes());
            if central {
                w.extend_from_slice(&20u16.to_le_bytes());
            }
            for v in [20u16, 0, 0, 0, 0x21] {
                w.extend_from_slice(&v.to_le_bytes()); // version, flags, stored, time, date
            }
            for v in [crc32(data), data.len() as u32, data.len() as u32] {
                w.extend_from_slice(&v.to_le_bytes());
            }
            w.extend_from_slice(&(name.len() as u16).to_le_bytes());
            w.extend_from_slice(&0u16.to_le_bytes());
            if central {
                w.extend_from_slice(&[0; 10]); // comment, disk, attributes
                w.extend_from_slice(&offset.to_le_bytes());
            }
            w.extend_from_slice(name.as_bytes());
        }
        out.extend_from_slice(data);
    }
    let dir_offset = out.len() as u32;
    out.extend_from_slice(&dir);
    out.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
    for v in [0u16, 0, entries.len() as u16, entries.len() as u16] {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out.extend_from_slice(&(dir.len() as u32).to_le_bytes());
    out.extend_from_slice(&dir_offset.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    out
}

/// An `.npy` header with no data after it.
fn npy_header(descr: &str, shape: &str) -> Vec<u8> {
    let dict = format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape}, }}\n");
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(dict.len() as u16).to_le_bytes());
    out.extend_from_slice(dict.as_bytes());
    out
}

#[test]
fn hostile_state_files_are_refused_before_they_are_read() {
    let dir = tempfile::tempdir().unwrap();
    // A few hundred bytes whose `mass` header claims 10^6 × 10^6 cells (4 TB).
    let hostile = dir.path().join("hostile.npz");
    std::fs::write(&hostile, stored_zip(&[("mass.npy", npy_header("<u4", "(1000000, 1000000)"))])).unwrap();
    assert!(std::fs::metadata(&hostile).unwrap().len() < 320);
    let hostile = hostile.to_str().unwrap();
    refused(hostile, &[], "array `mass`: shape (1000000, 1000000) is 1000000000000 cells");
    // Refused, not aborted: a plain exit 1.
    let out = dir.path().join("out.npz");
    let o = clay(&["step", "--in", hostile, "--out", out.to_str().unwrap(), "--rule", "bingham", "--threshold", "1"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    // An obstacle array that claims more cells than the mass has.
    let mut mass = npy_header("<u4", "(2, 2)");
    mass.extend_from_slice(&[0; 16]);
    let obstacle = dir.path().join("obstacle.npz");
    std::fs::write(
        &obstacle,
        stored_zip(&[("mass.npy", mass), ("obstacle.npy", npy_header("|u1", "(1000000, 1000000)"))]),
    )
    .unwrap();
    refused(obstacle.to_str().unwrap(), &[], "array `obstacle`: shape (1000000, 1000000) does not match");
    // Every command that reads a state uses the limit.
    let png = dir.path().join("x.png");
    let o = clay(&["render", hostile, "--out", png.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).trim().lines().count() == 1 && stderr(&o).contains("`mass`"), "{}", stderr(&o));
    let o =
        clay(&["stabilize", "--in", hostile, "--out", out.to_str().unwrap(), "--rule", "sorted", "--threshold", "1"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("`mass`"), "{}", stderr(&o));
    let stl = dir.path().join("x.stl");
    let o = clay(&["export", hostile, "--format", "stl", "--out", stl.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("`mass`"), "{}", stderr(&o));
}

#[test]
fn max_cells_bounds_the_state_files_read() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "in.npz", &random_lattice(&[33, 17], 100, 4));
    let input = input.to_str().unwrap();
    refused(input, &["--max-cells", "560"], "shape (17, 33) is 561 cells, more than the limit of 560");
    let out = dir.path().join("out.npz");
    let step = |extra: &[&str], env: Option<&str>| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_clay"));
        c.args(["step", "--in", input, "--out", out.to_str().unwrap(), "--rule", "bingham", "--threshold", "10"]);
        c.args(extra);
        if let Some(v) = env {
            c.env("CLAY_MAX_CELLS", v);
        }
        c.output().unwrap()
    };
    assert!(step(&["--max-cells", "561"], None).status.success());
    let o = step(&[], Some("100"));
    assert!(!o.status.success() && stderr(&o).contains("limit of 100"), "{}", stderr(&o));
    // The flag wins over the environment.
    assert!(step(&["--max-cells", "1000"], Some("100")).status.success());
    assert!(step(&[], None).status.success(), "the default limit is far above 561 cells");
}

/// `clay remote history|undo|redo|fork` against a real server (in this
/// process, on 127.0.0.1:0, with a store in a temp dir): what each prints,
/// and a refused undo as a one-line error.
#[test]
fn remote_history_undo_redo_and_fork_work_against_a_server() {
    let dir = tempfile::tempdir().unwrap();
    let rt = tokio::runtime::Runtime::new().unwrap();
    let listener = rt.block_on(tokio::net::TcpListener::bind("127.0.0.1:0")).unwrap();
    let url = format!("http://{}", listener.local_addr().unwrap());
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let storage = clay_server::config::Storage::Dir(dir.path().to_path_buf());
    let config = clay_server::ServerConfig { storage, ..Default::default() };
    let server = rt.spawn(clay_server::serve(listener, config, async {
        let _ = stopped.await;
    }));
    let o = clay(&["remote", "--addr", &url, "create", "--scenario", "press2d", "--size", "32"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let field = |name: &str| out.split_whitespace().find_map(|w| w.strip_prefix(name)).unwrap().to_string();
    let (s, t, v) = (field("session="), field("owner="), field("viewer="));
    let remote = |token: &str, args: &[&str]| {
        let mut all = vec!["remote", "--addr", &url, "--session", &s, "--token", token];
        all.extend_from_slice(args);
        clay(&all)
    };
    let o = remote(&t, &["press", "--moves", "3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o).lines().filter(|l| l.contains("refused=false")).count(), 3, "{}", stdout(&o));
    let o = remote(&v, &["history"]);
    let lines: Vec<String> = stdout(&o).lines().map(String::from).collect();
    assert_eq!(lines.len(), 3, "{lines:?}");
    assert!(lines[0].starts_with("seq=1 step=0 ") && !lines[0].contains("undone"), "{lines:?}");
    // Each names the command it came from: its id and key, as sent.
    for (k, line) in lines.iter().enumerate() {
        assert!(line.contains(&format!(" command={k} key=clay-")) && line.contains(&format!("-{k} ")), "{lines:?}");
    }
    let o = remote(&t, &["undo", "--count", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("history=1 undo=1 redo=2"), "{}", stdout(&o));
    let o = remote(&v, &["history"]);
    let listed = stdout(&o);
    let undone: Vec<&str> =
        listed.lines().filter(|l| l.contains(" undone ")).filter_map(|l| l.split_whitespace().next()).collect();
    assert_eq!(undone, vec!["seq=2", "seq=3"]);
    let o = remote(&t, &["redo"]);
    assert!(stdout(&o).contains("history=2 undo=2 redo=1"), "{}", stdout(&o));
    let o = remote(&v, &["fork", "--before", "2"]);
    assert!(o.status.success() && stdout(&o).starts_with("session="), "{}", stderr(&o));
    // Refused: more than can be undone, and a viewer token.
    for (token, needle) in [(&t, "count"), (&v, "viewer token")] {
        let o = remote(token, &["undo", "--count", "9"]);
        assert!(!o.status.success());
        let err = stderr(&o);
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains(needle), "{err}");
    }
    let _ = stop.send(());
    rt.block_on(server).unwrap().unwrap();
}
