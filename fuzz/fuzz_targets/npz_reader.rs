//! Any bytes into the untrusted `.npz` reader: it never panics and never
//! allocates more than a lattice of the limit needs (libFuzzer's malloc
//! limit catches that), and whatever it accepts is a state of SPEC §5:
//! at most the limit in cells, obstacle cells empty, total mass within
//! `u32`; `into_scene` then gives a scene or a clean error.

#![no_main]

use clay_core::lattice::{FREE, TOOL_BASE};
use clay_core::npz;
use libfuzzer_sys::fuzz_target;

const LIMIT: usize = 1 << 16;

fuzz_target!(|data: &[u8]| {
    let Ok(file) = npz::from_bytes_limited(data, LIMIT) else { return };
    let l = &file.lattice;
    assert!(l.dims().len() <= LIMIT);
    assert_eq!(l.mass().len(), l.dims().len());
    let total: u64 = l.mass().iter().map(|&m| m as u64).sum();
    assert!(total <= u32::MAX as u64);
    for (i, (&m, &o)) in l.mass().iter().zip(l.owner()).enumerate() {
        assert!(o == FREE || m == 0, "obstacle cell {i} holds {m}");
        assert!(o < TOOL_BASE, "a file's lattice has walls, not tools");
    }
    if let Some(tools) = &file.tools {
        assert_eq!(tools.len(), l.dims().len());
    }
    let had_shapes = file.tool_shapes.is_some();
    let (lattice, tools) = (file.lattice.clone(), file.tools.clone());
    match file.into_scene() {
        Ok(scene) => {
            let s = scene.lattice();
            assert_eq!(s.mass(), lattice.mass());
            assert_eq!(s.obstacle_flags(), lattice.obstacle_flags());
            if had_shapes {
                // The restored tools cover exactly the file's tool cells.
                let tools = tools.expect("tool_shapes come with a tool array");
                for (i, &o) in s.owner().iter().enumerate() {
                    let v = if o >= TOOL_BASE { o - TOOL_BASE + 1 } else { 0 };
                    assert_eq!(v, tools[i], "cell {i}");
                }
                // And they survive another round trip.
                let bytes = npz::scene_to_bytes(&scene).expect("a restored scene can be written");
                let again =
                    npz::from_bytes_limited(&bytes, LIMIT).expect("and read back").into_scene().expect("restored");
                assert_eq!(again.lattice(), s);
                assert_eq!(again.tools().count(), scene.tools().count());
            } else {
                assert_eq!(scene.tools().count(), 0);
            }
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
});
