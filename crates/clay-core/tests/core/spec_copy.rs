//! `docs/SPEC.md` is the repository's copy of the team's contract,
//! `../shared/SPEC.md`, which stays the authority. Where the shared copy is
//! there (a developer's checkout, CI), the two must be equal; a clone
//! without it skips, saying so.

use std::path::Path;

#[test]
fn the_repository_spec_is_the_shared_spec() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let ours = std::fs::read_to_string(root.join("docs/SPEC.md")).expect("docs/SPEC.md is in the repository");
    let shared_path = root.join("../shared/SPEC.md");
    let Ok(shared) = std::fs::read_to_string(&shared_path) else {
        eprintln!("skipped: no shared copy at {} to compare docs/SPEC.md with", shared_path.display());
        return;
    };
    assert!(
        ours == shared,
        "docs/SPEC.md differs from {}: copy the shared contract over (it is the authority)",
        shared_path.display()
    );
}
